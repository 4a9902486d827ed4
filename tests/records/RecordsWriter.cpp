// A process that writes trials in a loop, for the crash test: after each trial whose commit
// returned, its id goes to LOG (one line, fsync'd). Usage: records_writer URL OUTBOX LOG [NAME]
// (NAME: the trainee's, else one per process). It stops at the first trial that is not stored.

#include <handson/records/Records.h>

#include <QCoreApplication>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "../support/SampleTrials.h"

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    if (argc != 4 && argc != 5) {
        std::fprintf(stderr, "usage: records_writer URL OUTBOX LOG [NAME]\n");
        return 2;
    }
    try {
        handson::records::OpenOptions o;
        o.outboxPath = argv[2];
        auto db = handson::records::Records::open(argv[1], o);
        const auto trainee =
            db->ensureTrainee(argc == 5 ? argv[4] : "writer " + std::to_string(::getpid()));
        const int log = ::open(argv[3], O_WRONLY | O_APPEND | O_CREAT, 0644);
        if (log < 0) return 3;
        for (int i = 0;; ++i) {
            auto trial = handson::test::sampleTrial(trainee.id, i);
            trial.input.data.append(std::string(64 * 1024, static_cast<char>('a' + i % 26)));
            const auto saved = db->saveTrial(std::move(trial));
            if (saved.where != handson::records::SaveResult::Where::Stored) {
                std::fprintf(stderr, "records_writer: queued: %s\n", saved.reason.c_str());
                return 4;
            }
            const std::string line = saved.trialId + "\n";
            if (::write(log, line.data(), line.size()) != static_cast<ssize_t>(line.size()) ||
                ::fsync(log) != 0)
                return 5;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "records_writer: %s\n", e.what());
        return 1;
    }
}
