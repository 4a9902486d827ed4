#include <handson/graspreplay/GraspReplay.h>

#include <handson/core/HandDimensions.h>
#include <handson/core/HandModel.h>
#include <handson/core/ParallelFor.h>
#include <handson/core/Simulation.h>
#include <handson/scenes/MeshImport.h>
#include <handson/scenes/PartLibrary.h>
#include <handson/scenes/Scene.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>

namespace handson::graspreplay {

namespace {

constexpr double kHeldUp = 0.02;        // m: the person holds it in the air above this lift
constexpr double kPersonLifted = 0.05;  // m: a lift
constexpr double kEndTolerance = 0.03;  // m: held at the end within this of the person's
// A start the object keeps on a flat bench alone moves less than this in kSettleSeconds
constexpr double kStandsStill = 0.01;  // m
constexpr double kStandsStillDeg = 10.0;
constexpr double kSettleSeconds = 0.4;

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const double at = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(at));
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

// the recording's table as the bench, centred on the world's origin
PhysicsSettings benchOf(const HandObjectRecording& rec) {
    PhysicsSettings physics;
    physics.benchHalfExtents = Vec3(0.5 * rec.tableSizeX, 0.02, 0.5 * rec.tableSizeZ);
    return physics;
}

// the part's frame from the mesh's (the mesh origin lies at meshOrigin in the part frame), on
// the bench
Pose partPoseOf(const HandObjectRecording& rec, const ObjectPart& object, const Pose& mesh) {
    Pose p;
    p.rotation = mesh.rotation;
    p.position = mesh.position - mesh.rotation * object.meshOrigin + benchShift(rec);
    return p;
}

// the object as a part, where the recording starts it
BodyDescription bodyOf(const HandObjectRecording& rec, const ObjectPart& object) {
    BodyDescription d;
    d.name = rec.objectName;
    d.shape = object.asset->collision;
    d.mass = rec.massKg;
    d.pose = partPoseOf(rec, object, rec.frames.front().object);
    return d;
}

}  // namespace

StartCheck checkStart(const HandObjectRecording& rec, const ObjectPart& object,
                      const HandSettings& settings) {
    Simulation alone(settings, benchOf(rec));
    const BodyDescription d = bodyOf(rec, object);
    const PartId a = alone.addPart(d);
    const double dt = 1.0 / std::max(rec.rateHz, 1.0);
    for (double t = dt; t <= kSettleSeconds + 1e-9; t += dt) {
        HandFrame empty;
        empty.timestamp = rec.frames.front().time + t;
        alone.push(empty);
    }
    const Pose settled = alone.physics().pose(a);
    StartCheck c;
    c.drift = (settled.position - d.pose.position).norm();
    c.turnDeg = radToDeg(settled.rotation.angularDistance(d.pose.rotation));
    c.propped = c.drift > kStandsStill || c.turnDeg > kStandsStillDeg;
    return c;
}

SceneDescription sceneOf(const HandObjectRecording& rec, const ObjectPart& object) {
    SceneDescription s;
    s.file = rec.path;
    s.name = "recorded-grasp";
    s.title = "Recorded grasp: " + rec.objectName;
    s.description = "A person's grasp and lift recorded in " + rec.dataset + " (" + rec.subject +
                    ", " + rec.sequence + ", " + std::string(sideName(rec.side)) +
                    " hand), played through the virtual hand.";
    s.benchSize = Vec3(rec.tableSizeX, 0.04, rec.tableSizeZ);

    SceneObject part;
    part.id = "object";
    part.name = rec.objectName;
    part.geometry.type = "mesh";
    part.geometry.meshFile = rec.meshPath;
    part.geometry.meshUnit = 1.0;
    part.mass = rec.massKg;
    part.pose = partPoseOf(rec, object, rec.frames.front().object);
    part.colour = {0.85, 0.55, 0.25};
    part.field = "object";
    s.parts.push_back(part);

    // the trainee's view: from where the person's hand came, looking at the object
    const Vec3 at = part.pose.position;
    Vec3 from = Vec3(0.0, 0.0, 1.0);
    if (const std::optional<TrackedHand> first = benchFrames(rec).front().hand(rec.side)) {
        const Vec3 d = first->palm.position - at;
        if (Vec3(d.x(), 0.0, d.z()).norm() > 0.05) from = Vec3(d.x(), 0.0, d.z()).normalized();
    }
    s.camera.eye = at + 0.7 * from + Vec3(0.0, 0.3, 0.0);
    s.camera.target = at + Vec3(0.0, 0.05, 0.0);

    Target held;
    held.id = "held";
    held.pose = partPoseOf(rec, object, rec.frames.back().object);
    held.positionTolerance = kEndTolerance;
    s.targets.push_back(held);

    Task task;
    task.id = "lift";
    task.title = "Lift the " + rec.objectName + " as the person did";
    task.timeLimit = rec.frames.back().time + 5.0;
    TaskStep step;
    step.id = "lift";
    step.instruction = "Pick up the " + rec.objectName + " and lift it";
    step.part = part.id;
    step.action = StepAction::Remove;
    step.removeDistance = kPersonLifted;
    task.steps.push_back(step);
    s.tasks.push_back(task);
    return s;
}

