// handson-cli record: any live source into a HandsOn recording.

#include <handson/devices/DesktopHand.h>
#include <handson/devices/LeapServiceTracker.h>
#include <handson/devices/Recording.h>
#include <handson/devices/Sources.h>

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>
#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <deque>
#include <map>

#include "Commands.h"

namespace handson::cli {
namespace {

constexpr const char* kRecordUsage =
    "usage: handson-cli record --source leap|openxr|desktop --out FILE [--url URL]\n"
    "                          [--mount desk|headset] [--seconds N]\n"
    "\n"
    "Records a live source into a HandsOn recording (.jsonl: a header line, then one hand frame a\n"
    "line) that 'replay', 'run' and the GUI read. Stops after N seconds, or at Ctrl-C; every\n"
    "frame is written as it comes, so an interrupted recording keeps what it had.\n"
    "\n"
    "  --source leap     the Leap Motion service (reconnects if it goes away)\n"
    "  --source openxr   OpenXR hand tracking and controllers\n"
    "  --source desktop  the desktop hand, driven from this terminal: W A S D or the arrows\n"
    "                    move, Page Up/Down depth, Q E turn, R F tilt, Z C roll, Space closes\n"
    "                    the hand, P pinches, G locks the grip, H switches hands, Backspace\n"
    "                    resets. (When input is not a terminal, each character read is a\n"
    "                    key tapped for 0.1 s.)\n"
    "  --out FILE        where to write (replaced if it exists)\n"
    "  --url URL         the Leap service (default ws://127.0.0.1:6437/v6.json)\n"
    "  --mount M         where the Leap device is: desk (facing up, default) or headset\n"
    "  --seconds N       stop after N seconds (default: at Ctrl-C)\n"
    "\n"
    "exit status: 0 recorded, 1 the source failed or gave no frame, 2 bad options\n";

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) {
    gInterrupted = true;
}

std::string nowIso8601() {
    const std::time_t t = std::time(nullptr);
    char text[32];
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return text;
}

// Keys from stdin for the desktop hand: a terminal in raw mode, or characters from a pipe.
class TerminalKeys {
  public:
    TerminalKeys() {
        terminal_ = ::isatty(STDIN_FILENO) == 1;
        if (terminal_ && ::tcgetattr(STDIN_FILENO, &saved_) == 0) {
            termios raw = saved_;
            raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
            raw.c_cc[VMIN] = 0;
            raw.c_cc[VTIME] = 0;
            ::tcsetattr(STDIN_FILENO, TCSANOW, &raw);
            restore_ = true;
        }
        flags_ = ::fcntl(STDIN_FILENO, F_GETFL);
        if (flags_ != -1) ::fcntl(STDIN_FILENO, F_SETFL, flags_ | O_NONBLOCK);
    }
    ~TerminalKeys() {
        if (restore_) ::tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
        if (flags_ != -1) ::fcntl(STDIN_FILENO, F_SETFL, flags_);
    }
    TerminalKeys(const TerminalKeys&) = delete;
    TerminalKeys& operator=(const TerminalKeys&) = delete;
    bool terminal() const { return terminal_; }

