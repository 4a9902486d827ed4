// The task runner over a real simulation: parts moved by hand (setPose) rather than by a
// virtual hand, so that each rule is checked on its own.

#include <handson/core/TaskRunner.h>

#include <gtest/gtest.h>

namespace handson {
namespace {

struct Bench {
    Simulation sim;
    std::map<std::string, PartId> parts;
    std::vector<Target> targets;
    Task task;

    Bench() {
        auto cube = std::make_shared<PartShape>(PartShape{BoxShape{Vec3::Constant(0.02)}});
        for (const char* name : {"hub", "nut"}) {
            BodyDescription d;
            d.name = name;
            d.shape = cube;
            d.mass = 0.2;
            d.pose.position = Vec3(parts.empty() ? -0.2 : 0.2, 0.02, 0.1);
            parts[name] = sim.addPart(d);
        }
        Target a;
        a.id = "hub-place";
        a.pose.position = Vec3(-0.1, 0.02, -0.1);
        a.positionTolerance = 0.01;
        a.angleTolerance = degToRad(15.0);
        Target b = a;
        b.id = "nut-place";
        b.pose.position = Vec3(0.1, 0.02, -0.1);
        b.snap = true;
        targets = {a, b};
        task.id = "assemble";
        task.timeLimit = 10.0;
        task.steps = {{"hub",
                       "Put the hub on",
                       "hub",
                       StepAction::Place,
                       "hub-place",
                       0.1,
                       {},
                       {},
                       0.0,
                       0.1,
                       std::nullopt},
                      {"nut",
                       "Put the nut on",
                       "nut",
                       StepAction::Place,
                       "nut-place",
                       0.1,
                       {"hub"},
                       {},
                       0.0,
                       0.1,
                       std::nullopt}};
    }
    void run(TaskRunner& r, double seconds) {
        const double end = sim.time() + seconds;
        HandFrame f;
        while (sim.time() < end - 1e-9) {
            f.timestamp = sim.time() + 0.01;
            sim.push(f);
            r.update(sim);
        }
    }
    void put(const std::string& part, const Vec3& at, double angleDeg = 0.0) {
        Pose p;
        p.position = at;
        p.rotation = Quat(Eigen::AngleAxisd(degToRad(angleDeg), Vec3::UnitY()));
        sim.physics().setPose(parts.at(part), p);
    }
};

std::vector<TaskEvent::Kind> kinds(const std::vector<TaskEvent>& events) {
    std::vector<TaskEvent::Kind> out;
    for (const auto& e : events)
        out.push_back(e.kind);
    return out;
}

// A step not done says where its part was left: how far from its target and how far turned
// (what `handson-cli run` prints for it, and a trainer asks first).
TEST(TaskRunner, AStepNotDoneSaysHowFarItsPartIsFromItsTarget) {
    Bench b;
    TaskRunner r(b.task, b.targets, b.parts, b.sim);
    b.put("hub", Vec3(-0.1, 0.02, -0.05), 30.0);  // 50 mm short, turned 30 degrees
    b.run(r, 0.5);
    ASSERT_FALSE(r.progress()[0].done);
    EXPECT_NEAR(r.progress()[0].offBy, 0.05, 0.002);
    EXPECT_NEAR(radToDeg(r.progress()[0].offByAngle), 30.0, 1.0);
    b.put("hub", Vec3(-0.105, 0.02, -0.1), 10.0);  // within 10 mm and 15 degrees
    b.run(r, 0.5);
    EXPECT_TRUE(r.progress()[0].done);
    EXPECT_LT(r.progress()[0].offBy, 0.01);
}

TEST(TaskRunner, StepsCompleteInOrderAndTheTaskSucceeds) {
    Bench b;
    TaskRunner r(b.task, b.targets, b.parts, b.sim);
    EXPECT_EQ(r.currentStep(), 0);
    b.run(r, 0.5);
    EXPECT_EQ(r.stepsDone(), 0);
    b.put("hub", Vec3(-0.105, 0.02, -0.1), 10.0);  // within 10 mm and 15 degrees
    b.run(r, 0.5);
    EXPECT_TRUE(r.progress()[0].done);
    EXPECT_EQ(r.currentStep(), 1);
    EXPECT_NEAR(r.progress()[1].availableAt, r.progress()[0].doneAt, 1e-9);
    b.put("nut", Vec3(0.104, 0.02, -0.1));
    b.run(r, 0.5);
    EXPECT_EQ(r.outcome(), TaskOutcome::Succeeded);
    EXPECT_EQ(r.stepsDone(), 2);
    EXPECT_EQ(r.wrongOrderAttempts(), 0);
    EXPECT_GT(r.completionTime(), 1.0);
    EXPECT_LT(r.completionTime(), 1.6);
    // the snapping target put the nut exactly in place and locked it
    EXPECT_TRUE(
        b.sim.physics().pose(b.parts["nut"]).position.isApprox(Vec3(0.1, 0.02, -0.1), 1e-9));
    EXPECT_TRUE(b.sim.physics().isStatic(b.parts["nut"]));
    const auto events = kinds(r.allEvents());
    EXPECT_EQ(events, (std::vector<TaskEvent::Kind>{
                          TaskEvent::Kind::StepDone, TaskEvent::Kind::Snap,
                          TaskEvent::Kind::StepDone, TaskEvent::Kind::Succeeded}));
}

TEST(TaskRunner, OutOfToleranceOrOutOfOrderDoesNotCount) {
    Bench b;
    TaskRunner r(b.task, b.targets, b.parts, b.sim);
    b.put("hub", Vec3(-0.1, 0.02, -0.115));  // 15 mm off
    b.run(r, 0.5);
    EXPECT_FALSE(r.progress()[0].done);
    b.put("hub", Vec3(-0.1, 0.02, -0.1), 30.0);  // turned too far
    b.run(r, 0.5);
    EXPECT_FALSE(r.progress()[0].done);
    b.put("hub", Vec3(-0.3, 0.02, 0.1));
    // the nut before the hub: a wrong-order attempt, counted once while it stays there
    b.put("nut", Vec3(0.1, 0.02, -0.1));
    b.run(r, 1.0);
    EXPECT_FALSE(r.progress()[1].done);
    EXPECT_EQ(r.wrongOrderAttempts(), 1);
    EXPECT_FALSE(b.sim.physics().isStatic(b.parts["nut"])) << "no snap out of order";
    b.put("nut", Vec3(0.3, 0.02, 0.1));
    b.run(r, 0.2);
    b.put("nut", Vec3(0.1, 0.02, -0.1));
    b.run(r, 0.2);
    EXPECT_EQ(r.wrongOrderAttempts(), 2);
    EXPECT_EQ(r.progress()[1].wrongOrder, 2);
}

TEST(TaskRunner, RemovalStepsAndTheTimeLimit) {
    Bench b;
    b.task.steps = {{"off",
                     "Take the hub off",
                     "hub",
                     StepAction::Remove,
                     "",
                     0.1,
                     {},
                     {},
                     0.0,
                     0.1,
                     std::nullopt},
                    {"on",
                     "Put the nut on",
                     "nut",
                     StepAction::Place,
                     "nut-place",
                     0.1,
                     {"off"},
                     {},
                     0.0,
                     0.1,
                     std::nullopt}};
    b.task.timeLimit = 2.0;
    TaskRunner r(b.task, b.targets, b.parts, b.sim);
    b.put("hub", Vec3(-0.2, 0.02, 0.05));  // 5 cm: not removed yet
    b.run(r, 0.3);
    EXPECT_FALSE(r.progress()[0].done);
    b.put("hub", Vec3(-0.2, 0.02, -0.05));  // 15 cm from where it began
    b.run(r, 0.3);
    EXPECT_TRUE(r.progress()[0].done);
    b.run(r, 2.0);
    EXPECT_EQ(r.outcome(), TaskOutcome::Failed);
    EXPECT_EQ(r.allEvents().back().kind, TaskEvent::Kind::Failed);
    EXPECT_NE(r.allEvents().back().detail.find("1 of 2 steps"), std::string::npos);
    b.run(r, 1.0);  // nothing changes after the end
    EXPECT_EQ(r.allEvents().back().kind, TaskEvent::Kind::Failed);
}

// A part knocked off the bench lands on the room's floor: the task says so once, and where
TEST(TaskRunner, APartOnTheFloorIsAnEventThatSaysWhere) {
    Bench b;
    TaskRunner r(b.task, b.targets, b.parts, b.sim);
    b.put("nut", Vec3(0.95, 0.1, 0.2));  // beyond the bench's edge
    b.run(r, 1.5);
    int floor = 0;
    for (const TaskEvent& e : r.allEvents()) {
        if (e.kind != TaskEvent::Kind::Floor) continue;
        ++floor;
        EXPECT_EQ(e.part, "nut");
        EXPECT_NE(e.detail.find("on the floor at x 0.9"), std::string::npos) << e.detail;
        EXPECT_EQ(taskEventName(e.kind), "floor");
    }
    EXPECT_EQ(floor, 1);
    EXPECT_EQ(r.outcome(), TaskOutcome::Running);
}

TEST(TaskRunner, RefusesStepsThatNameWhatIsNotThere) {
    Bench b;
    b.task.steps[1].part = "wheel";
    EXPECT_THROW(TaskRunner(b.task, b.targets, b.parts, b.sim), std::invalid_argument);
}

}  // namespace
}  // namespace handson
