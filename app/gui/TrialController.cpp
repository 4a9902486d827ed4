#include "TrialController.h"

#include <handson/devices/Recording.h>
#include <handson/devices/Sources.h>
#include <handson/records/TrialData.h>
#include <handson/scenes/Resources.h>

#include <QCoreApplication>
#include <QtConcurrent>

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace handson::gui {
namespace {

constexpr int kTickMs = 4;
constexpr double kFastBudgetSeconds = 0.012;  ///< simulation per tick at "as fast as possible"

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot be read");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TrialController::TrialController(QObject* parent) : QObject(parent) {
    connect(&seekWatcher_, &QFutureWatcher<std::shared_ptr<SeekResult>>::finished, this,
            &TrialController::seekDone);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &TrialController::tick);
    clock_.start();
    timer_.start(kTickMs);
}

TrialController::~TrialController() {
    if (seekCancel_) *seekCancel_ = true;
    if (keyframesCancel_) *keyframesCancel_ = true;
    seekWatcher_.waitForFinished();
    keyframesJob_.waitForFinished();
    if (tracker_) tracker_->stop();
}

void TrialController::setScene(const SceneDescription& scene, const std::string& taskId) {
    if (scene.tasks.empty())
        throw std::invalid_argument("scene " + scene.name + " has no task to run");
    const std::string task = taskId.empty() ? scene.tasks.front().id : taskId;
    if (!scene.task(task))
        throw std::invalid_argument("scene " + scene.name + " has no task '" + task + "'");
    scene_ = scene;
    task_ = task;
    counting_ = false;
    recompileScript();
    resetRun();
}

void TrialController::setTask(const std::string& taskId) {
    if (!scene_.task(taskId)) throw std::invalid_argument("no task '" + taskId + "'");
    task_ = taskId;
    counting_ = false;
    recompileScript();
    resetRun();
}

void TrialController::resetScene() {
    counting_ = false;
    resetRun(true);
}

void TrialController::setMethod(InteractionMethod method) {
    MethodVariant alone;
    alone.method = method;
    setVariant(alone);
}

void TrialController::setVariant(const MethodVariant& variant) {
    method_ = variant.method;
    settings_ = variant.settings();
    counting_ = false;
    recompileScript();  // a hand script pinches differently with gesture binding
    resetRun();
}