    /// The keys read since the last call.
    std::vector<DesktopKey> read() {
        char buffer[256];
        const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof buffer);
        for (ssize_t i = 0; i < n; ++i)
            pending_ += buffer[i];
        std::vector<DesktopKey> keys;
        while (!pending_.empty()) {
            if (pending_[0] == '\x1b') {  // escape sequences: arrows, page up/down
                if (pending_.size() < 3) break;
                static const std::map<std::string, DesktopKey> sequences = {
                    {"\x1b[A", DesktopKey::Up},       {"\x1b[B", DesktopKey::Down},
                    {"\x1b[C", DesktopKey::Right},    {"\x1b[D", DesktopKey::Left},
                    {"\x1b[5~", DesktopKey::Farther}, {"\x1b[6~", DesktopKey::Closer}};
                bool matched = false;
                for (const auto& [seq, key] : sequences) {
                    if (pending_.compare(0, seq.size(), seq) == 0) {
                        keys.push_back(key);
                        pending_.erase(0, seq.size());
                        matched = true;
                        break;
                    }
                }
                if (!matched) pending_.erase(0, pending_.size() >= 4 ? 4 : 1);
                continue;
            }
            const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(pending_[0])));
            pending_.erase(0, 1);
            static const std::map<char, DesktopKey> letters = {
                {'a', DesktopKey::Left},     {'d', DesktopKey::Right},
                {'w', DesktopKey::Up},       {'s', DesktopKey::Down},
                {'q', DesktopKey::YawLeft},  {'e', DesktopKey::YawRight},
                {'r', DesktopKey::PitchUp},  {'f', DesktopKey::PitchDown},
                {'z', DesktopKey::RollLeft}, {'c', DesktopKey::RollRight},
                {' ', DesktopKey::Grip},     {'p', DesktopKey::Pinch},
                {'g', DesktopKey::LockGrip}, {'h', DesktopKey::SwitchHand},
                {'\x7f', DesktopKey::Reset}, {'\b', DesktopKey::Reset}};
            const auto it = letters.find(c);
            if (it != letters.end()) keys.push_back(it->second);
        }
        return keys;
    }

  private:
    bool terminal_ = false;
    bool restore_ = false;
    termios saved_{};
    int flags_ = -1;
    std::string pending_;
};

void spinEvents(int ms) {
    if (!QCoreApplication::instance()) {
        ::usleep(static_cast<useconds_t>(ms) * 1000u);
        return;
    }
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

}  // namespace

