#pragma once
// What the passes of one substep work on: the constant part models, the per-part state they
// write, the rigid bodies, the holders (hands or wands) and the measures. The Simulation makes
// one for each substep and hands it to the contact pass, the interaction method, the follow and
// the measures, in that order.

#include <handson/core/Effectors.h>
#include <handson/core/Measures.h>
#include <handson/core/PartModel.h>
#include <handson/core/PartState.h>
#include <handson/core/PhysicsWorld.h>

#include <vector>

namespace handson {

struct StepContext {
    const HandSettings& settings;
    const HandSimulator& hands;
    const Effectors& effectors;
    PhysicsWorld& physics;
    const std::vector<PartModel>& models;
    std::vector<PartState>& parts;
    SimulationMetrics& metrics;

    const PartModel& model(std::size_t i) const { return models[i]; }
    PartState& part(std::size_t i) { return parts[i]; }
};

}  // namespace handson
