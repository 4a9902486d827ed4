#pragma once
// Gesture binding (a baseline of the paper's comparison): a part is bound rigidly to the hand
// that grabs it, and let go when the hand lets go, is lost or is tracked anew. The skin still
// pushes parts; it never grasps them. Two rules (HandSettings::gestureRule):
//
// - GestureRule::GrabClassifier, the Leap Interaction Engine's heuristic grab classifier as
//   Ultraleap built it (GrabClassifierHeuristics, Interaction Engine for Unity; constants
//   below, in HandSettings): each fingertip is a probe, a capsule along its last bone (10 mm
//   radius, the thumb's 15 mm); a probe is inside a part when it overlaps it while its finger
//   is curled within a band (its tip's direction against the hand's: -0.1 to 0.65) and closing
//   (not extending); once inside it stays inside until the finger uncurls past where it went
//   in (the thumb 0.05 stickier); the part is grabbed while the thumb and another finger are
//   inside, near the hand (10 cm), and not within 0.2 s of its last release.
// - GestureRule::Strength, HandsOn's earlier stand-in: grab or pinch strength above
//   gestureGrab binds the nearest part within gestureReach of the point between thumb and
//   index tips, below gestureRelease lets it go.

#include <handson/core/HandFrame.h>
#include <handson/core/Interaction.h>

#include <array>
#include <vector>

namespace handson {

class GestureBinding final : public Interaction {
  public:
    std::unique_ptr<Interaction> clone() const override {
        return std::make_unique<GestureBinding>(*this);
    }
    void update(StepContext& ctx, double time) override;

  private:
    void updateStrength(StepContext& ctx, double time);
    void updateClassifier(StepContext& ctx, double time);

    // one hand's classifier on one part: its five probes
    struct Probe {
        bool inside = false;
        double curl = 0.0;          // where it went in, plus the stickiness
        double previousCurl = 1.0;  // last substep's
    };
    struct Classifier {
        std::array<Probe, kFingerCount> probes{};
        double sinceRelease = 1e9;  // s
        bool grabbing = false;
    };
    std::vector<std::array<Classifier, 2>> classifiers_;  // per part, per hand
};

}  // namespace handson