int recordCommand(const std::vector<std::string>& args) {
    std::string source, out, url = LeapServiceOptions{}.url, mount = "desk";
    double seconds = 0.0;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool hasValue = i + 1 < args.size();
        if (a == "--help" || a == "-h") {
            std::fputs(kRecordUsage, stdout);
            return kExitOk;
        } else if (a == "--source" && hasValue) {
            source = args[++i];
        } else if (a == "--out" && hasValue) {
            out = args[++i];
        } else if (a == "--url" && hasValue) {
            url = args[++i];
        } else if (a == "--mount" && hasValue) {
            mount = args[++i];
        } else if (a == "--seconds" && hasValue) {
            char* end = nullptr;
            seconds = std::strtod(args[i + 1].c_str(), &end);
            if (*end != '\0' || !(seconds > 0.0) || !std::isfinite(seconds)) {
                std::fprintf(stderr,
                             "handson-cli record: --seconds needs a positive number, not '%s'\n",
                             args[i + 1].c_str());
                return kExitUsage;
            }
            ++i;
        } else {
            std::fprintf(stderr, "handson-cli record: unknown option or missing value '%s'\n\n%s",
                         a.c_str(), kRecordUsage);
            return kExitUsage;
        }
    }
    if (source != "leap" && source != "openxr" && source != "desktop") {
        std::fprintf(stderr, "handson-cli record: --source must be leap, openxr or desktop%s\n\n%s",
                     source.empty() ? "" : (", not '" + source + "'").c_str(), kRecordUsage);
        return kExitUsage;
    }
    if (out.empty()) {
        std::fprintf(stderr, "handson-cli record: --out FILE is required\n\n%s", kRecordUsage);
        return kExitUsage;
    }
    if (mount != "desk" && mount != "headset") {
        std::fprintf(stderr, "handson-cli record: --mount must be desk or headset, not '%s'\n",
                     mount.c_str());
        return kExitUsage;
    }

    int argc = 1;
    char arg0[] = "handson-cli";
    char* argv[] = {arg0, nullptr};
    std::unique_ptr<QCoreApplication> app;
    std::unique_ptr<Tracker> tracker;
    DesktopHandTracker* desktop = nullptr;
    std::unique_ptr<TerminalKeys> keys;
    if (source == "leap") app = std::make_unique<QCoreApplication>(argc, argv);
    SourceChoice choice;
    choice.kind = source;
    choice.url = url;
    choice.mount = mount;
    tracker = makeTracker(choice);
    if (source == "desktop") {
        desktop = dynamic_cast<DesktopHandTracker*>(tracker.get());
        keys = std::make_unique<TerminalKeys>();
    }

    RecordingHeader header = tracker->recordingHeader();
    header.created = nowIso8601();
    std::unique_ptr<RecordingWriter> writer;
    try {
        writer = std::make_unique<RecordingWriter>(out, header);
    } catch (const RecordingError& e) {
        std::fprintf(stderr, "handson-cli record: %s\n", e.what());
        return kExitInputError;
    }
    tracker->start();
    if (tracker->status().state == TrackerState::Error) {
        std::fprintf(stderr, "handson-cli record: %s: %s\n", source.c_str(),
                     tracker->status().detail.c_str());
        writer->close();
        std::remove(out.c_str());
        return kExitInputError;
    }
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    std::fprintf(stderr, "recording %s to %s%s\n", source.c_str(), out.c_str(),
                 seconds > 0.0 ? "" : " (Ctrl-C stops)");

    const auto start = std::chrono::steady_clock::now();
    long withHands = 0;  // frames with at least one hand
    // piped keys: one tap at a time, 0.1 s each
    std::deque<DesktopKey> taps;
    bool tapping = false;
    DesktopKey tapped = DesktopKey::Reset;
    double tapEnds = 0.0;
    std::string lastState;
    while (!gInterrupted) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (seconds > 0.0 && elapsed >= seconds) break;
        if (desktop) {
            for (DesktopKey k : keys->read())
                taps.push_back(k);
            if (tapping && elapsed >= tapEnds) {
                desktop->setKey(tapped, false);
                tapping = false;
            }
            if (!tapping && !taps.empty()) {
                tapped = taps.front();
                taps.pop_front();
                desktop->setKey(tapped, true);
                tapping = true;
                tapEnds = elapsed + 0.1;
            }
        }
        spinEvents(10);
        try {
            for (const HandFrame& f : tracker->takeFrames()) {
                writer->write(f);
                if (f.handCount() > 0) ++withHands;
            }
        } catch (const RecordingError& e) {
            std::fprintf(stderr, "handson-cli record: %s\n", e.what());
            return kExitInputError;
        }
        const TrackerStatus s = tracker->status();
        const std::string state =
            std::string(trackerStateName(s.state)) + (s.detail.empty() ? "" : ": " + s.detail);
        if (state != lastState) {
            std::fprintf(stderr, "  %s\n", state.c_str());
            lastState = state;
        }
        if (s.state == TrackerState::Error) break;
    }
    for (const HandFrame& f : tracker->takeFrames()) {
        writer->write(f);
        if (f.handCount() > 0) ++withHands;
    }
    const TrackerStatus s = tracker->status();
    tracker->stop();
    writer->close();
    std::printf("recorded %ld frames from %s to %s\n", writer->framesWritten(),
                s.device.empty() ? source.c_str() : s.device.c_str(), out.c_str());
    if (s.messagesRejected > 0) {
        std::printf("skipped %ld messages:", s.messagesRejected);
        for (const auto& [reason, n] : s.rejectedByReason)
            std::printf(" %s %ld", reason.c_str(), n);
        std::printf("\n");
    }
    if (s.reconnects > 0) std::printf("reconnected %d times\n", s.reconnects);
    if (writer->framesWritten() > 0 && withHands == 0) {
        // frames without any hand are no recording of hands: say why, keep nothing
        std::remove(out.c_str());
        std::fprintf(
            stderr,
            "handson-cli record: %ld frames but no hand in any of them, %s not written: "
            "%s\n",
            writer->framesWritten(), out.c_str(),
            s.detail.empty() ? std::string(trackerStateName(s.state)).c_str() : s.detail.c_str());
        return kExitInputError;
    }
    if (writer->framesWritten() == 0) {
        std::remove(out.c_str());  // a header alone is no recording
        std::fprintf(
            stderr, "handson-cli record: no frame was recorded, %s not written: %s\n", out.c_str(),
            s.detail.empty() ? std::string(trackerStateName(s.state)).c_str() : s.detail.c_str());
        return kExitInputError;
    }
    return kExitOk;
}

}  // namespace handson::cli
