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

std::string_view graspRuleName(GraspRule r) {
    return r == GraspRule::TrackedContacts ? "tracked-contacts" : "skin-aperture";
}

GraspRule graspRuleFromName(const std::string& name) {
    for (GraspRule r : {GraspRule::TrackedContacts, GraspRule::SkinAperture}) {
        if (graspRuleName(r) == name) return r;
    }
    throw std::invalid_argument("unknown grasp rule '" + name +
                                "' (tracked-contacts or skin-aperture)");
}

std::string_view gestureRuleName(GestureRule r) {
    return r == GestureRule::GrabClassifier ? "grab-classifier" : "strength";
}

GestureRule gestureRuleFromName(const std::string& name) {
    for (GestureRule r : {GestureRule::GrabClassifier, GestureRule::Strength}) {
        if (gestureRuleName(r) == name) return r;
    }
    throw std::invalid_argument("unknown gesture rule '" + name +
                                "' (grab-classifier or strength)");
}

}  // namespace handson
