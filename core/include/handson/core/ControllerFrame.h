#pragma once
// The wands of the controller method (InteractionMethod::Controller): what a tracker hands over
// next to its hand frames, and what the simulation's controller binding reads.

#include <handson/core/Math.h>

#include <array>
#include <optional>

namespace handson {

/// An HTC Vive style wand: its pose (the wand points along its -z) and trigger.
struct ControllerState {
    Pose pose;
    double trigger = 0.0;  ///< [0, 1]
};

/// Controllers at one instant, for InteractionMethod::Controller.
struct ControllerFrame {
    std::array<std::optional<ControllerState>, 2> controllers;  ///< left, right
};

}  // namespace handson
