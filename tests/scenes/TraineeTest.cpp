// The closed-loop synthetic trainee (issue 16): it does the built-in workbench task from its
// reference script, re-grasps a part it sees left behind (a forced lapse opens its fingers
// while it carries the first part), and repeats exactly for a seed.

#include <handson/scenes/Resources.h>
#include <handson/trial/Trainee.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace handson {
namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TraineeTrial workbenchTrial(InteractionMethod method, const TraineeOptions& options) {
    const SceneDescription scene = findScene("workbench");
    const std::string file = referenceScript("workbench", "place-all");
    return runTraineeTrial(scene, "place-all", readFile(file), file, method, options);
}

// the time the trainee first holds `part` (its first grasp event)
double firstGrasp(const TrialReport& r, const std::string& part) {
    for (const TaskEvent& e : r.events) {
        if (e.kind == TaskEvent::Kind::Grasp && e.part == part) return e.time;
    }
    return -1.0;
}

TEST(Trainee, DoesTheWorkbenchTaskWithEveryMethodThatHolds) {
    for (InteractionMethod m :
         {InteractionMethod::Ours, InteractionMethod::Gesture, InteractionMethod::Controller}) {
        SCOPED_TRACE(std::string(methodName(m)));
        TraineeOptions o;
        o.seed = 11;
        const TraineeTrial t = workbenchTrial(m, o);
        EXPECT_TRUE(t.report.success) << t.report.stepsCompleted << "/" << t.report.stepsTotal;
        EXPECT_EQ(t.stats.givenUp, 0);
        EXPECT_EQ(t.input.frames.size(), static_cast<std::size_t>(t.report.frames));
    }
}

// A screw is run in by many turns of the hand, each let go and taken again: the trainee goes
// on turning from where each turn left it, and does not repeat a turn whose release did not
// finish the step (it repeated the first turn until it gave up, and the torque task ran out
// of time before the trainee took the wrench). Then it torques the screw with the wrench,
// whose socket the last part of the approach guides onto the head (seed 1 put it 4.5 mm off
// with the aim error of a part put down on a spot, and it never clicked).
TEST(Trainee, RunsAScrewInTurnByTurnAndTorquesIt) {
    const SceneDescription scene = findScene("fastening");
    const std::string file = referenceScript("fastening", "torque");
    const std::string text = readFile(file);
    int succeeded = 0;
    for (unsigned seed : {1u, 2u, 3u, 4u}) {
        SCOPED_TRACE(seed);
        TraineeOptions o;
        o.seed = seed;
        const TraineeTrial t =
            runTraineeTrial(scene, "torque", text, file, InteractionMethod::Ours, o);
        EXPECT_EQ(t.stats.replacements, 0);
        EXPECT_EQ(t.stats.givenUp, 0);
        ASSERT_GE(t.report.stepsCompleted, 1) << "the screw was run in";
        succeeded += t.report.success ? 1 : 0;
    }
    EXPECT_EQ(succeeded, 4) << "the wrench clicked at its setting";
}

TEST(Trainee, GraspsAgainAPartItDroppedAndStillDoesTheTask) {
    TraineeOptions calm;
    calm.seed = 5;
    const TraineeTrial reference = workbenchTrial(InteractionMethod::Ours, calm);
    ASSERT_TRUE(reference.report.success);
    ASSERT_EQ(reference.stats.regrasps, 0);
    const std::string first = findScene("workbench").task("place-all")->steps[0].part;
    const double held = firstGrasp(reference.report, first);
    ASSERT_GT(held, 0.0);

    TraineeOptions lapse = calm;
    lapse.fumbleAt = held + 0.8;  // carrying the first part
    const TraineeTrial t = workbenchTrial(InteractionMethod::Ours, lapse);
    EXPECT_GE(t.stats.regrasps, 1);
    ASSERT_FALSE(t.events.empty());
    EXPECT_EQ(t.events[0].kind, TraineeEvent::Kind::Regrasp);
    EXPECT_EQ(t.events[0].part, first);
    EXPECT_GT(t.events[0].lost, 0.0);
    EXPECT_TRUE(t.report.success) << t.report.stepsCompleted << "/" << t.report.stepsTotal;
    // the lapse cost time: the regrasp's attempt, the reaction, the reach again
    EXPECT_GT(t.report.completionTime, reference.report.completionTime + 0.5);
}