namespace {

// a .json file that says it is a hand script (docs/scene-format.md), not a recording
bool isHandScriptFile(const std::string& path) {
    const auto ends = [&](const char* suffix) {
        const std::string s(suffix);
        return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
    };
    if (!ends(".json") || ends(".meta.json")) return false;
    std::ifstream in(path, std::ios::binary);
    std::string head(512, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head.find("\"handson-script\"") != std::string::npos;
}

}  // namespace

std::pair<TrialInput, records::StoredInput> TrialController::compileScript(
    const std::string& file, std::optional<unsigned> seed) const {
    const std::string path = file.empty() ? referenceScript(scene_.name, task_) : file;
    if (path.empty()) throw std::runtime_error("task " + task_ + " has no reference hand script");
    const std::string text = readText(path);
    // the window seeks and replays: its frames are held in memory
    TrialInput frames = materialized(scriptTrialInput(text, path, scene_, method_, seed, task_));
    records::StoredInput keep = records::storeScript(text, path, seed, frames.description);
    return {std::move(frames), std::move(keep)};
}

void TrialController::recompileScript() {
    if (input_ != InputKind::Script || scene_.name.empty()) return;
    try {
        auto [frames, stored] = compileScript(scriptFile_, seed_);
        frames_ = std::make_shared<const TrialInput>(std::move(frames));
        stored_ = std::move(stored);
    } catch (const std::exception& e) {
        // this scene or task has no script to play: the desktop hand instead
        emit notice(tr("The hand script cannot be used here (%1): the desktop hand is the input.")
                        .arg(QString::fromStdString(e.what())));
        setInput(InputKind::Desktop);
    }
}

void TrialController::setInput(InputKind kind, const QString& file, std::optional<unsigned> seed,
                               const records::StoredInput* stored) {
    TrialInput frames;
    records::StoredInput keep;
    std::unique_ptr<Tracker> tracker;
    switch (kind) {
        case InputKind::Script:
            std::tie(frames, keep) = compileScript("", seed);
            seed_ = seed;
            scriptFile_.clear();
            break;
        case InputKind::Recording:
            // a hand script of the user's own (as `handson-cli run --input FILE.json` takes
            // it): compiled against the scene and method like the reference script
            if (isHandScriptFile(file.toStdString())) {
                std::tie(frames, keep) = compileScript(file.toStdString(), seed);
                seed_ = seed;
                scriptFile_ = file.toStdString();
                kind = InputKind::Script;
                break;
            }
            {
                auto source = openRecording(file.toStdString());
                frames.frames = readAllFrames(*source);
                frames.description = source->description();
                if (frames.frames.empty())
                    throw std::runtime_error(file.toStdString() + ": no frames");
                const double t0 = frames.frames.front().timestamp;
                for (HandFrame& f : frames.frames)
                    f.timestamp -= t0;
                keep = records::storeFrames(frames);
                scriptFile_.clear();
                break;
            }
        case InputKind::Replay: {
            if (!stored) throw std::runtime_error("no stored trial to replay");
            frames = materialized(records::restoreInput(*stored, scene_, method_));
            keep = *stored;
            break;
        }
        case InputKind::Desktop: {
            tracker = std::make_unique<DesktopHandTracker>(DesktopHandSettings{}, 90.0);
            break;
        }
        case InputKind::Leap:
        case InputKind::OpenXr: {
            SourceChoice choice;
            choice.kind = kind == InputKind::Leap ? "leap" : "openxr";
            tracker = makeTracker(choice);
            break;
        }
    }
    if (tracker_) tracker_->stop();
    tracker_ = std::move(tracker);
    desktop_ = dynamic_cast<DesktopHandTracker*>(tracker_.get());
    if (tracker_) tracker_->start();
    lastState_ = TrackerState::Stopped;
    frames_ = std::make_shared<const TrialInput>(std::move(frames));
    stored_ = std::move(keep);
    input_ = kind;
    counting_ = false;
    resetRun();
}

void TrialController::prepareReplay(const records::TrialRecord& trial) {
    if (trial.scene != scene().name)
        setScene(findScene(trial.scene), trial.task);
    else if (trial.task != task())
        setTask(trial.task);
    setVariant(methodVariantFromName(trial.method));
    setInput(InputKind::Replay, {}, {}, &trial.input);
}

void TrialController::setSpeed(double speed) {
    speed_ = speed < 0.0 ? 0.0 : speed;
}

void TrialController::setPaused(bool paused) {
    paused_ = paused;
}

double TrialController::inputDuration() const {
    return !frames_ || frames_->frames.empty() ? 0.0 : frames_->frames.back().timestamp;
}

double TrialController::lastStepMs() const {
    return run_ ? run_->lastStepMs() : 0.0;
}

std::optional<TrackerStatus> TrialController::trackerStatus() const {
    if (!tracker_) return std::nullopt;
    return tracker_->status();
}

QString TrialController::inputDescription() const {
    if (tracker_) return QString::fromStdString(tracker_->kind());
    return frames_ ? QString::fromStdString(frames_->description) : QString();
}

void TrialController::resetRun(bool sameTrial) {
    // a seek still working is for the run this one replaces
    ++seekToken_;
    if (seekCancel_) *seekCancel_ = true;
    pendingSeek_.reset();
    if (!sameTrial || !keyframes_) rebuildKeyframes();
    if (scene_.name.empty()) return;
    // the new run before the old one goes: the part models stay cached between them
    auto fresh = std::make_unique<TrialRun>(scene_, task_, method_,
                                            inputDescription().toStdString(), settings_);
    run_ = std::move(fresh);
    ++generation_;
    next_ = 0;
    playhead_ = 0.0;
    liveOrigin_.reset();
    liveFrames_.clear();
    emit advanced();
}

void TrialController::rebuildKeyframes() {
    if (keyframesCancel_) *keyframesCancel_ = true;  // the old ones finish on their own
    keyframes_.reset();
    keyframesCancel_.reset();
    if (tracker_ || scene_.name.empty() || !frames_ || frames_->frames.empty()) return;
    keyframes_ = std::make_shared<TrialKeyframes>(
        frames_, [scene = scene_, task = task_, method = method_, settings = settings_,
                  description = inputDescription().toStdString()] {
            return std::make_unique<TrialRun>(scene, task, method, description, settings);
        });
    keyframesCancel_ = std::make_shared<std::atomic<bool>>(false);
    keyframesJob_ = QtConcurrent::run([keyframes = keyframes_, cancel = keyframesCancel_] {
        keyframes->build([&cancel] { return cancel->load(); });
    });
}

void TrialController::startTrial() {
    if (scene_.name.empty()) throw std::runtime_error("no scene is loaded");
    resetRun(true);
    counting_ = true;
    paused_ = false;
    emit trialStarted();
}

void TrialController::abortTrial() {
    counting_ = false;
    resetRun(true);
}

void TrialController::seek(double seconds) {
    if (tracker_ || scene_.name.empty() || !keyframes_) return;  // live sources cannot seek
    if (seeking_) {
        // the newest seek wins: the one running stops where it is and this one follows it
        pendingSeek_ = seconds;
        *seekCancel_ = true;
        return;
    }
    startSeek(seconds);
}

void TrialController::startSeek(double seconds) {
    // from the latest keyframe before it, or on from where the run is when that is nearer
    // (TrialKeyframes::seek); the run goes to the worker: nothing is shown or pushed meanwhile
    // (held through a shared pointer: Qt 5's QtConcurrent::run copies what it runs)
    auto held = std::make_shared<TrialKeyframes::Position>();
    held->run = std::move(run_);
    held->next = next_;
    seeking_ = true;
    seekCancel_ = std::make_shared<std::atomic<bool>>(false);
    seekWatcher_.setFuture(
        QtConcurrent::run([held, seconds, frames = frames_, keyframes = keyframes_,
                           cancel = seekCancel_, token = seekToken_]() {
            auto out = std::make_shared<SeekResult>();
            out->token = token;
            const TrialRun* before = held->run.get();
            TrialKeyframes::Position at =
                keyframes->seek(seconds, std::move(*held), [&cancel] { return cancel->load(); });
            out->fresh = at.run.get() != before;
            out->run = std::move(at.run);
            out->next = at.next;
            // stopped by a newer seek: the playhead is the last frame it pushed
            out->playhead =
                *cancel ? (at.next > 0 ? frames->frames[at.next - 1].timestamp : 0.0) : seconds;
            return out;
        }));
}

void TrialController::seekDone() {
    const std::shared_ptr<SeekResult> result = seekWatcher_.result();
    const std::optional<double> pending = pendingSeek_;
    pendingSeek_.reset();
    seeking_ = false;
    // a result for a run that was replaced while it worked is dropped
    const bool current = result->token == seekToken_;
    if (current) {
        run_ = std::move(result->run);
        next_ = result->next;
        playhead_ = result->playhead;
        if (result->fresh) ++generation_;
    }
    if (pending) {
        startSeek(*pending);  // the seek that replaced this one goes on from here
        return;
    }
    if (current) emit advanced();
}

void TrialController::pushFrame(const HandFrame& frame, const ControllerFrame& controllers) {
    if (!run_) return;
    if (run_->finished()) {
        if (counting_) return;
        resetRun(true);  // free play reached the goal: start over
    }
    run_->push(frame, controllers);
    ++rateFrames_;
    if (counting_ && tracker_) liveFrames_.push_back(frame);
    if (counting_ && run_->finished()) finish();
}

void TrialController::finish() {
    counting_ = false;
    if (!run_) return;
    const TrialReport report = run_->report();
    if (input_ == InputKind::Replay) {
        emit notice(tr("Replay ended at %1 s.").arg(run_->time(), 0, 'f', 1));
        return;
    }
    records::StoredInput input = stored_;
    if (tracker_) {
        TrialInput live;
        live.frames = liveFrames_;
        live.description = tracker_->kind() + " (" + tracker_->status().device + ")";
        input = records::storeFrames(live);
    }
    emit trialFinished(report, input);
}

void TrialController::tick() {
    const double now = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
    const double dt = now - lastTick_;
    lastTick_ = now;
    if (now - rateWindowStart_ >= 1.0) {
        simRate_ = static_cast<double>(rateFrames_) / (now - rateWindowStart_);
        rateWindowStart_ = now;
        rateFrames_ = 0;
    }
    if (!run_) return;
    const long before = run_->frames();
    if (tracker_) {
        if (desktop_) desktop_->update();
        const TrackerStatus status = tracker_->status();
        if (status.state != lastState_) {
            if (status.state == TrackerState::Disconnected || status.state == TrackerState::Error ||
                (status.state == TrackerState::HandsLost && counting_)) {
                emit notice(
                    tr("%1: %2 %3")
                        .arg(QString::fromStdString(tracker_->kind()),
                             QString::fromStdString(std::string(trackerStateName(status.state))),
                             QString::fromStdString(status.detail)));
            }
            lastState_ = status.state;
        }
        for (HandFrame f : tracker_->takeFrames()) {
            if (!liveOrigin_) liveOrigin_ = f.timestamp - 1.0 / 90.0;
            f.timestamp -= *liveOrigin_;
            pushFrame(f, tracker_->latestControllers());
        }
    } else if (!paused_ && counting_) {
        const bool fast = speed_ <= 0.0;
        if (!fast) playhead_ += dt * speed_;
        const double budgetEnd = now + kFastBudgetSeconds;
        FrameCursor cursor(*frames_, next_);
        const auto overBudget = [&] {
            return static_cast<double>(clock_.nsecsElapsed()) * 1e-9 > budgetEnd;
        };
        const long pushed =
            fast ? playFrames(*run_, cursor, std::numeric_limits<double>::infinity(), overBudget)
                 : playFrames(*run_, cursor, playhead_);
        next_ = cursor.index();
        rateFrames_ += pushed;
        if (fast && pushed > 0) playhead_ = frames_->frames[next_ - 1].timestamp;
        // the trial ended, or the input ran out first
        if (run_->finished() || next_ >= frames_->frames.size()) finish();
    }
    if (run_ && run_->frames() != before) emit advanced();
}

}  // namespace handson::gui
