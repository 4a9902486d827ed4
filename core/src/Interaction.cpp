#include <handson/core/AssistedGrasp.h>
#include <handson/core/ControllerBinding.h>
#include <handson/core/GestureBinding.h>
#include <handson/core/Interaction.h>

namespace handson {

std::unique_ptr<Interaction> makeInteraction(InteractionMethod m) {
    switch (m) {
        case InteractionMethod::Ours:
            return std::make_unique<AssistedGrasp>(true);
        case InteractionMethod::Physics:
            return std::make_unique<AssistedGrasp>(false);
        case InteractionMethod::Gesture:
            return std::make_unique<GestureBinding>();
        case InteractionMethod::Controller:
            return std::make_unique<ControllerBinding>();
    }
    return std::make_unique<AssistedGrasp>(true);
}

}  // namespace handson