TEST(Trainee, TheSameSeedGivesTheSameTrialBitForBit) {
    TraineeOptions o;
    o.seed = 3;
    o.fumbleAt = 4.0;
    const TraineeTrial a = workbenchTrial(InteractionMethod::Gesture, o);
    const TraineeTrial b = workbenchTrial(InteractionMethod::Gesture, o);
    ASSERT_EQ(a.input.frames.size(), b.input.frames.size());
    for (std::size_t i = 0; i < a.input.frames.size(); ++i) {
        ASSERT_EQ(a.input.frames[i].timestamp, b.input.frames[i].timestamp);
        ASSERT_EQ(a.input.frames[i].right->palm.position, b.input.frames[i].right->palm.position)
            << "frame " << i;
    }
    EXPECT_EQ(a.report.completionTime, b.report.completionTime);
    EXPECT_EQ(a.stats.regrasps, b.stats.regrasps);
    EXPECT_EQ(a.stats.lostS, b.stats.lostS);
    o.seed = 4;
    const TraineeTrial c = workbenchTrial(InteractionMethod::Gesture, o);
    EXPECT_NE(a.report.completionTime, c.report.completionTime);
}

TEST(Trainee, EachMethodAddsItsMotorModel) {
    const MotorModel ours = motorModel(InteractionMethod::Ours, 9);
    const MotorModel controller = motorModel(InteractionMethod::Controller, 9);
    const MotorModel gesture = motorModel(InteractionMethod::Gesture, 9);
    EXPECT_EQ(ours.reaction, controller.reaction);  // the person, not the method
    EXPECT_EQ(ours.graspDwell, 0.0);
    EXPECT_DOUBLE_EQ(controller.graspDwell, 0.1);
    EXPECT_GT(gesture.graspDwell, controller.graspDwell);
    EXPECT_NE(motorModel(InteractionMethod::Ours, 10).reaction, ours.reaction);
    EXPECT_GE(ours.reaction, 0.15);
    EXPECT_LE(ours.reaction, 0.40);
    // accuracy: the person's, spread between people about 3 mm
    EXPECT_EQ(ours.aimSd, gesture.aimSd);
    EXPECT_NE(motorModel(InteractionMethod::Ours, 10).aimSd, ours.aimSd);
    EXPECT_GE(ours.aimSd, 0.0015);
    EXPECT_LE(ours.aimSd, 0.006);
}

TraineeTrial serviceTrial(InteractionMethod method, unsigned seed) {
    const SceneDescription scene = findScene("service-bench");
    const std::string file = referenceScript("service-bench", "demands");
    TraineeOptions o;
    o.seed = seed;
    return runTraineeTrial(scene, "demands", readFile(file), file, method, o);
}

double stepDone(const TrialReport& r, const std::string& step) {
    for (const TaskEvent& e : r.events) {
        if (e.kind == TaskEvent::Kind::StepDone && e.step == step) return e.time;
    }
    return -1.0;
}

int eventsOf(const TraineeTrial& t, TraineeEvent::Kind kind, const std::string& part) {
    return static_cast<int>(std::count_if(t.events.begin(), t.events.end(), [&](const auto& e) {
        return e.kind == kind && e.part == part;
    }));
}

