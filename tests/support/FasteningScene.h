#pragma once
// A tapped block and an M8 bolt standing in the mouth of its hole (task "run-in": thread it in
// finger-tight), and the reference hand's script that runs it in by `regrips` grasps of a third
// of a turn each (tests/scenes/FasteningTrialTest.cpp, tests/records/ExperimentTest.cpp).

#include <string>

namespace handson::test {

inline const char* kTappedBlockScene = R"({
  "format": "handson-scene", "version": 1, "name": "tapped-block",
  "parts": [
    {"id": "bolt", "name": "M8 bolt", "shape": {"type": "hex_bolt", "length": 0.005}, "density": 7850,
     "pose": {"position": [0, 0.045, 0]},
     "thread": {"size": "M8", "length_mm": 5, "into": "hole", "in": "block"}}
  ],
  "fixtures": [
    {"id": "block", "shape": {"type": "box", "width": 0.08, "height": 0.04, "depth": 0.08},
     "pose": {"position": [0, 0.02, 0]}}
  ],
  "targets": [{"id": "hole", "pose": {"position": [0, 0.04, 0]}, "tolerance_mm": 2}],
  "tasks": [
    {"id": "run-in", "title": "Run the bolt in finger-tight", "time_limit_s": 200,
     "steps": [{"id": "in", "instruction": "Thread the bolt in by hand", "part": "bolt",
                "action": "thread"}]}
  ]
}
)";

inline std::string runInScript(int regrips) {
    std::string actions = R"({"do": "wait", "seconds": 0.3})";
    for (int i = 0; i < regrips; ++i) {
        actions += R"(,
    {"do": "reach", "part": "bolt", "depth_mm": 2.6},
    {"do": "grasp", "lift_mm": 0},
    {"do": "turn", "degrees": -120},
    {"do": "release"})";
    }
    return R"({"format": "handson-script", "version": 1, "scene": "tapped-block", "task": "run-in",
  "hand": "right", "rate_hz": 90, "start": [0.0, 0.2, 0.15], "actions": [)" +
           actions + "]}";
}

}  // namespace handson::test
