#pragma once
// The simulation behind the window: a scene's task run frame by frame (scenes' TrialRun) from
// the chosen input — the desktop hand, the task's hand script, a recording, a stored trial being
// replayed, the Leap Motion service or OpenXR — at its fixed step, decoupled from rendering.
// A QTimer ticks every few milliseconds and pushes the frames that are due; the window renders
// on its own timer. Between trials the scene is live (the hand can touch parts); Start begins a
// fresh trial at time zero.

#include <handson/devices/DesktopHand.h>
#include <handson/devices/Tracker.h>
#include <handson/records/Records.h>
#include <handson/trial/TrialKeyframes.h>
#include <handson/trial/TrialRun.h>

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <memory>
#include <optional>
#include <utility>

namespace handson::gui {

enum class InputKind { Desktop, Script, Recording, Replay, Leap, OpenXr };

class TrialController : public QObject {
    Q_OBJECT
  public:
    explicit TrialController(QObject* parent = nullptr);
    ~TrialController() override;

    /// Shows `scene` with `taskId` (the first task when empty), keeping the input (a hand script
    /// is compiled again for the scene, task and method). Throws std::invalid_argument.
    void setScene(const SceneDescription& scene, const std::string& taskId);
    void setTask(const std::string& taskId);
    /// The method alone (its own hand settings).
    void setMethod(InteractionMethod method);
    /// A method with an ablation's settings ("ours+no-bind"): how a stored ablation trial
    /// replays. setMethod() goes back to the method alone.
    void setVariant(const MethodVariant& variant);
    /// Chooses the input. Script: the task's reference script (varied as trainee `seed` when
    /// given). Recording: `file`. Replay: `stored` (a trial from the records). Throws
    /// std::runtime_error with a message for an input that cannot be used (a broken file, no
    /// runtime); the previous input stays.
    void setInput(InputKind kind, const QString& file = {}, std::optional<unsigned> seed = {},
                  const records::StoredInput* stored = nullptr);
    /// A stored trial as the input: its scene (found by name) and task, its method and
    /// ablation, its recorded input, ready to start. Throws as setScene and setInput do.
    void prepareReplay(const records::TrialRecord& trial);
    /// Playback speed of scripts, recordings and replays: 1 real time, 0 as fast as possible.
    void setSpeed(double speed);
    void setPaused(bool paused);
    /// Replays and scripts: jump to `seconds`, in the background (the window stays responsive;
    /// run() is empty until it is there). From the latest keyframe before it (keyframes(),
    /// built in the background as the input is chosen), or from where the run is when that is
    /// nearer: either way the state is the one playing reaches, bit for bit. A seek while one
    /// works replaces it.
    void seek(double seconds);
    /// From seek() until its result (and any seek that replaced it) is in run().
    bool seeking() const { return seeking_; }
    /// The keyframes of the input being played (scripts, recordings, replays; null for live
    /// sources), as far as they are built.
    const TrialKeyframes* keyframes() const { return keyframes_.get(); }

    /// A fresh trial from time zero, counting toward the task.
    void startTrial();
    /// Ends the current trial without a result (it is not saved).
    void abortTrial();
    /// Puts every part back where the scene has it (a part that fell to the floor among them):
    /// a fresh live run, between trials.
    void resetScene();

    bool trialRunning() const { return counting_; }
    bool paused() const { return paused_; }
    InputKind input() const { return input_; }
    InteractionMethod method() const { return method_; }
    const HandSettings& handSettings() const { return settings_; }
    const SceneDescription& scene() const { return scene_; }
    const std::string& task() const { return task_; }
    const TrialRun* run() const { return run_.get(); }
    /// Changes whenever run() is a new run (a new trial, scene, task, method or input).
    long runGeneration() const { return generation_; }
    /// Seconds of the input (scripts, recordings, replays; 0 for live sources).
    double inputDuration() const;
    double playhead() const { return playhead_; }
    /// Frames a second simulated over the last second, and the last frame's simulation time.
    double simulationRate() const { return simRate_; }
    double lastStepMs() const;
    std::optional<TrackerStatus> trackerStatus() const;
    DesktopHandTracker* desktopHand() { return desktop_; }
    QString inputDescription() const;

  signals:
    /// Frames were simulated (the view should follow).
    void advanced();
    /// A counted trial ended (succeeded, failed on time, or its input ran out), with what drove
    /// it, ready for the records.
    void trialFinished(const handson::TrialReport& report,
                       const handson::records::StoredInput& input);
    void trialStarted();
    /// Something the trainee should read (a tracker that went away, an input that ended).
    void notice(const QString& text);

  private:
    void tick();
    /// The hand script `file` (empty: the task's reference script) for this scene and method
    /// as the trainee `seed`, and its stored form.
    std::pair<TrialInput, records::StoredInput> compileScript(const std::string& file,
                                                              std::optional<unsigned> seed) const;
    /// With the script input: compiles it again after a scene, task or method change.
    void recompileScript();
    /// A fresh run. `sameTrial`: the scene, task, method and input are the ones the keyframes
    /// were built for (they are kept); otherwise they are built again.
    void resetRun(bool sameTrial = false);
    void rebuildKeyframes();
    void finish();
    void pushFrame(const HandFrame& frame, const ControllerFrame& controllers);
    void startSeek(double seconds);
    void seekDone();

    SceneDescription scene_;
    std::string task_;
    InteractionMethod method_ = InteractionMethod::Ours;
    HandSettings settings_;  // the hand's: the method's own, or an ablation's (setVariant)
    InputKind input_ = InputKind::Desktop;
    std::unique_ptr<TrialRun> run_;
    long generation_ = 0;
    bool counting_ = false;
    bool paused_ = false;
    double speed_ = 1.0;
    // scripted inputs: frames from t = 0, played by the playhead
    std::shared_ptr<const TrialInput> frames_ = std::make_shared<const TrialInput>();
    std::optional<unsigned> seed_;  ///< the script's synthetic trainee
    /// a hand script file the user chose (the Recording input given a .json hand script);
    /// empty: the task's reference script
    std::string scriptFile_;
    records::StoredInput stored_;
    std::size_t next_ = 0;
    double playhead_ = 0.0;
    // live inputs: a tracker, its frames rebased to the run's start
    std::unique_ptr<Tracker> tracker_;
    DesktopHandTracker* desktop_ = nullptr;  ///< tracker_, when it is the desktop hand
    std::optional<double> liveOrigin_;
    std::vector<HandFrame> liveFrames_;  ///< a counted trial's frames, kept for the records
    TrackerState lastState_ = TrackerState::Stopped;

    // a seek in the background
    struct SeekResult {
        std::unique_ptr<TrialRun> run;
        std::size_t next = 0;
        double playhead = 0.0;
        long token = 0;
        bool fresh = false;  ///< a new run (a backward seek)
    };
    QFutureWatcher<std::shared_ptr<SeekResult>> seekWatcher_;
    std::shared_ptr<std::atomic<bool>> seekCancel_;
    std::optional<double> pendingSeek_;
    bool seeking_ = false;
    long seekToken_ = 0;  ///< changes with every resetRun(): a seek's result is for its run
    std::shared_ptr<TrialKeyframes> keyframes_;
    std::shared_ptr<std::atomic<bool>> keyframesCancel_;
    QFuture<void> keyframesJob_;

    QTimer timer_;
    QElapsedTimer clock_;
    double lastTick_ = 0.0;
    double rateWindowStart_ = 0.0;
    long rateFrames_ = 0;
    double simRate_ = 0.0;
};

}  // namespace handson::gui
