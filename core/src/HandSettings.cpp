#include <handson/core/HandSettings.h>

#include <stdexcept>

namespace handson {

std::string_view methodName(InteractionMethod m) {
    switch (m) {
        case InteractionMethod::Ours:
            return "ours";
        case InteractionMethod::Physics:
            return "physics";
        case InteractionMethod::Gesture:
            return "gesture";
        case InteractionMethod::Controller:
            return "controller";
    }
    return "?";
}

InteractionMethod methodFromName(const std::string& name) {
    for (InteractionMethod m : {InteractionMethod::Ours, InteractionMethod::Physics,
                                InteractionMethod::Gesture, InteractionMethod::Controller}) {
        if (methodName(m) == name) return m;
    }
    throw std::invalid_argument("unknown method '" + name +
                                "' (ours, physics, gesture or controller)");
}

}  // namespace handson
