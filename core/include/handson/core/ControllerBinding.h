#pragma once
// Controller binding, the HTC Vive wand (a baseline of the paper's comparison): pressing the
// trigger past triggerPress binds the nearest part within controllerReach of the wand's tip, or
// else the first part its ray hits (controllerRayLength); releasing the trigger below
// triggerRelease, or the wand losing tracking, lets it go. No skin: the wand touches nothing.

#include <handson/core/Interaction.h>

namespace handson {

class ControllerBinding final : public Interaction {
  public:
    std::unique_ptr<Interaction> clone() const override {
        return std::make_unique<ControllerBinding>(*this);
    }
    bool touchesWithSkin() const override { return false; }
    void update(StepContext& ctx, double time) override;
};

}  // namespace handson