SceneDescription sceneOf(const std::string& path) {
    const HandObjectRecording rec = readHandObjectRecording(path);
    return sceneOf(rec, loadObjectPart(rec.meshPath));
}

ObjectPart loadObjectPart(const std::string& path) {
    MeshImportInfo info;
    PartAsset asset = importMesh(path, 1.0, &info);
    ObjectPart part;
    part.meshOrigin = -info.centre;
    part.hullPieces = info.convexPieces;
    part.asset = std::make_shared<const PartAsset>(std::move(asset));
    return part;
}

struct ObjectCache::Impl {
    std::mutex mutex;
    std::map<std::string, std::shared_ptr<const ObjectPart>> parts;
};

ObjectCache::ObjectCache() : impl_(std::make_unique<Impl>()) {}
ObjectCache::~ObjectCache() = default;

std::shared_ptr<const ObjectPart> ObjectCache::get(const std::string& path) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->parts.find(path);
    if (it != impl_->parts.end()) return it->second;
    auto part = std::make_shared<const ObjectPart>(loadObjectPart(path));
    impl_->parts.emplace(path, part);
    return part;
}

namespace {

// m: the deepest a bone capsule of `side`'s tracked skeleton (HandState::pose) lies inside the
// part, at points along its axis; 0 when none is inside
double trackedBoneDepth(const Simulation& sim, PartId id, Side side) {
    const HandState& hand = sim.hands().hand(side);
    if (!hand.active || !hand.model) return 0.0;
    const PartModel& m = sim.model(id);
    const Transform toLocal = sim.physics().pose(id).toTransform().inverse();
    double deepest = 0.0;
    for (int b = 0; b < kBoneCount; ++b) {
        if (!isCapsuleBone(b)) continue;
        const Pose& bone = hand.pose.bones[static_cast<std::size_t>(b)];
        const BoneShape& shape = hand.model->boneShapes[static_cast<std::size_t>(b)];
        for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
            const Vec3 local =
                toLocal * (bone.position + t * shape.length * (bone.rotation * Vec3::UnitZ()));
            if (m.localBounds.exteriorDistance(local) > shape.radius) continue;
            const double gap = m.shape->signedDistanceBelow(local, shape.radius) - shape.radius;
            deepest = std::max(deepest, -gap);
        }
    }
    return deepest;
}

}  // namespace

