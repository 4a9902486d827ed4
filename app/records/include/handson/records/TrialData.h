#pragma once
// Between a trial as run (scenes/Trial.h) and a trial as stored (Records.h): the report becomes
// a TrialRecord; the input is kept with it in a form that replays to the same frames, bit for
// bit: a hand script as its text and the synthetic trainee's seed (a few kB, regenerated), a
// recording as its frames (zlib-compressed JSON lines, doubles written to read back exactly).

#include <handson/records/Records.h>
#include <handson/trial/Trainee.h>
#include <handson/trial/TrialRun.h>

#include <optional>
#include <string>

namespace handson::records {

StoredInput storeScript(const std::string& scriptText, const std::string& file,
                        std::optional<unsigned> seed, const std::string& description);
StoredInput storeFrames(const TrialInput& input);
/// A closed-loop trainee's trial (Trainee.h): its script, task and options; restored by running
/// the trainee again (deterministic), which gives the same frames bit for bit.
StoredInput storeTrainee(const std::string& scriptText, const std::string& file,
                         const std::string& taskId, const TraineeOptions& options);
/// The trainee's regrasps, re-placements and moves given up, added to the record's events
/// ("trainee_regrasp", "trainee_replace", "trainee_give_up", "trainee_regrasp_to_turn",
/// "trainee_step", "trainee_ray_grab", "trainee_reaim"; detail: the seconds lost), in
/// time order with the task's own.
void addTraineeEvents(TrialRecord& record, const TraineeTrial& trial);

/// The input of a stored trial, as it was run. Throws std::runtime_error (RecordingError,
/// SceneError) naming the trial's input when it cannot be read.
TrialInput restoreInput(const StoredInput& stored, const SceneDescription& scene,
                        InteractionMethod method);

/// The frame rate a headless trial ran at: the input's rate, or fewer frames a second when the
/// simulation could not keep up (1000 / mean step ms).
double achievedFrameRate(const TrialReport& report);

/// The record of a finished trial (id, trial number and times left for saveTrial to fill).
TrialRecord recordFromReport(const TrialReport& report, const std::string& traineeId,
                             const std::string& sessionId, StoredInput input);

/// "0.1.0": what the trials record as the program's version.
std::string appVersion();
/// This machine's name, as trials record their workstation.
std::string workstationName();

}  // namespace handson::records
