#pragma once
// A stored trial's keyframes, for seeking: a copy of its run at each keyframe
// (TrialRun::atKeyframe, every TrialRun::kKeyframeSeconds of simulation), taken as one pass
// plays the whole input. A seek starts from the latest keyframe before its time (or from a run
// already nearer) and plays the rest: at most kKeyframeSeconds of frames, and the state is the
// one the trial itself had there, bit for bit (every run makes its keyframes at the same
// moments; a copy taken at one steps exactly as the run does).
//
// Thread-safe: one thread builds while others seek and read.

#include <handson/trial/TrialRun.h>

#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace handson {

/// A run of an input and the index of the input's frame it takes next.
struct TrialPosition {
    std::unique_ptr<TrialRun> run;
    std::size_t next = 0;
};

class TrialKeyframes {
  public:
    /// Makes a fresh run of the trial (the scene, task, method and settings the input is
    /// played with).
    using MakeRun = std::function<std::unique_ptr<TrialRun>()>;
    /// `input`: frames in memory (materialized()); `makeRun` is called by build() and by seeks
    /// before the first keyframe is in.
    TrialKeyframes(std::shared_ptr<const TrialInput> input, MakeRun makeRun);

    /// Plays the input from its first frame in the calling thread, keeping a copy of the run at
    /// each keyframe, until the frames end, the task ends, or `stop` (checked before each frame)
    /// says so. Call once.
    void build(const std::function<bool()>& stop = {});
    /// Whether build() went through the whole input.
    bool complete() const;
    /// Keyframes kept so far.
    std::size_t size() const;
    /// The input's time (s) up to which keyframes are kept: the last one's frame.
    double builtUntil() const;

    using Position = TrialPosition;
    /// The trial at `seconds`: every frame at or before it pushed (as playFrames() plays them
    /// from the first), from the latest keyframe on the way, or from `from` (a run of this
    /// input that has taken the frames before from.next) when that is further on the way.
    /// `stop` ends it early: the position is then where it got (at or before `seconds`).
    Position seek(double seconds, Position from = {}, const std::function<bool()>& stop = {});

  private:
    struct Keyframe {
        std::size_t next = 0;  ///< frames taken before it
        std::shared_ptr<const TrialRun> run;
    };
    /// Whether a run that has taken the frames before `next` is on the way to `seconds`.
    bool onTheWay(std::size_t next, double seconds) const;

    std::shared_ptr<const TrialInput> input_;
    MakeRun makeRun_;
    /// the largest frame time among the first k frames, for k = 1..n
    std::vector<double> latest_;
    mutable std::mutex mutex_;
    std::vector<Keyframe> keyframes_;  ///< by `next`
    bool complete_ = false;
};

}  // namespace handson