ReplayResult replay(const HandObjectRecording& rec, const ObjectPart& object,
                    InteractionMethod method, const ReplayOptions& options,
                    const StartCheck* startCheck) {
    ReplayResult out;
    out.file = rec.path;
    out.object = rec.objectName;
    out.subject = rec.subject;
    out.side = std::string(sideName(rec.side));
    out.method = method;
    out.massKg = rec.massKg;
    out.frames = static_cast<int>(rec.frames.size());

    HandSettings settings = options.settings;
    settings.method = method;
    const PhysicsSettings physics = benchOf(rec);
    Simulation sim(settings, physics);
    // the person's hand frame by frame, in the bench's frame
    const std::vector<HandFrame> hands = benchFrames(rec);
    const auto trackedAt = [&](std::size_t k) { return hands[k].hand(rec.side); };
    const auto partPose = [&](const Pose& mesh) { return partPoseOf(rec, object, mesh); };
    const BodyDescription d = bodyOf(rec, object);
    const PartId id = sim.addPart(d);
    out.weight = rec.massKg * physics.gravity.norm();

    // the hand is measured on the recording's first frame, as the simulator would on its own;
    // built here, before the first timed frame: building a hand model (its skin and
    // particles) costs 50-90 ms, a calibration, not a frame of the trial
    if (const std::optional<TrackedHand> first = trackedAt(0))
        sim.setHandModel(
            HandModel::build(settings, rec.side, HandDimensions::fromTrackedHand(*first)));
    const StartCheck check = startCheck ? *startCheck : checkStart(rec, object, settings);
    out.proppedStart = check.propped;
    out.startDrift = check.drift;
    out.startTurnDeg = check.turnDeg;
    const Vec3 start = d.pose.position;
    const Vec3 simStart = sim.physics().pose(id).position;
    std::vector<double> follow, particleDepth, boneDepth, trackedDepth, grip, frameMs;
    bool wasHeld = false, engaged = false;
    long proppedFlings = 0;
    double simLift = 0.0;
    for (std::size_t k = 0; k < rec.frames.size(); ++k) {
        const HandObjectFrame& frame = rec.frames[k];
        HandFrame f;
        f.timestamp = frame.time;
        f.hand(rec.side) = trackedAt(k);
        // the object stays where the person's stood until the hand first touches it: the
        // recordings' tables are a few degrees off level and hold other objects it may lean on
        // (README of real-grasps): a clamp that stood there toppled here before any touch
        const Pose recordedPose = partPose(frame.object);
        if (!engaged && !out.proppedStart) sim.physics().setPose(id, recordedPose);
        if (!engaged && out.proppedStart) {
            // (where it stood: what props it does not lift it with the person's hand)
            sim.physics().setPose(id, d.pose);
            sim.physics().setVelocity(id, Vec3::Zero(), Vec3::Zero());
        }
        const auto t0 = std::chrono::steady_clock::now();
        sim.push(f);
        const auto t1 = std::chrono::steady_clock::now();
        frameMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        if (f.hand(rec.side)) ++out.framesUsed;

        const Vec3& recorded = recordedPose.position;
        const Vec3 simulated = sim.physics().pose(id).position;
        const double personLift = recorded.y() - start.y();
        out.recordedLift = std::max(out.recordedLift, personLift);
        const PartStatus& st = sim.status(id);
        const bool held = isHeld(st.state);
        // (a propped part pushed within a frame and put back at the next seems to fly off:
        // what it seemed to before the method held it is the prop's, not the method's)
        if (!engaged && out.proppedStart) proppedFlings = sim.metrics().flings;
        engaged = engaged || held || (!out.proppedStart && st.contacts > 0);
        if (held && out.firstGrasp < 0.0) out.firstGrasp = frame.time;
        if (personLift > kHeldUp) follow.push_back((simulated - recorded).norm());
        simLift = std::max(simLift, simulated.y() - simStart.y());
        if (wasHeld && !held && personLift > kHeldUp)
            out.losses.push_back(
                {frame.time, std::string(releaseReasonName(st.releaseReason)), personLift});
        if (held) {
            double particle = 0.0, bone = 0.0;
            for (const Contact& c : sim.contacts()) {
                if (c.part != id) continue;
                if (c.particle >= 0) {
                    particle = std::max(particle, c.depth);
                } else {
                    bone = std::max(bone, c.depth);
                }
            }
            particleDepth.push_back(particle);
            boneDepth.push_back(bone);
            trackedDepth.push_back(trackedBoneDepth(sim, id, rec.side));
            grip.push_back(st.gripForce);
        }
        if (options.trace) {
            const Vec3 palm = sim.hands().hand(rec.side).pose.bones[kPalmBone].position;
            std::fprintf(
                options.trace,
                "%s t=%.2f %s held=%d%d contacts=%d grip=%.1fN sim=(%.3f %.3f %.3f) "
                "rec=(%.3f %.3f %.3f) err=%.1fmm palm=(%.3f %.3f %.3f) release=%s frame=%.2fms\n",
                std::string(methodName(method)).c_str(), frame.time,
                std::string(graspStateName(st.state)).c_str(), st.heldBy[0] ? 1 : 0,
                st.heldBy[1] ? 1 : 0, st.contacts, st.gripForce, simulated.x(), simulated.y(),
                simulated.z(), recorded.x(), recorded.y(), recorded.z(),
                1000.0 * (simulated - recorded).norm(), palm.x(), palm.y(), palm.z(),
                std::string(releaseReasonName(st.releaseReason)).c_str(), frameMs.back());
        }
        wasHeld = held;
    }
    // lifted: it rose at least half as high as the person lifted it
    out.personLifted = out.recordedLift >= kPersonLifted;
    out.lifted = simLift >= 0.5 * out.recordedLift && out.recordedLift > 0.0;
    const Vec3 lastRecorded = partPose(rec.frames.back().object).position;
    out.endError = (sim.physics().pose(id).position - lastRecorded).norm();
    out.heldAtEnd = out.endError <= kEndTolerance;
    out.followMedian = quantile(follow, 0.5);
    out.followMax = follow.empty() ? 0.0 : *std::max_element(follow.begin(), follow.end());
    out.flings = sim.metrics().flings - proppedFlings;
    out.drops = sim.metrics().drops;
    out.particlePenetrationP50 = quantile(particleDepth, 0.5);
    out.particlePenetrationP90 = quantile(particleDepth, 0.9);
    out.bonePenetrationP50 = quantile(boneDepth, 0.5);
    out.bonePenetrationP90 = quantile(boneDepth, 0.9);
    out.trackedPenetrationP90 = quantile(trackedDepth, 0.9);
    out.gripMedian = quantile(grip, 0.5);
    out.gripMax = grip.empty() ? 0.0 : *std::max_element(grip.begin(), grip.end());
    out.frameMsP50 = quantile(frameMs, 0.5);
    out.frameMsP99 = quantile(frameMs, 0.99);
    out.frameMsMax = frameMs.empty() ? 0.0 : *std::max_element(frameMs.begin(), frameMs.end());
    return out;
}

