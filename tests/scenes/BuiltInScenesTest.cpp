// The built-in scenes and their reference scripts: everything loads, every task completes with
// `ours`, and synthetic trainees succeed in at least 90% of their trials.

#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/TrialRun.h>

#include <gtest/gtest.h>

namespace handson {
namespace {

struct TaskRef {
    std::string scene, task;
};
void PrintTo(const TaskRef& r, std::ostream* os) {
    *os << r.scene << "/" << r.task;
}

std::vector<TaskRef> builtInTasks() {
    std::vector<TaskRef> out;
    for (const std::string& name : builtInScenes()) {
        const SceneDescription s = findScene(name);
        for (const Task& t : s.tasks)
            out.push_back({name, t.id});
    }
    return out;
}

TrialReport trial(const TaskRef& ref, InteractionMethod method, std::optional<unsigned> seed = {}) {
    const SceneDescription scene = findScene(ref.scene);
    const std::string path = referenceScript(ref.scene, ref.task);
    if (path.empty()) ADD_FAILURE() << ref.scene << "/" << ref.task << " has no reference script";
    CompiledScript c = compileTaskScript(loadTaskScript(path), scene, method);
    if (seed) c = syntheticTrainee(c, *seed);
    TrialInput input;
    input.frames = scriptMotionFrames(c);
    input.controllers = scriptControllerFrames(c, input.frames);
    return runTrial(scene, ref.task, input, method);
}

TEST(BuiltInScenes, ThereAreTheSixScenesAndEveryOneLoadsAndBuilds) {
    const auto names = builtInScenes();
    for (const char* expected :
         {"workbench", "a320-engine", "race-car", "fasteners", "service-bench", "fastening"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
    }
    for (const std::string& name : names) {
        SCOPED_TRACE(name);
        const SceneDescription s = findScene(name);
        EXPECT_FALSE(s.tasks.empty());
        SceneInstance instance(s);
        EXPECT_EQ(instance.parts().size(), s.parts.size() + s.fixtures.size());
        for (const ScenePart& p : instance.parts()) {
            if (!p.fixture) {
                EXPECT_GT(p.mass, 0.0) << p.id;
            }
        }
        for (const Task& t : s.tasks) {
            const std::string script = referenceScript(name, t.id);
            ASSERT_FALSE(script.empty()) << t.id << " has no reference script";
            const TaskScriptFile f = loadTaskScript(script);
            EXPECT_EQ(f.scene, name);
            EXPECT_EQ(f.task, t.id);
            EXPECT_NO_THROW(compileTaskScript(f, s));
        }
    }
}

class EveryTask : public ::testing::TestWithParam<TaskRef> {};

TEST_P(EveryTask, TheReferenceScriptCompletesItWithOursWithoutADropOrAFling) {
    const TrialReport r = trial(GetParam(), InteractionMethod::Ours);
    EXPECT_TRUE(r.success) << r.stepsCompleted << " of " << r.stepsTotal << " steps";
    EXPECT_EQ(r.drops, 0);
    EXPECT_EQ(r.flings, 0);
    EXPECT_EQ(r.wrongOrder, 0);
    // the bone capsules reach up to ~28 mm into the igniter boss when pinching the plug top
    EXPECT_LT(r.maxPenetrationMm, 30.0);
}

TEST_P(EveryTask, TwentySyntheticTraineesSucceedAtLeastNineTimesInTen) {
    int successes = 0;
    std::string failed;
    for (unsigned seed = 0; seed < 20; ++seed) {
        const TrialReport r = trial(GetParam(), InteractionMethod::Ours, seed);
        if (r.success) {
            ++successes;
        } else {
            failed += " " + std::to_string(seed);
        }
    }
    EXPECT_GE(successes, 18) << "failed seeds:" << failed;
}

INSTANTIATE_TEST_SUITE_P(BuiltInScenes, EveryTask, ::testing::ValuesIn(builtInTasks()),
                         [](const auto& p) {
                             std::string n = p.param.scene + "_" + p.param.task;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

// The fastening task as each method's users would do it: the wrist turns the screw in by
// regrips with ours and gesture binding, the wand turns it with the controller; physics alone
// has no grip to turn it with. Each run-in is four turns of the M8's 1.25 mm pitch, seated
// finger-tight (the hand's 1.2 N·m at most).
TEST(BuiltInScenes, TheFasteningRunInIsDoneByEveryMethodThatGrips) {
    for (InteractionMethod m :
         {InteractionMethod::Ours, InteractionMethod::Gesture, InteractionMethod::Controller}) {
        SCOPED_TRACE(std::string(methodName(m)));
        const TrialReport r = trial({"fastening", "run-in"}, m);
        EXPECT_TRUE(r.success) << r.stepsCompleted << " of " << r.stepsTotal;
        ASSERT_EQ(r.steps.size(), 1u);
        EXPECT_NEAR(r.steps[0].turns, 4.0, 0.04);
        EXPECT_GT(r.steps[0].torque, 0.0);
        EXPECT_LE(r.steps[0].torque, 1.2 + 1e-9);
    }
    const TrialReport none = trial({"fastening", "run-in"}, InteractionMethod::Physics);
    EXPECT_FALSE(none.success);
}

// The torque task: run in by hand, then the click-type torque wrench put on the head and
// swung about the screw's axis until it clicks at its 10 N·m setting (the step asks 10 ± 10 %
// with that tool). Every method that grips does it; the torque is the wrench's setting, the
// click is an event, nothing is over torque.
TEST(BuiltInScenes, TheTorqueWrenchClicksAtItsSettingAndTheTorqueStepIsDone) {
    for (InteractionMethod m :
         {InteractionMethod::Ours, InteractionMethod::Gesture, InteractionMethod::Controller}) {
        SCOPED_TRACE(std::string(methodName(m)));
        const TrialReport r = trial({"fastening", "torque"}, m);
        EXPECT_TRUE(r.success) << r.stepsCompleted << " of " << r.stepsTotal;
        ASSERT_EQ(r.steps.size(), 2u);
        EXPECT_TRUE(r.steps[1].done);
        EXPECT_NEAR(r.steps[1].torque, 10.0, 0.2);
        EXPECT_FALSE(r.steps[1].overTorque);
        int clicks = 0;
        for (const TaskEvent& e : r.events)
            clicks += e.kind == TaskEvent::Kind::Click ? 1 : 0;
        EXPECT_EQ(clicks, 1);
    }
}

TEST(BuiltInScenes, GestureAndControllerCompleteTheWorkbenchTaskToo) {
    for (InteractionMethod m : {InteractionMethod::Gesture, InteractionMethod::Controller}) {
        SCOPED_TRACE(std::string(methodName(m)));
        const TrialReport r = trial({"workbench", "place-all"}, m);
        EXPECT_TRUE(r.success) << r.stepsCompleted << " of " << r.stepsTotal;
    }
}

TEST(BuiltInScenes, TheTraineesDifferFromOneAnotherAndRepeatExactly) {
    const SceneDescription scene = findScene("workbench");
    const CompiledScript ref =
        compileTaskScript(loadTaskScript(referenceScript("workbench", "place-all")), scene);
    const CompiledScript a = syntheticTrainee(ref, 1), b = syntheticTrainee(ref, 2);
    EXPECT_NE(a.duration(), b.duration());
    EXPECT_NE(a.duration(), ref.duration());
    const auto fa = scriptMotionFrames(a), fa2 = scriptMotionFrames(syntheticTrainee(ref, 1));
    ASSERT_EQ(fa.size(), fa2.size());
    EXPECT_EQ(fa.back().right->palm.position, fa2.back().right->palm.position) << "bit for bit";
    // the tremor that was added is the measured one
    CompiledScript still = ref;
    still.keys.resize(2);  // the hand holds still at its start
    still.keys[1].time = 3.0;
    still.keys[1].palm = still.keys[0].palm;
    still.tremorScale = 1.0;
    const TremorProfile measured = measureTremor(scriptMotionFrames(still), Side::Right);
    const TremorProfile expected = defaultTremor();
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(measured.rms[axis], expected.rms[axis], 0.35 * expected.rms[axis]) << axis;
    }
    EXPECT_NEAR(measured.centroidHz, expected.centroidHz, 2.0);
}

}  // namespace
}  // namespace handson

namespace handson {
namespace {

// Every part of every built-in scene, left alone, stays where the scene puts it (issue 14: the
// lying cylinders sank into the bench, rods rolled away): after 0.5 s to settle, under 1 mm of
// travel in the next 30 s.
TEST(BuiltInScenes, EveryPartLeftAloneStaysWhereItIsFor30Seconds) {
    for (const std::string& name : builtInScenes()) {
        SCOPED_TRACE(name);
        SceneInstance instance(findScene(name));
        Simulation& sim = instance.simulation();
        double t = 0.0;
        auto run = [&](double seconds) {
            const double end = t + seconds;
            for (; t < end - 1e-9; t += 1.0 / 90.0) {
                HandFrame f;
                f.timestamp = t;
                sim.push(f);
            }
        };
        run(0.5);
        std::map<std::string, Vec3> settled;
        for (const auto& [id, simId] : instance.movableParts())
            settled[id] = sim.physics().pose(simId).position;
        run(30.0);
        for (const auto& [id, simId] : instance.movableParts()) {
            const double moved = (sim.physics().pose(simId).position - settled[id]).norm();
            EXPECT_LT(moved, 0.001) << id << " moved " << moved * 1000.0 << " mm";
        }
    }
}

// A scene begins at rest (issue 15: every part awake for a trial's first two seconds cost a
// 100-part bench 2.2 ms a frame): its parts settle alone before the trial and sleep, and the
// trial's clock starts at 0. Every built-in scene is declared near rest: its parts begin asleep
// within 5 mm of where the scene puts them (the A320's new plug and the race car's steering
// wheel are declared 3 mm above where they come to lie).
TEST(SceneRest, EveryBuiltInSceneBeginsAsleepWhereItIsDeclared) {
    for (const std::string& name : builtInScenes()) {
        SCOPED_TRACE(name);
        const SceneDescription scene = findScene(name);
        SceneInstance instance(scene);
        const PhysicsWorld& physics = instance.simulation().physics();
        EXPECT_EQ(physics.time(), 0.0);
        // (a fastener in service, `fitted_nm`, is held by its thread, put there after the scene
        // settled)
        int fitted = 0;
        for (const SceneObject& o : scene.parts)
            fitted += o.threadFitted.has_value();
        EXPECT_EQ(physics.awakeParts(), fitted);
        for (const SceneObject& o : scene.parts) {
            const double moved =
                (physics.pose(instance.part(o.id).simId).position - o.pose.position).norm();
            EXPECT_LT(moved, 0.005) << o.id << " moved " << moved * 1000.0 << " mm";
        }
    }
}

SceneDescription restScene(bool bench) {
    std::string json = R"({"format": "handson-scene", "version": 1, "name": "rest",)";
    if (!bench) json += R"( "bench": false,)";
    json += R"( "parts": [
        {"id": "dropped", "shape": {"type": "box", "width": 0.03, "height": 0.03, "depth": 0.03},
         "density": 700, "pose": {"position": [0.1, 0.08, 0.0]}},
        {"id": "lying", "shape": {"type": "hex_bolt", "diameter": 0.008, "length": 0.025,
         "head_width": 0.013, "head_height": 0.0053}, "density": 7850,
         "pose": {"position": [-0.1, 0.0068, 0.0], "rotation_deg": [0, 0, 90]}}]})";
    return parseScene(json, "rest.json");
}

// A part declared in the air falls onto the bench before the trial, and sleeps there; a bolt
// laid on its side tips onto its shank first.
TEST(SceneRest, APartDeclaredInTheAirBeginsOnTheBenchAsleep) {
    SceneInstance instance(restScene(true));
    const PhysicsWorld& physics = instance.simulation().physics();
    EXPECT_EQ(physics.time(), 0.0);
    EXPECT_EQ(physics.awakeParts(), 0);
    const PartId dropped = instance.part("dropped").simId;
    EXPECT_NEAR(physics.bounds(dropped).min().y(), 0.0, 0.0015);
    EXPECT_NEAR(physics.pose(dropped).position.x(), 0.1, 0.001);
    EXPECT_TRUE(physics.isAsleep(dropped));
    EXPECT_TRUE(physics.isAsleep(instance.part("lying").simId));
}

// With no bench under them, parts fall to the room's floor (PhysicsSettings::floor) and the
// trial begins with them lying there, asleep, its clock still at 0 (before the floor they fell
// for ever and began awake, falling).
TEST(SceneRest, PartsWithNoBenchUnderThemBeginOnTheFloor) {
    SceneInstance instance(restScene(false));
    const PhysicsWorld& physics = instance.simulation().physics();
    EXPECT_EQ(physics.time(), 0.0);
    EXPECT_EQ(physics.awakeParts(), 0);
    const PartId dropped = instance.part("dropped").simId;
    EXPECT_TRUE(physics.onFloor(dropped));
    EXPECT_NEAR(physics.bounds(dropped).min().y(), kRoomFloorHeight, 1e-9);
}

}  // namespace
}  // namespace handson