// The service bench's task tells the methods apart for reasons the records name: the bolt
// must lie the other way round (a half turn), which gesture binding and the controller give
// only by setting it down turned as far as the wrist turns and taking it again, where the
// assisted grasp turns it in the fingers; the cap lies out of reach, so a hand steps in and
// back for it, where the controller's ray takes it from where the arm reaches.
TEST(Trainee, TheServiceBenchTellsTheMethodsApart) {
    const TraineeTrial ours = serviceTrial(InteractionMethod::Ours, 3);
    const TraineeTrial gesture = serviceTrial(InteractionMethod::Gesture, 3);
    const TraineeTrial controller = serviceTrial(InteractionMethod::Controller, 3);
    for (const TraineeTrial* t : {&ours, &gesture, &controller}) {
        SCOPED_TRACE(t->report.method);
        ASSERT_TRUE(t->report.success) << t->report.stepsCompleted << "/" << t->report.stepsTotal;
        EXPECT_EQ(t->stats.givenUp, 0);
    }
    EXPECT_EQ(ours.stats.turnRegrasps, 0);
    EXPECT_EQ(gesture.stats.turnRegrasps, 1);  // 180 degrees: one grasp turns 100
    EXPECT_EQ(controller.stats.turnRegrasps, 1);
    EXPECT_EQ(eventsOf(gesture, TraineeEvent::Kind::TurnRegrasp, "bolt"), 1);
    EXPECT_EQ(eventsOf(controller, TraineeEvent::Kind::TurnRegrasp, "bolt"), 1);
    // the regrasp costs more than the fingers' turning
    EXPECT_LT(stepDone(ours.report, "bolt") + 2.0, stepDone(gesture.report, "bolt"));
    EXPECT_LT(stepDone(ours.report, "bolt") + 2.0, stepDone(controller.report, "bolt"));

    EXPECT_EQ(ours.stats.stepsIn, 2);
    EXPECT_EQ(gesture.stats.stepsIn, 2);
    EXPECT_EQ(eventsOf(ours, TraineeEvent::Kind::Step, "cap"), 2);
    EXPECT_EQ(controller.stats.stepsIn, 0);
    EXPECT_EQ(controller.stats.rayGrabs, 1);
    EXPECT_EQ(eventsOf(controller, TraineeEvent::Kind::RayGrab, "cap"), 1);
    EXPECT_EQ(ours.stats.rayGrabs + gesture.stats.rayGrabs, 0);
    // fetching the cap: the ray saves the steps and most of the way there and back
    const auto capTime = [](const TrialReport& r) {
        return stepDone(r, "cap") - stepDone(r, "counterweight");
    };
    EXPECT_LT(capTime(controller.report) + 2.0, capTime(ours.report));
    EXPECT_LT(capTime(controller.report) + 2.0, capTime(gesture.report));
}

// The reach of the motor model is an assumption (docs/experiment.md); this is what it makes
// of the built-in scenes: every part within reach of a trainee at the bench but the service
// bench's cap, which is put out of reach on purpose.
// The race car's reference script up to its first wheel (the left hub, then the left wheel
// with both hands): the rest of the actions left out.
std::string raceCarToTheFirstWheel() {
    const std::string text = readFile(referenceScript("race-car", "front-hubs-and-wing"));
    const std::size_t cut = text.find("{\"do\": \"reach\", \"part\": \"nut-fl\"");
    const std::size_t comma = text.rfind(',', cut);
    EXPECT_NE(cut, std::string::npos);
    return text.substr(0, comma) + "\n  ]\n}\n";
}