std::vector<std::string> findRecordings(const std::vector<std::string>& paths) {
    namespace fs = std::filesystem;
    std::vector<std::string> files;
    for (const std::string& p : paths) {
        std::error_code ec;
        if (fs::is_directory(p, ec)) {
            for (const auto& e : fs::recursive_directory_iterator(p, ec)) {
                if (!e.is_regular_file() || e.path().extension() != ".json") continue;
                if (isHandObjectRecording(e.path().string())) files.push_back(e.path().string());
            }
        } else {
            files.push_back(p);  // named: read it, and say why if it is not one
        }
    }
    std::sort(files.begin(), files.end());
    files.erase(std::unique(files.begin(), files.end()), files.end());
    return files;
}

std::vector<ReplayResult> replayAll(const std::vector<std::string>& files,
                                    const std::vector<InteractionMethod>& methods,
                                    const ReplayOptions& options, int jobs,
                                    void (*progress)(long, long)) {
    const long total = static_cast<long>(files.size() * methods.size());
    std::vector<ReplayResult> results(static_cast<std::size_t>(total));
    ObjectCache cache;
    // one file a task: it is read once for all the methods
    parallelFor(
        static_cast<long>(files.size()), jobs,
        [&](long f) {
            ReplayResult* out = &results[static_cast<std::size_t>(f) * methods.size()];
            try {
                const HandObjectRecording rec =
                    readHandObjectRecording(files[static_cast<std::size_t>(f)]);
                const ObjectPart& object = *cache.get(rec.meshPath);
                const StartCheck start = checkStart(rec, object, options.settings);
                for (std::size_t m = 0; m < methods.size(); ++m)
                    out[m] = replay(rec, object, methods[m], options, &start);
            } catch (const std::exception& e) {
                for (std::size_t m = 0; m < methods.size(); ++m) {
                    out[m] = ReplayResult{};
                    out[m].file = files[static_cast<std::size_t>(f)];
                    out[m].method = methods[m];
                    out[m].error = e.what();
                }
            }
        },
        [&](long done) {
            if (progress) progress(done * static_cast<long>(methods.size()), total);
        });
    return results;
}

