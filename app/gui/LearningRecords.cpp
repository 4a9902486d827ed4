#include "LearningRecords.h"

#include <QPointer>

#include <functional>

namespace handson::gui {

namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

QString problemOf(const xapi::FlushResult& r) {
    QString problem = qs(r.error);
    for (const std::string& why : r.refusals)
        problem += (problem.isEmpty() ? "" : "; ") + qs(why);
    return problem;
}

}  // namespace

LearningRecords::LearningRecords(QObject* parent)
    : QObject(parent),
      thread_("learning-records"),
      sink_(std::make_shared<std::unique_ptr<xapi::XapiSink>>()) {
    text_ = tr("Learning records (xAPI): no LRS (File ▸ Learning record store)");
}

LearningRecords::~LearningRecords() {
    closing_ = true;
    cancel_ = true;  // a request in flight ends now, and every job still queued is quick
    // the sink (its SQLite connection) is closed on the thread that opened it, after the jobs
    thread_.close([sink = sink_] { sink->reset(); });
}

void LearningRecords::post(std::function<Outcome()> job, int generation) {
    ++pending_;
    thread_.post([self = QPointer<LearningRecords>(this), job = std::move(job), generation] {
        const Outcome o = job();
        SerialThread::reply<LearningRecords>(self, [o, generation](LearningRecords& me) {
            --me.pending_;
            if (generation == me.generation_) me.show(o);
            emit me.finished();
        });
    });
}

void LearningRecords::open(const xapi::LrsConfig& config, const std::string& queuePath) {
    const int generation = ++generation_;
    config_ = config;
    config_.secret.clear();  // what stays here is shown; the sink has the secret
    auto sink = sink_;
    std::atomic<bool>* cancel = &cancel_;
    const std::atomic<bool>* closing = &closing_;
    // what the older LRS is still waiting for ends now (its statements stay queued); the new
    // job, serial behind it, clears the flag
    cancel_ = true;
    if (config.endpoint.empty()) {
        post(
            [sink, cancel, closing] {
                if (!*closing) cancel->store(false);
                sink->reset();
                return Outcome{};
            },
            generation);
        show(Outcome{});
        return;
    }
    text_ = tr("Learning records (xAPI): sending what waits to %1…")
                .arg(qs(xapi::redactedEndpoint(config.endpoint)));
    emit statusChanged(text_);
    post(
        [sink, config, queuePath, cancel, closing] {
            if (!*closing) cancel->store(false);
            Outcome o;
            try {
                sink->reset();
                *sink = std::make_unique<xapi::XapiSink>(config, queuePath, cancel);
                o.open = true;
                const xapi::FlushResult r = (*sink)->flush();  // what waited since last time
                o.problem = problemOf(r);
                o.status = (*sink)->status();
            } catch (const std::exception& e) {
                sink->reset();
                o.open = false;
                o.problem = qs(e.what());
            }
            return o;
        },
        generation);
}

void LearningRecords::send(const records::TrialRecord& trial, const records::Trainee& trainee,
                           const std::string& pseudonym, const SceneDescription& scene) {
    if (!configured()) return;
    text_ = tr("Learning records (xAPI): sending trial %1 to %2…")
                .arg(trial.trialNumber)
                .arg(qs(xapi::redactedEndpoint(config_.endpoint)));
    emit statusChanged(text_);
    auto sink = sink_;
    auto names = std::make_shared<const SceneDescription>(scene);
    post(
        [sink, trial, trainee, pseudonym, names] {
            Outcome o;
            if (!*sink) {
                o.problem = "the LRS's queue is not open";
                return o;
            }
            o.open = true;
            try {
                const xapi::FlushResult r = (*sink)->send(trial, trainee, pseudonym, names.get());
                o.problem = problemOf(r);
                o.status = (*sink)->status();
            } catch (const std::exception& e) {
                o.problem = qs(e.what());
            }
            return o;
        },
        generation_);
}

void LearningRecords::show(const Outcome& o) {
    if (!configured()) {
        text_ = tr("Learning records (xAPI): no LRS (File ▸ Learning record store)");
    } else if (!o.open) {
        text_ = tr("Learning records (xAPI): off: %1").arg(o.problem);
    } else {
        const QString lrs = qs(xapi::redactedEndpoint(config_.endpoint));
        const xapi::QueueStatus& st = o.status;
        text_ = st.waiting == 0 ? tr("Learning records (xAPI): all sent to %1 (%2 trials)")
                                      .arg(lrs)
                                      .arg(st.trialsSent)
                                : tr("Learning records (xAPI): %1 statements waiting for %2")
                                      .arg(st.waiting)
                                      .arg(lrs);
        if (st.refused > 0) text_ += " " + tr("(%1 refused by the LRS)").arg(st.refused);
        if (!o.problem.isEmpty()) text_ += ": " + o.problem;
    }
    emit statusChanged(text_);
}

}  // namespace handson::gui