// Closing fully to bind, gesture binding's fingers push the race car's wheel some 6 cm before
// the binding takes it: a trainee that carried its hands where it planned would set the wheel
// down that far from its 25 mm seat, every attempt (the defect of the first full protocol). It
// sees where the wheel sits in its hands once it judged the grasp and aims the wheel instead.
TEST(Trainee, AimsThePartNotItsHandsWhenTheGraspMovedIt) {
    const SceneDescription scene = findScene("race-car");
    const std::string script = raceCarToTheFirstWheel();
    TraineeOptions o;
    o.seed = 1;
    const TraineeTrial aimed =
        runTraineeTrial(scene, "front-hubs-and-wing", script, "race-car-to-the-first-wheel.json",
                        InteractionMethod::Gesture, o);
    o.reaim = false;
    const TraineeTrial blind =
        runTraineeTrial(scene, "front-hubs-and-wing", script, "race-car-to-the-first-wheel.json",
                        InteractionMethod::Gesture, o);
    EXPECT_GT(stepDone(aimed.report, "hub-fl"), 0.0);
    EXPECT_GT(stepDone(aimed.report, "wheel-fl"), 0.0);
    EXPECT_EQ(eventsOf(aimed, TraineeEvent::Kind::Reaim, "wheel-fl"), 1);
    EXPECT_EQ(aimed.stats.reaims, 1);
    EXPECT_EQ(aimed.stats.regrasps + aimed.stats.replacements + aimed.stats.givenUp, 0);
    // the same grasp aimed by the hands misses, and again on every attempt
    EXPECT_GT(stepDone(blind.report, "hub-fl"), 0.0);
    EXPECT_LT(stepDone(blind.report, "wheel-fl"), 0.0);
    EXPECT_EQ(blind.stats.reaims, 0);
    EXPECT_EQ(eventsOf(blind, TraineeEvent::Kind::GiveUp, "wheel-fl"), 1);
    // the hub's carry, where the grasp did not move it, is the same in both
    EXPECT_EQ(stepDone(aimed.report, "hub-fl"), stepDone(blind.report, "hub-fl"));
    // the ours trainee's soft grasp sits the wheel where the move planned, within its
    // accuracy: no re-aim
    o.reaim = true;
    const TraineeTrial ours =
        runTraineeTrial(scene, "front-hubs-and-wing", script, "race-car-to-the-first-wheel.json",
                        InteractionMethod::Ours, o);
    EXPECT_GT(stepDone(ours.report, "wheel-fl"), 0.0);
    EXPECT_EQ(ours.stats.reaims, 0);
}

// A scene written as a new user would, after the motor models were built and never tuned
// for (tests/scenes/untuned): a 4 mm dowel pin, a 2.8 kg block, a 32 cm shift rod that must lie
// the other way (a 120 degree turn as the task judges it), a nut to lay upside down, and a seal
// kit at the back of a 1.4 m deep bench. Each method does the task, for the reasons its motor
// model names. (It found that a long part set down turned was pinched across its length on the
// next grasp: the trainee now grips a turned part across its own width.)
TEST(Trainee, DoesASceneItWasNotTunedOn) {
    const std::string dir = std::string(HANDSON_SOURCE_DIR) + "/tests/scenes/untuned/";
    const SceneDescription scene = loadScene(dir + "gearbox.json");
    const std::string file = dir + "gearbox-strip.json";
    const std::string script = readFile(file);
    std::map<InteractionMethod, TraineeTrial> by;
    for (InteractionMethod m :
         {InteractionMethod::Ours, InteractionMethod::Gesture, InteractionMethod::Controller}) {
        SCOPED_TRACE(std::string(methodName(m)));
        TraineeOptions o;
        o.seed = 2;
        const TraineeTrial t = runTraineeTrial(scene, "strip", script, file, m, o);
        EXPECT_TRUE(t.report.success) << t.report.stepsCompleted << "/" << t.report.stepsTotal;
        EXPECT_EQ(t.stats.givenUp, 0);
        // the rod is too long to turn in the fingers: every method sets it down turned and
        // takes it again; the nut is turned in the fingers by the assisted grasp only
        EXPECT_EQ(eventsOf(t, TraineeEvent::Kind::TurnRegrasp, "rod"), 1);
        EXPECT_EQ(eventsOf(t, TraineeEvent::Kind::TurnRegrasp, "nut"),
                  m == InteractionMethod::Ours ? 0 : 1);
        // the seal kit is out of reach: the controller's ray takes it, a hand steps for it
        EXPECT_EQ(eventsOf(t, TraineeEvent::Kind::RayGrab, "seals"),
                  m == InteractionMethod::Controller ? 1 : 0);
        EXPECT_EQ(eventsOf(t, TraineeEvent::Kind::Step, "seals"),
                  m == InteractionMethod::Controller ? 0 : 2);
        by.emplace(m, t);
    }
    // the controller is fastest: the ray saves it the steps, the wand no dwell of a gesture
    EXPECT_LT(by.at(InteractionMethod::Controller).report.completionTime,
              by.at(InteractionMethod::Gesture).report.completionTime);
}

