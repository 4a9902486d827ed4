#include <handson/core/PartState.h>

namespace handson {

std::string_view graspStateName(GraspState s) {
    switch (s) {
        case GraspState::Free:
            return "free";
        case GraspState::Touched:
            return "touched";
        case GraspState::Grasped:
            return "grasped";
        case GraspState::Bound:
            return "bound";
        case GraspState::Released:
            return "released";
    }
    return "?";
}

}  // namespace handson
