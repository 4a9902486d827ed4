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

std::string_view releaseReasonName(ReleaseReason r) {
    switch (r) {
        case ReleaseReason::None:
            return "none";
        case ReleaseReason::Opened:
            return "opened";
        case ReleaseReason::SkinLeft:
            return "skin-left";
        case ReleaseReason::NotEnclosed:
            return "not-enclosed";
        case ReleaseReason::TooWeak:
            return "too-weak";
        case ReleaseReason::HandGone:
            return "hand-gone";
        case ReleaseReason::PalmsParted:
            return "palms-parted";
        case ReleaseReason::Fixed:
            return "fixed";
    }
    return "none";
}

}  // namespace handson
