#pragma once
// Drives both virtual hands from HandFrames: interpolates the skeleton between tracker frames,
// and at every fixed substep skins the particles' vertices (eq. 1) and steps the particles
// (eq. 2, 5). The whole skin (every vertex, for drawing) is skinned only when asked for: skin().
// Time comes only from the frames' timestamps, never from the clock: the same frames give the
// same states, bit for bit.

#include <handson/core/HandModel.h>
#include <handson/core/SkinParticles.h>
#include <handson/core/Skinning.h>

#include <functional>
#include <memory>
#include <optional>

namespace handson {

/// The mutable state of one hand.
struct HandState {
    bool active = false;
    long activation = 0;  ///< counts the times this hand became tracked (a new hand each time)
    std::shared_ptr<const HandModel> model;
    TrackedHand tracked;  ///< the last tracker hand (grab, pinch, confidence ...)
    SkeletonPose pose;    ///< bone transforms at the current substep
    /// The skeleton as it touches, is skinned and drawn: `pose`, with fingers that a contact
    /// adjustment stopped at the surface of what the hand holds (FingerStop.h). The grasp is
    /// decided from `pose`, where the tracker puts the hand.
    SkeletonPose contactPose;
    SkeletonPose fromPose;             ///< pose at the previous tracker frame (interpolation start)
    SkeletonPose targetPose;           ///< pose at the latest tracker frame (interpolation end)
    double lastSeen = 0.0;             ///< s, timestamp of the latest frame that had this hand
    Vec3 palmVelocity = Vec3::Zero();  ///< m/s, from the substep poses
    /// m/s, the palm's velocity averaged over the last ~40 ms (what a part let go leaves with)
    Vec3 releaseVelocity = Vec3::Zero();
    Vec3 previousPalm = Vec3::Zero();  ///< palm position at the previous substep
    double stiffness = 0.5;            ///< beta of eq. 5 at the current substep
    SkinMatrices skinMatrices{};
    /// Skinned vertices, one per skin vertex; at each substep only the particles' vertices are
    /// skinned (what physics reads). Every vertex: HandSimulator::skin().
    std::vector<Vec3> particleSkin;
    ParticleState particles;
    long poseVersion = 0;  ///< counts the substeps (and activations) that moved this hand
};

struct SimulationStats {
    long frames = 0;                      ///< frames pushed
    long substeps = 0;                    ///< fixed substeps run
    long handSubsteps = 0;                ///< substeps times active hands
    double maxParticleOffset = 0.0;       ///< m, largest particle-to-vertex distance seen
    double skinAndParticleSeconds = 0.0;  ///< wall time spent skinning and stepping particles
    std::array<long, 2> activations{};    ///< times each side (left, right) became tracked
    long gaps = 0;                        ///< pauses longer than maxFrameGap (not simulated)
};

class HandSimulator {
  public:
    /// With `calibrate`, a hand's model is built from the first tracked frame of its side
    /// (bone lengths and knuckles); otherwise from the default adult hand.
    explicit HandSimulator(const HandSettings& settings = {}, bool calibrate = true);

    /// Uses `model` for its side instead of building one on first sight.
    void setModel(std::shared_ptr<const HandModel> model);

    /// Advances the hands to `frame.timestamp` in fixed substeps: beginFrame(), then substep()
    /// while substepDue(), then endFrame(). The frame must have passed a FrameGate (finite,
    /// increasing time). A span longer than settings().timing.maxFrameGap is a pause: it is not
    /// simulated, the hands restart at this frame. Returns the number of substeps run (at most
    /// maxFrameGap / substep).
    int push(const HandFrame& frame);

    /// The steps of push(), for a caller that runs its own passes after each substep (the
    /// Simulation). False when the frame starts the hands anew (the first frame, a pause) or is
    /// not later than the last: nothing is due, and no endFrame() is needed.
    bool beginFrame(const HandFrame& frame);
    /// Whether another substep is due before the frame's time.
    bool substepDue() const;
    /// Turns the pose a hand touches with (HandState::contactPose) at a substep: given a side
    /// and that pose, a copy of the tracked one, it may change the pose.
    using ContactAdjust = std::function<void(Side, SkeletonPose&)>;
    /// Advances the hands one substep; returns its time (s). `adjust`, if any, shapes each
    /// active hand's contact pose before it is skinned.
    double substep(const ContactAdjust& adjust = {});
    /// Completes the frame begun: the hands' new target poses, hands that re-appear.
    void endFrame();

    /// Contacts push a skin particle out of a part: by `depth` (m) along `normal`, and it stops
    /// moving inward.
    void pushOut(Side side, int particle, double depth, const Vec3& normal);

    const HandState& hand(Side s) const { return hands_[sideIndex(s)]; }
    /// Every skin vertex of `s` at the current substep (skinned on the first call after the
    /// hand moved). Empty before the hand was first tracked.
    const std::vector<Vec3>& skin(Side s) const;
    const HandSettings& settings() const { return settings_; }
    const SimulationStats& stats() const { return stats_; }
    double time() const { return simTime_; }

  private:
    void activate(HandState& h, const TrackedHand& tracked, double time);
    /// The simulation's time set to `frame`'s, its hands tracked anew where it puts them.
    void restartAt(const HandFrame& frame);
    void step(HandState& h);

    HandSettings settings_;
    bool calibrate_;
    std::array<HandState, 2> hands_{};
    bool started_ = false;
    double frameTime_ = 0.0;  ///< timestamp of the latest frame
    double simTime_ = 0.0;
    SimulationStats stats_;
    // the frame in progress (beginFrame .. endFrame)
    bool inFrame_ = false;
    double targetTime_ = 0.0;
    std::array<std::optional<TrackedHand>, 2> appearing_{};  ///< hands that re-appear at its end
    int frameSteps_ = 0;
    // the whole skin, skinned when asked for
    struct FullSkin {
        std::vector<Vec3> vertices;
        long version = -1;
    };
    mutable std::array<FullSkin, 2> fullSkin_{};
};

}  // namespace handson