TEST(Trainee, OnlyTheServiceBenchsCapIsOutOfReach) {
    const MotorModel motor = motorModel(InteractionMethod::Ours, 1);
    std::vector<std::string> far;
    for (const char* name :
         {"workbench", "fasteners", "a320-engine", "race-car", "service-bench"}) {
        const SceneDescription scene = findScene(name);
        for (const SceneObject& o : scene.parts) {
            double nearest = 1e9;
            for (const std::optional<Side> side :
                 {std::optional<Side>(), std::optional<Side>(Side::Left),
                  std::optional<Side>(Side::Right)})
                nearest =
                    std::min(nearest, (o.pose.position - traineeShoulder(scene, side)).norm());
            if (nearest > motor.reach) far.push_back(std::string(name) + "/" + o.id);
        }
        for (const Target& t : scene.targets) {
            if ((t.pose.position - traineeShoulder(scene, Side::Right)).norm() > motor.reach &&
                (t.pose.position - traineeShoulder(scene, Side::Left)).norm() > motor.reach)
                far.push_back(std::string(name) + "/" + t.id);
        }
    }
    EXPECT_EQ(far, std::vector<std::string>{"service-bench/cap"});
}

// The ablations are methods the experiment crosses: named "ours+NAME", each one setting changed.
TEST(Ablations, EachIsAMethodVariantWithItsOneSettingChanged) {
    const HandSettings plain = methodVariantFromName("ours").settings();
    EXPECT_EQ(methodVariantFromName("gesture").method, InteractionMethod::Gesture);
    const MethodVariant noBind = methodVariantFromName("ours+no-bind");
    EXPECT_EQ(noBind.name(), "ours+no-bind");
    EXPECT_TRUE(std::isinf(noBind.settings().bindSpeed));
    EXPECT_EQ(plain.bindSpeed, HandSettings{}.bindSpeed);
    EXPECT_EQ(methodVariantFromName("ours+block-fast-grasps").settings().blockGraspSpeed, 0.5);
    EXPECT_TRUE(std::isinf(plain.blockGraspSpeed));
    EXPECT_EQ(methodVariantFromName("ours+eq2-undamped").settings().particleUpdate,
              ParticleUpdate::PaperLiteral);
    EXPECT_EQ(methodVariantFromName("ours+constant-stiffness").settings().stiffnessGain, 0.0);
    EXPECT_EQ(methodVariantFromName("ours+no-pad-wrap").settings().padWrap, 0.0);
    EXPECT_GT(plain.padWrap, 0.0);
    EXPECT_EQ(ablations().size(), 5u);
    try {
        methodVariantFromName("ours+no-such");
        FAIL() << "an unknown ablation was taken";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("no-such"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("constant-stiffness"), std::string::npos);
    }
    EXPECT_THROW(methodVariantFromName("hands+no-bind"), std::invalid_argument);
}

// Eq. 2 as printed (an undamped spring) lets the skin ring: the trainee cannot keep hold of
// the workbench's parts and gives them up, where the damped form does the task.
TEST(Ablations, TheUndampedSkinOfEq2AsPrintedLosesWhatTheDampedOneHolds) {
    TraineeOptions o;
    o.seed = 2;
    const SceneDescription scene = findScene("workbench");
    const std::string file = referenceScript("workbench", "place-all");
    const MethodVariant undamped = methodVariantFromName("ours+eq2-undamped");
    const TraineeTrial t = runTraineeTrial(scene, "place-all", readFile(file), file,
                                           undamped.method, o, {}, undamped.settings());
    EXPECT_FALSE(t.report.success);
    EXPECT_GT(t.stats.regrasps, 0);
    EXPECT_TRUE(workbenchTrial(InteractionMethod::Ours, o).report.success);
}

}  // namespace
}  // namespace handson
