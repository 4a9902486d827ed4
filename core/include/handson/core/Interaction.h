#pragma once
// One interface for the interaction methods the paper compares: after the contact pass of each
// substep, a method decides which parts are held, by whom, and how (PartStatus). Implemented by
// the assisted grasp (AssistedGrasp.h: ours, and the physics-only ablation), gesture binding
// (GestureBinding.h) and controller binding (ControllerBinding.h).

#include <handson/core/HandSettings.h>

#include <memory>

namespace handson {

struct StepContext;

class Interaction {
  public:
    virtual ~Interaction() = default;
    /// The method in the same state (a keyframe's copy of the simulation).
    virtual std::unique_ptr<Interaction> clone() const = 0;
    /// Whether the skin and bones touch the parts (the contact pass runs) with this method.
    virtual bool touchesWithSkin() const { return true; }
    /// The grasp state of every part at the substep at `time` (s), after the contact pass.
    virtual void update(StepContext& ctx, double time) = 0;
};

/// The method `m` of the settings.
std::unique_ptr<Interaction> makeInteraction(InteractionMethod m);

}  // namespace handson