std::string halfOf(const ReplayResult& r) {
    if (r.subject.find("subject-01") != std::string::npos) return "decide";
    if (r.subject.find("subject-02") != std::string::npos) return "report";
    return "";
}

Tally tally(const std::vector<ReplayResult>& results, InteractionMethod method,
            const std::string& object, const std::string& half) {
    Tally t;
    std::vector<double> follow, first, particle, bone, tracked, grip, frame;
    for (const ReplayResult& r : results) {
        if (r.method != method || !r.error.empty()) continue;
        if (!object.empty() && r.object != object) continue;
        if (!half.empty() && halfOf(r) != half) continue;
        ++t.runs;
        frame.push_back(r.frameMsP99);
        if (!r.personLifted) continue;
        ++t.personLifted;
        t.lifted += r.lifted ? 1 : 0;
        t.heldAtEnd += r.heldAtEnd ? 1 : 0;
        t.propped += r.proppedStart ? 1 : 0;
        t.proppedHeld += r.proppedStart && r.heldAtEnd ? 1 : 0;
        t.flings += r.flings;
        t.losses += static_cast<long>(r.losses.size());
        for (const Loss& l : r.losses)
            ++t.lossReasons[l.reason];
        follow.push_back(r.followMedian);
        if (r.firstGrasp >= 0.0) first.push_back(r.firstGrasp);
        particle.push_back(r.particlePenetrationP90);
        bone.push_back(r.bonePenetrationP90);
        tracked.push_back(r.trackedPenetrationP90);
        grip.push_back(r.gripMedian);
    }
    t.followMedian = quantile(follow, 0.5);
    t.firstGraspMedian = first.empty() ? -1.0 : quantile(first, 0.5);
    t.particlePenetrationP90 = quantile(particle, 0.5);
    t.bonePenetrationP90 = quantile(bone, 0.5);
    t.trackedPenetrationP90 = quantile(tracked, 0.5);
    t.gripMedian = quantile(grip, 0.5);
    t.frameMsP99Median = quantile(frame, 0.5);
    return t;
}

namespace {

std::vector<InteractionMethod> methodsIn(const std::vector<ReplayResult>& results) {
    std::vector<InteractionMethod> m;
    for (const ReplayResult& r : results) {
        if (std::find(m.begin(), m.end(), r.method) == m.end()) m.push_back(r.method);
    }
    return m;
}

std::vector<std::string> objectsIn(const std::vector<ReplayResult>& results) {
    std::vector<std::string> o;
    for (const ReplayResult& r : results) {
        if (!r.object.empty() && std::find(o.begin(), o.end(), r.object) == o.end())
            o.push_back(r.object);
    }
    std::sort(o.begin(), o.end());
    return o;
}

nlohmann::json tallyJson(const Tally& t) {
    nlohmann::json j = {{"runs", t.runs},
                        {"person_lifted", t.personLifted},
                        {"lifted", t.lifted},
                        {"held_at_end", t.heldAtEnd},
                        {"held_rate", t.heldRate()},
                        {"propped_starts", t.propped},
                        {"propped_held_at_end", t.proppedHeld},
                        {"flings", t.flings},
                        {"losses", t.losses},
                        {"loss_reasons", t.lossReasons},
                        {"follow_error_median_m", t.followMedian},
                        {"first_grasp_median_s", t.firstGraspMedian},
                        {"particle_penetration_p90_median_m", t.particlePenetrationP90},
                        {"bone_penetration_p90_median_m", t.bonePenetrationP90},
                        {"tracked_penetration_p90_median_m", t.trackedPenetrationP90},
                        {"grip_median_n", t.gripMedian},
                        {"frame_ms_p99_median", t.frameMsP99Median}};
    return j;
}

std::string fixed(double v, int digits) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

}  // namespace

