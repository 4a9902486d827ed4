#pragma once
// Real recorded human grasps played through the virtual hand: each hand-object recording
// (devices HandObjectRecording.h) drives the hand with the person's 21 joints while the object,
// a mesh part with its real mass, lies where the person's did at the start; the simulation
// decides, with the method under test, whether the hand picks it up and holds it as the person
// did. Scored the same way for every method (docs/real-grasps.md). Used by
// `handson-cli grasp-replay`, its benchmark and the tests.

#include <handson/core/HandSettings.h>
#include <handson/devices/HandObjectRecording.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace handson {
struct PartAsset;
struct SceneDescription;
}  // namespace handson

namespace handson::graspreplay {

/// A recorded object's part: the mesh imported (and decomposed where it is not convex) once,
/// and where the mesh's own origin lies in the part's frame.
struct ObjectPart {
    std::shared_ptr<const PartAsset> asset;
    Vec3 meshOrigin = Vec3::Zero();  ///< the mesh frame's origin, in the part's frame
    std::size_t hullPieces = 1;      ///< convex pieces of its collision shape
};

/// Imports the mesh at `path` (metres, as the recordings' are). Throws SceneError naming it.
ObjectPart loadObjectPart(const std::string& path);

/// The recording as a scene a trainee can play it in (the workstation's File menu, `handson
/// --input FILE`): the bench the size of the recording's table, the object (its mesh and real
/// mass) where the person's stood, a target where the person held it at the end (within 3 cm,
/// as grasp-replay scores it), and one task: lift it 5 cm. Its hand is openRecording()'s
/// (devices Recording.h), in the same bench frame. The object is free on the bench from the
/// first frame, as any part is (grasp-replay keeps it where the person's stood until the hand
/// touches it, or props it).
SceneDescription sceneOf(const HandObjectRecording& recording, const ObjectPart& object);
/// The same from the file: reads the recording and its mesh. Throws RecordingError or SceneError
/// naming the file.
SceneDescription sceneOf(const std::string& recordingPath);

/// Meshes loaded once per path, shared by every replay of the object (thread-safe).
class ObjectCache {
  public:
    ObjectCache();
    ~ObjectCache();
    ObjectCache(const ObjectCache&) = delete;
    ObjectCache& operator=(const ObjectCache&) = delete;
    std::shared_ptr<const ObjectPart> get(const std::string& path);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// One hold that ended while the person still held the object.
struct Loss {
    double time = 0.0;    ///< s
    std::string reason;   ///< core's ReleaseReason name ("opened", "not-enclosed", ...)
    double height = 0.0;  ///< m, how high the person held it then (above its start)
};

struct ReplayResult {
    std::string file, object, subject, side;
    InteractionMethod method = InteractionMethod::Ours;
    double massKg = 0.0;
    int frames = 0;
    int framesUsed = 0;         ///< frames the simulation took (the others were rejected)
    double recordedLift = 0.0;  ///< m, the most the person lifted it (centre above its start)
    bool personLifted = false;  ///< the person lifted it 5 cm or more
    bool lifted = false;        ///< the simulated object rose half the recorded lift
    bool heldAtEnd = false;     ///< at the last frame within 3 cm of where the person had it
    double endError = 0.0;      ///< m, that distance
    /// The recorded start does not stand on a flat bench alone (with no hand it moved
    /// startDrift m and turned startTurnDeg degrees in 0.4 s: it leaned on what the recording
    /// does not hold). Propped, the object stays at its recorded pose until the method holds it.
    bool proppedStart = false;
    double startDrift = 0.0, startTurnDeg = 0.0;
    double followMedian = 0.0;  ///< m, sim to recorded centre over the person's hold
    double followMax = 0.0;     ///< m
    double firstGrasp = -1.0;   ///< s, the first frame held by the method; -1: never
    std::vector<Loss> losses;
    long flings = 0;
    long drops = 0;
    /// m: while held, per frame the deepest skin particle (before it is pushed out) and the
    /// deepest bone capsule of the hand that touches (HandState::contactPose) in the part:
    /// medians and 90th percentiles over held frames
    double particlePenetrationP50 = 0.0, particlePenetrationP90 = 0.0;
    double bonePenetrationP50 = 0.0, bonePenetrationP90 = 0.0;
    /// m: the same for the bones where the tracker puts them (the recording's own error: the
    /// fitted fingers inside the object), 90th percentile over held frames
    double trackedPenetrationP90 = 0.0;
    double gripMedian = 0.0, gripMax = 0.0;  ///< N, the holders' grip force while held
    double weight = 0.0;                     ///< N
    double frameMsP50 = 0.0, frameMsP99 = 0.0, frameMsMax = 0.0;  ///< the cost of a frame
    std::string error;  ///< non-empty: the recording could not be played (why)
};

struct ReplayOptions {
    HandSettings settings;  ///< the method is set per run
    /// one line a frame (time, grasp state, holders, contacts, grip, heights) when not null
    std::FILE* trace = nullptr;
};

/// Does the recording's start stand on a flat bench alone? In DexYCB's scenes an object may
/// lean on its neighbours (a clamp on its jaws, a bowl tipped against a box), which the
/// recording does not hold: the object is dropped alone on the bench for 0.4 s, no hand near.
/// Moved more than 10 mm or turned more than 10 degrees, the start is propped (17 of the 160):
/// replay() keeps the object still where it stood until the method holds it; any other start
/// is free from the hand's first touch. The same for every method.
struct StartCheck {
    double drift = 0.0;    ///< m
    double turnDeg = 0.0;  ///< degrees
    bool propped = false;
};
StartCheck checkStart(const HandObjectRecording& recording, const ObjectPart& object,
                      const HandSettings& settings);

/// Plays one recording with one method. Deterministic: the same recording, method and settings
/// give the same result, bit for bit (frame costs aside).
/// `startCheck`: the recording's checkStart() when already made (it is the same for every method),
/// or null to make it here.
ReplayResult replay(const HandObjectRecording& recording, const ObjectPart& object,
                    InteractionMethod method, const ReplayOptions& options = {},
                    const StartCheck* startCheck = nullptr);

/// Every recording file under `paths` (files, or folders searched recursively for .json files
/// that are hand-object recordings), sorted.
std::vector<std::string> findRecordings(const std::vector<std::string>& paths);

/// Plays every file with every method on `jobs` threads (0: the machine's cores). Results in
/// file-major, method-minor order whatever the thread count; a file that cannot be read gives
/// results with `error` set. `progress` (may be null) is told after each run.
std::vector<ReplayResult> replayAll(const std::vector<std::string>& files,
                                    const std::vector<InteractionMethod>& methods,
                                    const ReplayOptions& options, int jobs,
                                    void (*progress)(long done, long total) = nullptr);

/// The half of the data set a result is in: "decide" (subject 01, what the method was tuned on)
/// or "report" (subject 02, kept apart); "" when the subject is neither.
std::string halfOf(const ReplayResult& r);

/// Per object (or all) and method.
struct Tally {
    long runs = 0, personLifted = 0, lifted = 0, heldAtEnd = 0, flings = 0, losses = 0;
    std::map<std::string, long> lossReasons;
    /// of the lifts: those whose start was propped (ReplayResult::proppedStart), and of them
    /// those held at the end
    long propped = 0, proppedHeld = 0;
    double followMedian = 0.0;       ///< m, the median over runs of each run's median
    double firstGraspMedian = -1.0;  ///< s, over runs that grasped
    double particlePenetrationP90 = 0.0, bonePenetrationP90 = 0.0;  ///< m, median of runs' p90
    double trackedPenetrationP90 = 0.0;                             ///< m, median of runs' p90
    double gripMedian = 0.0;                                        ///< N
    double frameMsP99Median = 0.0;  ///< ms: the median over runs of each run's p99 frame
    double heldRate() const {
        return personLifted > 0 ? double(heldAtEnd) / double(personLifted) : 0.0;
    }
};
/// Tallies the runs of `method` whose object is `object` ("" for all) and whose half is `half`
/// ("" for both); counts only runs the person lifted for the rates.
Tally tally(const std::vector<ReplayResult>& results, InteractionMethod method,
            const std::string& object = "", const std::string& half = "");

std::string resultsJson(const std::vector<ReplayResult>& results);
std::string resultsCsv(const std::vector<ReplayResult>& results);
/// The tables: per object and method, then per half.
std::string resultsTable(const std::vector<ReplayResult>& results);

}  // namespace handson::graspreplay
