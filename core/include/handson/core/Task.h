#pragma once
// What a trainer asks of a trainee: targets where parts must go, and tasks made of steps (move
// this part to that target, or take it off), some of which must come before others, within a
// time limit. Scene files (scenes/) fill these; the task runner evaluates them every frame.

#include <handson/core/Fastening.h>
#include <handson/core/Math.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace handson {

struct Target {
    std::string id;
    Pose pose;                             ///< where the part's frame must be
    double positionTolerance = 0.01;       ///< m, > 0
    std::optional<double> angleTolerance;  ///< rad, > 0; empty: any orientation
    std::optional<Vec3> insertionAxis;     ///< unit, world: the last approach is along it
    bool snap = false;                     ///< released within tolerance: slides in and locks
};

enum class StepAction {
    Place,   ///< the part at its target, released, at rest
    Remove,  ///< the part taken off: moved farther than removeDistance from where it started
    /// fastening (Fastening.h; the part a threaded joint's fastener):
    Thread,   ///< threaded in and run down to its seat (finger-tight)
    Tighten,  ///< seated and tightened to `torque` within `torqueTolerance`
    Loosen,   ///< turned out of its thread and taken off (moved beyond removeDistance)
};
std::string_view stepActionName(StepAction a);

struct TaskStep {
    std::string id;
    std::string instruction;  ///< what the trainee reads
    std::string part;         ///< the part's id
    StepAction action = StepAction::Place;
    std::string target;              ///< the target's id, for Place
    double removeDistance = 0.10;    ///< m, for Remove and Loosen
    std::vector<std::string> after;  ///< ids of the steps that must be done first
    /// the instruction in other languages, by language tag ("zh-CN"): learning records carry
    /// them (app/xapi)
    std::map<std::string, std::string> instructions;
    double torque = 0.0;           ///< N·m, for Tighten (> 0)
    double torqueTolerance = 0.1;  ///< for Tighten: the share of `torque` either side
    /// the tool the step must be done with (Tighten: what turned it last as it tightened;
    /// Loosen: what broke it loose); empty: any, the hand included
    std::optional<ToolKind> tool;
};

struct Task {
    std::string id;
    std::string title;
    double timeLimit = 300.0;  ///< s, > 0
    std::vector<TaskStep> steps;
    std::map<std::string, std::string> titles;  ///< the title in other languages, by tag
};

}  // namespace handson