std::string resultsJson(const std::vector<ReplayResult>& results) {
    nlohmann::json runs = nlohmann::json::array();
    for (const ReplayResult& r : results) {
        nlohmann::json losses = nlohmann::json::array();
        for (const Loss& l : r.losses)
            losses.push_back({{"time_s", l.time}, {"reason", l.reason}, {"height_m", l.height}});
        nlohmann::json j = {{"file", r.file},       {"object", r.object},
                            {"subject", r.subject}, {"half", halfOf(r)},
                            {"side", r.side},       {"method", std::string(methodName(r.method))}};
        if (!r.error.empty()) {
            j["error"] = r.error;
        } else {
            j.update({{"mass_kg", r.massKg},
                      {"frames", r.frames},
                      {"frames_used", r.framesUsed},
                      {"recorded_lift_m", r.recordedLift},
                      {"propped_start", r.proppedStart},
                      {"start_drift_m", r.startDrift},
                      {"start_turn_deg", r.startTurnDeg},
                      {"person_lifted", r.personLifted},
                      {"lifted", r.lifted},
                      {"held_at_end", r.heldAtEnd},
                      {"end_error_m", r.endError},
                      {"follow_error_median_m", r.followMedian},
                      {"follow_error_max_m", r.followMax},
                      {"first_grasp_s", r.firstGrasp},
                      {"losses", losses},
                      {"flings", r.flings},
                      {"drops", r.drops},
                      {"particle_penetration_p50_m", r.particlePenetrationP50},
                      {"particle_penetration_p90_m", r.particlePenetrationP90},
                      {"bone_penetration_p50_m", r.bonePenetrationP50},
                      {"bone_penetration_p90_m", r.bonePenetrationP90},
                      {"tracked_penetration_p90_m", r.trackedPenetrationP90},
                      {"grip_median_n", r.gripMedian},
                      {"grip_max_n", r.gripMax},
                      {"weight_n", r.weight},
                      {"frame_ms_p50", r.frameMsP50},
                      {"frame_ms_p99", r.frameMsP99},
                      {"frame_ms_max", r.frameMsMax}});
        }
        runs.push_back(j);
    }
    nlohmann::json summary = nlohmann::json::object();
    for (InteractionMethod m : methodsIn(results)) {
        nlohmann::json s = {{"all", tallyJson(tally(results, m))},
                            {"decide", tallyJson(tally(results, m, "", "decide"))},
                            {"report", tallyJson(tally(results, m, "", "report"))}};
        nlohmann::json objects = nlohmann::json::object();
        for (const std::string& o : objectsIn(results))
            objects[o] = tallyJson(tally(results, m, o));
        s["objects"] = objects;
        summary[std::string(methodName(m))] = s;
    }
    long errors = 0;
    for (const ReplayResult& r : results)
        errors += r.error.empty() ? 0 : 1;
    return nlohmann::json({{"runs", runs}, {"summary", summary}, {"errors", errors}}).dump(1);
}

