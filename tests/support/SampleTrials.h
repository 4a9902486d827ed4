#pragma once
// Trials with every field filled, for the records suites.

#include <handson/records/Records.h>

#include <string>

namespace handson::test {

/// Trial `i` of a trainee: distinct values in every field, input bytes that are not text.
inline records::TrialRecord sampleTrial(const std::string& traineeId, int i,
                                        const std::string& method = "ours") {
    records::TrialRecord t;
    t.traineeId = traineeId;
    t.scene = "workbench";
    t.task = "place-all";
    t.method = method;
    t.startedAt = "2026-12-16T10:00:00.000Z";
    t.endedAt = "2026-12-16T10:00:42.125Z";
    t.success = i % 3 != 2;
    if (t.success) t.completionTime = 30.0 + i * 0.1 + 1.0 / 3.0;
    t.stepsCompleted = t.success ? 4 : 2;
    t.stepsTotal = 4;
    t.frameRateHz = 90.0 - i * 0.01;
    t.frameMsMean = 1.0 / 7.0 + i;
    t.frameMsP50 = 0.1 + i;
    t.frameMsP99 = 3.3 + i;
    t.frames = 3000 + i;
    t.drops = i % 2;
    t.flings = i % 5 == 4 ? 1 : 0;
    t.wrongOrder = i % 4;
    t.maxPenetrationMm = 2.0 / 3.0 + i;
    t.maxSlipMm = 0.000123456789 * (i + 1);
    t.appVersion = "0.1.0";
    t.workstation = "bench-3";
    t.input.format = "frames";
    t.input.description = "recording " + std::to_string(i);
    t.input.data = std::string("\0\x01\xff\xfe binary \x00 data", 18) + std::to_string(i);
    for (int s = 0; s < 4; ++s) {
        t.steps.push_back(records::StepRecord{s, "step-" + std::to_string(s), s < t.stepsCompleted,
                                              s * 1.5, s < t.stepsCompleted ? 5.0 * (s + 1) : 0.0,
                                              s == 1 ? 1 : 0, std::nullopt, std::nullopt, false});
    }
    t.events.push_back(records::EventRecord{0, 1.25, "grasp", "", "bolt-1", ""});
    t.events.push_back(records::EventRecord{1, 5.0, "step_done", "step-0", "bolt-1", "on target"});
    t.events.push_back(records::EventRecord{2, 6.5, "drop", "", "bolt-2", "fell 0.2 m"});
    if (i % 2 == 0) {
        t.questionnaire = records::Questionnaire{7, 3, 8, i % 11, "fine, thanks", ""};
    }
    return t;
}

}  // namespace handson::test
