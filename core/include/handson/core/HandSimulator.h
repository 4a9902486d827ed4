#pragma once
// Drives both virtual hands from HandFrames: interpolates the skeleton between tracker frames,
// and at every fixed substep skins the mesh (eq. 1) and steps the particles (eq. 2, 5).
// Time comes only from the frames' timestamps, never from the clock: the same frames give the
// same states, bit for bit.

#include <handson/core/HandModel.h>
#include <handson/core/SkinParticles.h>
#include <handson/core/Skinning.h>

#include <functional>
#include <memory>

namespace handson {

/// The mutable state of one hand.
struct HandState {
    bool active = false;
    long activation = 0;  ///< counts the times this hand became tracked (a new hand each time)
    std::shared_ptr<const HandModel> model;
    TrackedHand tracked;               ///< the last tracker hand (grab, pinch, confidence ...)
    SkeletonPose pose;                 ///< bone transforms at the current substep
    SkeletonPose fromPose;             ///< pose at the previous tracker frame (interpolation start)
    SkeletonPose targetPose;           ///< pose at the latest tracker frame (interpolation end)
    double lastSeen = 0.0;             ///< s, timestamp of the latest frame that had this hand
    Vec3 palmVelocity = Vec3::Zero();  ///< m/s, from the substep poses
    Vec3 previousPalm = Vec3::Zero();  ///< palm position at the previous substep
    double stiffness = 0.5;            ///< beta of eq. 5 at the current substep
    SkinMatrices skinMatrices{};
    std::vector<Vec3> skin;  ///< skinned vertices at the current substep
    ParticleState particles;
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

    /// Called after each substep's skin and particle update, with the substep's time: where the
    /// contacts and the rigid bodies step (see Simulation).
    using SubstepHook = std::function<void(HandSimulator&, double time)>;

    /// Advances the simulation to `frame.timestamp` in fixed substeps. The frame must have passed
    /// a FrameGate (finite, increasing time). A span longer than settings().timing.maxFrameGap
    /// is a pause: it is not simulated, the hands restart at this frame. Returns the number of
    /// substeps run (at most maxFrameGap / substep).
    int push(const HandFrame& frame, const SubstepHook& afterSubstep = {});

    const HandState& hand(Side s) const { return hands_[sideIndex(s)]; }
    /// Mutable state, for contacts that push particles out of parts.
    HandState& hand(Side s) { return hands_[sideIndex(s)]; }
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
};

}  // namespace handson