std::string resultsCsv(const std::vector<ReplayResult>& results) {
    std::ostringstream s;
    s << "file,object,subject,half,side,method,mass_kg,frames,recorded_lift_m,person_lifted,"
         "lifted,held_at_end,end_error_m,follow_error_median_m,follow_error_max_m,"
         "first_grasp_s,losses,loss_reasons,flings,particle_penetration_p90_m,"
         "bone_penetration_p90_m,grip_median_n,grip_max_n,weight_n,frame_ms_p50,frame_ms_p99,"
         "frame_ms_max,propped_start,error\n";
    for (const ReplayResult& r : results) {
        std::string reasons;
        for (const Loss& l : r.losses)
            reasons += (reasons.empty() ? "" : ";") + l.reason;
        std::string error = r.error;
        std::replace(error.begin(), error.end(), '"', '\'');
        s << '"' << r.file << "\"," << r.object << ',' << r.subject << ',' << halfOf(r) << ','
          << r.side << ',' << methodName(r.method) << ',' << r.massKg << ',' << r.frames << ','
          << fixed(r.recordedLift, 4) << ',' << (r.personLifted ? 1 : 0) << ','
          << (r.lifted ? 1 : 0) << ',' << (r.heldAtEnd ? 1 : 0) << ',' << fixed(r.endError, 4)
          << ',' << fixed(r.followMedian, 4) << ',' << fixed(r.followMax, 4) << ','
          << fixed(r.firstGrasp, 2) << ',' << r.losses.size() << ',' << reasons << ',' << r.flings
          << ',' << fixed(r.particlePenetrationP90, 4) << ',' << fixed(r.bonePenetrationP90, 4)
          << ',' << fixed(r.gripMedian, 2) << ',' << fixed(r.gripMax, 2) << ','
          << fixed(r.weight, 3) << ',' << fixed(r.frameMsP50, 3) << ',' << fixed(r.frameMsP99, 3)
          << ',' << fixed(r.frameMsMax, 3) << ',' << (r.proppedStart ? 1 : 0) << ",\"" << error
          << "\"\n";
    }
    return s.str();
}

std::string resultsTable(const std::vector<ReplayResult>& results) {
    const std::vector<InteractionMethod> methods = methodsIn(results);
    std::ostringstream s;
    char line[512];
    std::snprintf(line, sizeof line, "%-24s", "held at the end / lifts");
    s << line;
    for (InteractionMethod m : methods) {
        std::snprintf(line, sizeof line, " %14s", std::string(methodName(m)).c_str());
        s << line;
    }
    s << "\n";
    const auto row = [&](const std::string& label, const std::string& object,
                         const std::string& half) {
        std::snprintf(line, sizeof line, "%-24s", label.c_str());
        s << line;
        for (InteractionMethod m : methods) {
            const Tally t = tally(results, m, object, half);
            std::snprintf(line, sizeof line, " %4ld/%-3ld %4.0f %%", t.heldAtEnd, t.personLifted,
                          100.0 * t.heldRate());
            s << line;
        }
        s << "\n";
    };
    for (const std::string& o : objectsIn(results))
        row(o, o, "");
    row("all", "", "");
    row("decide (subject 01)", "", "decide");
    row("report (subject 02)", "", "report");
    s << "\n";
    for (InteractionMethod m : methods) {
        const Tally t = tally(results, m);
        s << methodName(m) << ": lifted " << t.lifted << "/" << t.personLifted
          << ", follow error median " << fixed(1000.0 * t.followMedian, 1)
          << " mm, first grasp median " << fixed(t.firstGraspMedian, 2) << " s, flings " << t.flings
          << ", penetration p90 (median of runs) skin "
          << fixed(1000.0 * t.particlePenetrationP90, 1) << " mm, bones "
          << fixed(1000.0 * t.bonePenetrationP90, 1) << " mm (tracked bones "
          << fixed(1000.0 * t.trackedPenetrationP90, 1) << " mm), grip median "
          << fixed(t.gripMedian, 1) << " N, frame p99 (median of runs) "
          << fixed(t.frameMsP99Median, 2) << " ms\n";
        if (t.propped > 0)
            s << "  propped starts (leaning on what the recording does not hold): " << t.propped
              << " lifts, held " << t.proppedHeld << "; free starts: " << t.personLifted - t.propped
              << " lifts, held " << t.heldAtEnd - t.proppedHeld << "\n";
        if (t.losses > 0) {
            s << "  losses while the person held it: " << t.losses << " (";
            bool first = true;
            for (const auto& [reason, n] : t.lossReasons) {
                s << (first ? "" : ", ") << reason << " " << n;
                first = false;
            }
            s << ")\n";
        }
    }
    long errors = 0;
    for (const ReplayResult& r : results) {
        if (r.error.empty()) continue;
        if (errors++ < 5) s << "error: " << r.error << "\n";
    }
    if (errors > 5) s << "... " << errors - 5 << " more errors\n";
    return s.str();
}

}  // namespace handson::graspreplay
