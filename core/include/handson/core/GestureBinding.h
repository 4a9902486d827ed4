#pragma once
// Gesture binding, the Leap Interaction Engine's grab (a baseline of the paper's comparison):
// a hand whose grab or pinch strength passes gestureGrab binds the nearest part within
// gestureReach of its grip point (between thumb and index tips) rigidly, and lets it go when
// the strength falls below gestureRelease, or the hand is lost or tracked anew. The skin still
// pushes parts; it never grasps them.

#include <handson/core/Interaction.h>

namespace handson {

class GestureBinding final : public Interaction {
  public:
    void update(StepContext& ctx, double time) override;
};

}  // namespace handson
