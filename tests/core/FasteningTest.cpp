// Threaded fasteners and tools (Fastening.h): the thread's mechanics as functions, then a bolt
// in a tapped plate turned through the simulation by a wand (the controller method: the wrist
// only) and by tools held in it.

#include <handson/core/Fastening.h>
#include <handson/core/Simulation.h>
#include <handson/core/TaskRunner.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace handson {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTurn = 2.0 * kPi;

FastenerSpec m8Bolt() {
    FastenerSpec s;
    s.thread = parseMetricThread("M8");
    s.threadLength = 0.020;  // 16 turns from the mouth to the seat
    s.runningTorque = 0.15;
    s.seatStiffness = 25.0;
    s.drive = Drive::Hex;
    s.driveSize = 0.013;
    s.drivePoint = Vec3(0.0, 0.00275, 0.0);
    return s;
}

TEST(Thread, IsoMetricPitchesAndDesignations) {
    EXPECT_DOUBLE_EQ(*isoMetricPitch(6.0), 0.001);
    EXPECT_DOUBLE_EQ(*isoMetricPitch(8.0), 0.00125);
    EXPECT_DOUBLE_EQ(*isoMetricPitch(10.0), 0.0015);
    EXPECT_DOUBLE_EQ(*isoMetricPitch(8.0, true), 0.001);
    EXPECT_FALSE(isoMetricPitch(7.0).has_value());
    const ThreadSpec fine = parseMetricThread("M10x1.25-LH");
    EXPECT_DOUBLE_EQ(fine.diameter, 0.010);
    EXPECT_DOUBLE_EQ(fine.pitch, 0.00125);
    EXPECT_EQ(fine.hand, ThreadHand::Left);
    EXPECT_EQ(parseMetricThread("M12").hand, ThreadHand::Right);
    for (const char* bad : {"", "8", "M", "Mx1", "M8x", "M8x0", "M8x9", "M7", "M8xfoo", "M-8"}) {
        try {
            parseMetricThread(bad);
            ADD_FAILURE() << "'" << bad << "' was read";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("thread '"), std::string::npos) << e.what();
        }
    }
}

TEST(Thread, RunsAtTheRunningTorqueThenSeatsAndItsTorqueRisesWithTheAngle) {
    const FastenerSpec spec = m8Bolt();
    ThreadState st;
    st.phase = ThreadPhase::Running;
    // run down in quarter turns with plenty of torque: the running torque until the seat
    int quarters = 0;
    while (st.phase == ThreadPhase::Running && quarters < 200) {
        const TurnResult r = turnThread(spec, st, kTurn / 4.0, 50.0);
        ++quarters;
        if (st.phase == ThreadPhase::Running) {
            EXPECT_FALSE(r.stalled);
            EXPECT_DOUBLE_EQ(st.torque, spec.runningTorque);
        }
    }
    ASSERT_EQ(st.phase, ThreadPhase::Seated);
    EXPECT_EQ(quarters, 64);  // 16 turns
    // past the seat, the torque rises with the angle turned
    double before = st.torque;
    for (int i = 0; i < 5; ++i) {
        turnThread(spec, st, degToRad(10.0), 50.0);
        EXPECT_NEAR(st.torque,
                    spec.runningTorque + spec.seatStiffness * (st.angle - spec.seatAngle()), 1e-9);
        if (i > 0) {
            EXPECT_NEAR(st.torque - before, spec.seatStiffness * degToRad(10.0), 1e-9);
        }
        before = st.torque;
    }
    // a driver that cannot reach more stalls at what it applies
    const double reached = st.torque;
    const TurnResult weak = turnThread(spec, st, degToRad(30.0), reached + 2.0);
    EXPECT_TRUE(weak.stalled);
    EXPECT_NEAR(st.torque, reached + 2.0, 1e-9);
    EXPECT_NEAR(weak.turned, 2.0 / spec.seatStiffness, 1e-9);
    EXPECT_NEAR(st.peakTorque, reached + 2.0, 1e-9);
}

TEST(Thread, LooseningNeedsTheBreakawayTorqueThenItTurnsOutAndComesFree) {
    const FastenerSpec spec = m8Bolt();
    ThreadState st;
    st.phase = ThreadPhase::Running;
    turnThread(spec, st, spec.seatAngle() + 0.8, 100.0);  // to 0.15 + 20 N·m
    ASSERT_EQ(st.phase, ThreadPhase::Seated);
    const double achieved = st.peakTorque;
    EXPECT_NEAR(achieved, spec.runningTorque + 0.8 * spec.seatStiffness, 1e-9);
    const double angle = st.angle;
    // a hand's finger-tight torque does not break it loose
    EXPECT_TRUE(turnThread(spec, st, -0.5, 1.2).stalled);
    EXPECT_DOUBLE_EQ(st.angle, angle);
    EXPECT_NEAR(looseningTorque(spec, st), spec.breakawayRatio * achieved, 1e-9);
    // the breakaway torque does; then it runs back at the running torque
    EXPECT_FALSE(turnThread(spec, st, -0.5, spec.breakawayRatio * achieved).stalled);
    EXPECT_TRUE(st.brokenAway);
    EXPECT_DOUBLE_EQ(looseningTorque(spec, st), spec.runningTorque);
    TurnResult r;
    int steps = 0;
    while (!r.cameFree && steps < 1000) {
        r = turnThread(spec, st, -kTurn / 8.0, 1.2);
        ++steps;
    }
    EXPECT_TRUE(r.cameFree);
    EXPECT_EQ(st.phase, ThreadPhase::Free);
    EXPECT_DOUBLE_EQ(st.angle, 0.0);
}

TEST(Thread, ACrookedStartCrossThreadsAndJams) {
    const FastenerSpec spec = m8Bolt();
    Pose feature;
    Pose bolt;
    bolt.position = Vec3(0.0, spec.threadLength, 0.0);
    bool crooked = true;
    EXPECT_TRUE(canStart(spec, threadApproach(bolt, feature), &crooked));
    EXPECT_FALSE(crooked);
    bolt.rotation = Quat(Eigen::AngleAxisd(degToRad(10.0), Vec3::UnitX()));
    EXPECT_TRUE(canStart(spec, threadApproach(bolt, feature), &crooked));
    EXPECT_TRUE(crooked);
    // too far off the axis, above the mouth or tilted past capture: it does not start at all
    Pose off = bolt;
    off.position.x() += 0.004;
    EXPECT_FALSE(canStart(spec, threadApproach(off, feature), &crooked));
    off = bolt;
    off.position.y() += 0.01;
    EXPECT_FALSE(canStart(spec, threadApproach(off, feature), &crooked));
    off.rotation = Quat(Eigen::AngleAxisd(degToRad(40.0), Vec3::UnitX()));
    off.position = bolt.position;
    EXPECT_FALSE(canStart(spec, threadApproach(off, feature), &crooked));
    ThreadState st;
    st.phase = ThreadPhase::CrossThreaded;
    // the hand drives it no further than half a turn and a little: it jams
    for (int i = 0; i < 40; ++i)
        turnThread(spec, st, kTurn / 8.0, 1.2);
    EXPECT_LT(st.turns(), spec.crossThreadTurns + 0.02);
    EXPECT_GT(st.turns(), spec.crossThreadTurns);
    EXPECT_NEAR(st.torque, 1.2, 1e-9);
}

TEST(Tool, ADriveFitsOnlyItsOwnSizeAndKind) {
    FastenerSpec head = m8Bolt();
    head.driveSize = 0.010;
    ToolSpec socket;
    socket.kind = ToolKind::Ratchet;
    socket.size = 0.013;
    EXPECT_FALSE(toolFits(socket, head));
    socket.size = 0.010;
    EXPECT_TRUE(toolFits(socket, head));
    socket.drive = Drive::HexSocket;
    EXPECT_FALSE(toolFits(socket, head));
    ToolSpec wrench;
    wrench.kind = ToolKind::TorqueWrench;
    wrench.lever = 0.3;
    wrench.setting = 25.0;
    EXPECT_DOUBLE_EQ(toolTorqueLimit(wrench, 200.0, 4.0), 25.0);
    wrench.kind = ToolKind::Spanner;
    EXPECT_DOUBLE_EQ(toolTorqueLimit(wrench, 200.0, 4.0), 60.0);
    wrench.kind = ToolKind::Screwdriver;
    EXPECT_DOUBLE_EQ(toolTorqueLimit(wrench, 200.0, 4.0), 4.0);
    EXPECT_EQ(toolKindFromName("torque-wrench"), ToolKind::TorqueWrench);
    EXPECT_THROW(toolKindFromName("hammer"), std::invalid_argument);
    EXPECT_EQ(driveFromName("hex-socket"), Drive::HexSocket);
    EXPECT_THROW(driveFromName("square"), std::invalid_argument);
}

// --- through the simulation -------------------------------------------------------------------

HandFrame noHands(double t) {
    HandFrame f;
    f.timestamp = t;
    return f;
}

ControllerFrame wand(const Pose& pose, double trigger) {
    ControllerFrame c;
    c.controllers[sideIndex(Side::Right)] = ControllerState{pose, trigger};
    return c;
}

// A plate 10 mm thick, its top at y = 0.05, with a 6.6 mm tapped hole (an M8's minor diameter)
// at the origin; a bolt (13 mm hex head 5.5 mm high as a cylinder, 20 mm shank) standing on the
// hole's mouth.
struct Rig {
    Simulation sim;
    PartId plateId = -1;
    PartId bolt = -1;
    int joint = -1;
    Pose feature;
    double t = 0.0;
    Pose wandPose;

    explicit Rig(const FastenerSpec& spec, double tiltDeg = 0.0,
                 InteractionMethod method = InteractionMethod::Controller)
        : sim([method] {
              HandSettings s;
              s.method = method;
              return s;
          }()) {
        const double hole = 0.0033, outer = 0.04, half = 0.005;
        CompoundShape plate;
        const double side = (outer - hole) / 2.0;
        const auto box = [](const Vec3& h) {
            return std::make_shared<PartShape>(PartShape{BoxShape{h}});
        };
        plate.children.push_back(
            {Pose{Vec3(-(hole + side), 0, 0), Quat::Identity()}, box(Vec3(side, half, outer))});
        plate.children.push_back(
            {Pose{Vec3(hole + side, 0, 0), Quat::Identity()}, box(Vec3(side, half, outer))});
        plate.children.push_back(
            {Pose{Vec3(0, 0, -(hole + side)), Quat::Identity()}, box(Vec3(hole, half, side))});
        plate.children.push_back(
            {Pose{Vec3(0, 0, hole + side), Quat::Identity()}, box(Vec3(hole, half, side))});
        BodyDescription p;
        p.name = "plate";
        p.shape = std::make_shared<PartShape>(PartShape{plate});
        p.mass = 0.0;
        p.pose.position = Vec3(0.0, 0.05 - half, 0.0);
        plateId = sim.addPart(p);
        CompoundShape b;
        b.children.push_back(
            {Pose{Vec3(0, 0.00275, 0), Quat::Identity()},
             std::make_shared<PartShape>(PartShape{CylinderShape{0.0065, 0.00275}})});
        b.children.push_back({Pose{Vec3(0, -0.010, 0), Quat::Identity()},
                              std::make_shared<PartShape>(PartShape{CylinderShape{0.004, 0.010}})});
        BodyDescription d;
        d.name = "bolt";
        d.shape = std::make_shared<PartShape>(PartShape{b});
        d.mass = 0.015;
        d.pose.position = Vec3(0.0, 0.05 + spec.threadLength, 0.0);
        d.pose.rotation = Quat(Eigen::AngleAxisd(degToRad(tiltDeg), Vec3::UnitX()));
        bolt = sim.addPart(d);
        feature.position = Vec3(0.0, 0.05, 0.0);
        joint = sim.addThreadedJoint(bolt, spec, feature, plateId);
        wandPose.position = sim.physics().pose(bolt).position + Vec3(0.0, 0.03, 0.0);
        wandPose.rotation = Quat::FromTwoVectors(-Vec3::UnitZ(), -Vec3::UnitY());
    }
    void frame(double trigger) { sim.push(noHands(t += 1.0 / 90.0), wand(wandPose, trigger)); }
    // the wand turned about the vertical by `deg` over `frames` frames (clockwise from above
    // for positive `deg`: a right-hand thread's tightening way)
    void twist(double deg, int frames, double trigger = 1.0) {
        for (int i = 0; i < frames; ++i) {
            wandPose.rotation = (Quat(Eigen::AngleAxisd(-degToRad(deg) / frames, Vec3::UnitY())) *
                                 wandPose.rotation)
                                    .normalized();
            frame(trigger);
        }
    }
    int count(FasteningEvent::Kind k) const {
        int n = 0;
        for (const FasteningEvent& e : sim.fastening().events())
            n += e.kind == k;
        return n;
    }
    const ThreadState& thread() const { return sim.fastening().thread(joint); }
    double height() const { return sim.physics().pose(bolt).position.y(); }
};

TEST(Fastening, ABoltStartedStraightRunsInPitchTimesTurnsAndCannotBePushedIn) {
    Rig rig(m8Bolt());
    for (int i = 0; i < 30; ++i)
        rig.frame(0.0);
    rig.frame(1.0);
    ASSERT_EQ(rig.sim.status(rig.bolt).state, GraspState::Bound);
    rig.twist(20.0, 10);  // it starts as it is turned
    ASSERT_EQ(rig.count(FasteningEvent::Kind::Started), 1);
    ASSERT_EQ(rig.thread().phase, ThreadPhase::Running);
    const double startAngle = rig.thread().angle;
    const double startHeight = rig.height();
    const Quat startRotation = rig.sim.physics().pose(rig.bolt).rotation;
    // ten turns with the wand, as a wrist would not but a test may: 2 turns a second
    double turned = 0.0;  // the bolt's own rotation about its axis, summed frame by frame
    Quat last = startRotation;
    for (int i = 0; i < 450; ++i) {
        rig.twist(3600.0 / 450.0, 1);
        const Quat now = rig.sim.physics().pose(rig.bolt).rotation;
        turned += -twistAngle(last, now, Vec3::UnitY());
        last = now;
    }
    const double turns = turned / kTurn;
    EXPECT_NEAR(turns, 10.0, 0.1) << "the bolt turns with the wand";
    EXPECT_NEAR((rig.thread().angle - startAngle) / kTurn, turns, 1e-6);
    const double advanced = startHeight - rig.height();
    EXPECT_NEAR(advanced, 0.00125 * turns, 0.01 * 0.00125 * turns) << "pitch x turns, within 1 %";
    // pushed down 5 mm without turning, it stays where the thread has it (after a frame: the
    // substeps trail the frame's time)
    rig.frame(1.0);
    const double before = rig.height();
    for (int i = 0; i < 30; ++i) {
        rig.wandPose.position.y() -= 0.005 / 30.0;
        rig.frame(1.0);
    }
    EXPECT_NEAR(rig.height(), before, 1e-6);
    // let go, it stays in the thread: it does not fall or fall over
    for (int i = 0; i < 60; ++i)
        rig.frame(0.0);
    EXPECT_NEAR(rig.height(), before, 1e-6);
    EXPECT_LT(std::acos(std::clamp((rig.sim.physics().pose(rig.bolt).rotation * Vec3::UnitY()).y(),
                                   -1.0, 1.0)),
              1e-6);
}

TEST(Fastening, StartedTenDegreesCrookedItCrossThreadsAndJams) {
    Rig rig(m8Bolt(), 10.0);
    for (int i = 0; i < 30; ++i)
        rig.frame(0.0);
    rig.wandPose.position = rig.sim.physics().pose(rig.bolt).position + Vec3(0.0, 0.03, 0.0);
    rig.frame(1.0);
    ASSERT_EQ(rig.sim.status(rig.bolt).state, GraspState::Bound);
    rig.twist(720.0, 180);
    EXPECT_EQ(rig.count(FasteningEvent::Kind::CrossThreaded), 1);
    EXPECT_EQ(rig.count(FasteningEvent::Kind::Started), 0);
    EXPECT_EQ(rig.thread().phase, ThreadPhase::CrossThreaded);
    EXPECT_LT(rig.thread().turns(), 0.55) << "it jams";
}

TEST(Fastening, TheWristTurnsItFingerTightOnlyAndARegripTurnsItOn) {
    FastenerSpec spec = m8Bolt();
    spec.threadLength = 0.0025;  // two turns to the seat
    Rig rig(spec);
    for (int i = 0; i < 30; ++i)
        rig.frame(0.0);
    rig.frame(1.0);
    // a wrist turns a quarter turn, lets go, turns back, grips again: nine times (the seat is
    // two turns in)
    for (int k = 0; k < 9; ++k) {
        rig.twist(90.0, 20, 1.0);
        rig.frame(0.0);
        rig.twist(-90.0, 20, 0.0);
        rig.frame(1.0);
        ASSERT_EQ(rig.sim.status(rig.bolt).state, GraspState::Bound) << "regrip " << k;
    }
    EXPECT_EQ(rig.count(FasteningEvent::Kind::Seated), 1);
    EXPECT_EQ(rig.thread().phase, ThreadPhase::Seated);
    // held in a hand alone it reaches the finger-tight torque, no more, however far it turns
    rig.twist(180.0, 60);
    EXPECT_NEAR(rig.thread().peakTorque, rig.sim.fastening().settings().fingerTightTorque, 1e-9);
    EXPECT_NEAR(rig.thread().angle,
                spec.seatAngle() + (1.2 - spec.runningTorque) / spec.seatStiffness, 1e-9);
    // turned back out: it breaks loose (finger-tight: within the hand's torque) and comes free
    rig.twist(-900.0, 250);
    EXPECT_EQ(rig.count(FasteningEvent::Kind::CameFree), 1);
    EXPECT_EQ(rig.thread().phase, ThreadPhase::Free);
    // free, it leaves with the wand
    const double before = rig.height();
    for (int i = 0; i < 45; ++i) {
        rig.wandPose.position.y() += 0.05 / 45.0;
        rig.frame(1.0);
    }
    EXPECT_GT(rig.height(), before + 0.04);
}

// a tool on the wand: a socket of `size` with a 30 cm handle, its drive at the tool's origin
struct ToolRig : Rig {
    PartId toolPart = -1;
    int tool = -1;
    ToolRig(const FastenerSpec& spec, const ToolSpec& ts) : Rig(spec) {
        CompoundShape shape;
        shape.children.push_back(
            {Pose{Vec3(0, 0.015, 0), Quat::Identity()},
             std::make_shared<PartShape>(PartShape{CylinderShape{0.011, 0.015}})});
        shape.children.push_back(
            {Pose{Vec3(0.15, 0.03, 0), Quat::Identity()},
             std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.15, 0.006, 0.01)}})});
        BodyDescription d;
        d.name = "tool";
        d.shape = std::make_shared<PartShape>(PartShape{shape});
        d.mass = 0.4;
        d.pose.position = Vec3(0.2, 0.0, 0.0);  // on the bench beside the plate
        toolPart = sim.addPart(d);
        ToolSpec s = ts;
        s.drivePoint = Vec3::Zero();
        s.driveAxis = Vec3(0.0, -1.0, 0.0);
        tool = sim.addTool(toolPart, s);
        // the wand over the tool's socket
        wandPose.position = Vec3(0.2, 0.05, 0.0);
    }
    // grip the tool, carry it over the bolt and lower it onto the head
    void putOn(const FastenerSpec& spec) {
        for (int i = 0; i < 10; ++i)
            frame(0.0);
        frame(1.0);
        const Vec3 head = sim.physics().pose(bolt).toTransform() * spec.drivePoint;
        const auto moveBy = [&](const Vec3& by, int frames) {
            for (int i = 0; i < frames; ++i) {
                wandPose.position += by / frames;
                frame(1.0);
            }
        };
        moveBy(Vec3(0.0, 0.1, 0.0), 30);
        const Vec3 drive = sim.physics().pose(toolPart).position;
        moveBy(Vec3(head.x() - drive.x(), 0.0, head.z() - drive.z()), 60);
        moveBy(Vec3(0.0, head.y() - sim.physics().pose(toolPart).position.y(), 0.0), 60);
    }
};

TEST(Fastening, ATorqueWrenchClicksAtItsSettingAndASocketOfTheWrongSizeDoesNotEngage) {
    FastenerSpec spec = m8Bolt();
    spec.threadLength = 0.0025;
    ToolSpec wrench;
    wrench.kind = ToolKind::TorqueWrench;
    wrench.size = 0.013;
    wrench.lever = 0.3;
    wrench.setting = 20.0;
    {
        ToolRig rig(spec, wrench);
        rig.putOn(spec);
        ASSERT_EQ(rig.sim.status(rig.toolPart).state, GraspState::Bound);
        ASSERT_EQ(rig.count(FasteningEvent::Kind::ToolOn), 1);
        ASSERT_EQ(rig.sim.fastening().toolJoint(rig.tool), rig.joint);
        rig.twist(1080.0, 270);  // run it down and tighten: three turns
        EXPECT_EQ(rig.count(FasteningEvent::Kind::Seated), 1);
        ASSERT_EQ(rig.count(FasteningEvent::Kind::Click), 1);
        for (const FasteningEvent& e : rig.sim.fastening().events()) {
            if (e.kind == FasteningEvent::Kind::Click) {
                EXPECT_NEAR(e.torque, wrench.setting, 0.02 * wrench.setting) << "within 2 %";
            }
        }
        EXPECT_NEAR(rig.thread().peakTorque, wrench.setting, 0.02 * wrench.setting);
        // turned on past the click it transmits nothing more
        const double angle = rig.thread().angle;
        rig.twist(60.0, 20);
        EXPECT_DOUBLE_EQ(rig.thread().angle, angle);
        EXPECT_EQ(rig.count(FasteningEvent::Kind::Click), 1) << "one click per pull";
        // back a little and pull again: it clicks again, at once
        rig.twist(-20.0, 10);
        rig.twist(20.0, 10);
        EXPECT_EQ(rig.count(FasteningEvent::Kind::Click), 2);
    }
    {
        FastenerSpec small = spec;
        small.driveSize = 0.010;  // a 10 mm head
        ToolSpec socket = wrench;
        socket.kind = ToolKind::Ratchet;  // with a 13 mm socket
        ToolRig rig(small, socket);
        rig.putOn(small);
        EXPECT_EQ(rig.count(FasteningEvent::Kind::ToolOn), 0);
        EXPECT_EQ(rig.count(FasteningEvent::Kind::WrongTool), 1);
        rig.twist(360.0, 90);
        EXPECT_EQ(rig.thread().phase, ThreadPhase::Free);
        for (const FasteningEvent& e : rig.sim.fastening().events()) {
            if (e.kind == FasteningEvent::Kind::WrongTool) {
                EXPECT_NE(e.detail.find("13 mm"), std::string::npos) << e.detail;
            }
        }
    }
}

TEST(Fastening, ARatchetDrivesOneWayAndFreewheelsBack) {
    FastenerSpec spec = m8Bolt();
    spec.threadLength = 0.010;
    ToolSpec ratchet;
    ratchet.kind = ToolKind::Ratchet;
    ratchet.size = 0.013;
    ToolRig rig(spec, ratchet);
    rig.putOn(spec);
    ASSERT_EQ(rig.count(FasteningEvent::Kind::ToolOn), 1);
    // swing and back, four times, without letting go
    for (int k = 0; k < 4; ++k) {
        rig.twist(60.0, 20);
        rig.twist(-60.0, 20);
    }
    // (each swing loses what the substeps trail the frames by as it turns round)
    EXPECT_NEAR(rig.thread().angle, 4.0 * degToRad(60.0), degToRad(12.0));
    EXPECT_EQ(rig.count(FasteningEvent::Kind::ToolOff), 0);
    // lifted off, it leaves the head
    for (int i = 0; i < 30; ++i) {
        rig.wandPose.position.y() += 0.001;
        rig.frame(1.0);
    }
    EXPECT_EQ(rig.count(FasteningEvent::Kind::ToolOff), 1);
    EXPECT_EQ(rig.sim.fastening().toolJoint(rig.tool), -1);
}

// A task of two fastening steps, run down by the wrist and then torqued with the wrench: the
// task runner judges them, and a spanner that goes past the tolerance, or a step done with
// another tool than the one it asks, is recorded and not done.
struct TaskRig : ToolRig {
    std::unique_ptr<TaskRunner> runner;
    TaskRig(const FastenerSpec& spec, const ToolSpec& toolSpec, double torque,
            std::optional<ToolKind> demand, double tolerance = 0.05)
        : ToolRig(spec, toolSpec) {
        Task task;
        task.id = "fit";
        task.title = "Fit the bolt";
        TaskStep thread;
        thread.id = "thread";
        thread.part = "bolt";
        thread.action = StepAction::Thread;
        TaskStep tighten;
        tighten.id = "tighten";
        tighten.part = "bolt";
        tighten.action = StepAction::Tighten;
        tighten.torque = torque;
        tighten.torqueTolerance = tolerance;
        tighten.tool = demand;
        tighten.after = {"thread"};
        task.steps = {thread, tighten};
        runner = std::make_unique<TaskRunner>(task, std::vector<Target>{},
                                              std::map<std::string, PartId>{{"bolt", bolt}}, sim);
    }
    void go(double trigger) {
        frame(trigger);
        runner->update(sim);
    }
    // run the bolt down with the wrist (quarter turns and regrips), let go
    void runDown(const FastenerSpec& spec) {
        const Vec3 toolAt = wandPose.position;
        wandPose.position = sim.physics().pose(bolt).position + Vec3(0.0, 0.03, 0.0);
        for (int i = 0; i < 5; ++i)
            go(0.0);
        const int quarters = static_cast<int>(std::ceil(spec.seatAngle() / (kPi / 2.0))) + 2;
        for (int k = 0; k < quarters; ++k) {
            for (int i = 0; i < 20; ++i) {
                twist(90.0 / 20.0, 1, 1.0);
                runner->update(sim);
            }
            go(0.0);
            twist(-90.0, 20, 0.0);
        }
        for (int i = 0; i < 5; ++i)
            go(0.0);
        wandPose.position = toolAt;
    }
    void torqueUp(double deg) {
        putOn(m8Bolt());
        for (int i = 0; i < 90; ++i) {
            twist(deg / 90.0, 1);
            runner->update(sim);
        }
        for (int i = 0; i < 30; ++i) {  // lift it off and let go
            wandPose.position.y() += 0.001;
            go(1.0);
        }
        for (int i = 0; i < 30; ++i)
            go(0.0);
    }
    int events(TaskEvent::Kind k) const {
        int n = 0;
        for (const TaskEvent& e : runner->allEvents())
            n += e.kind == k;
        return n;
    }
};

TEST(FasteningTask, RunDownByHandThenTorquedWithTheWrenchTheStepsAreDone) {
    FastenerSpec spec = m8Bolt();
    spec.threadLength = 0.0025;
    ToolSpec wrench;
    wrench.kind = ToolKind::TorqueWrench;
    wrench.size = 0.013;
    wrench.lever = 0.3;
    wrench.setting = 20.0;
    TaskRig rig(spec, wrench, 20.0, ToolKind::TorqueWrench);
    rig.runDown(spec);
    EXPECT_TRUE(rig.runner->progress()[0].done) << "run down to its seat";
    EXPECT_FALSE(rig.runner->progress()[1].done);
    EXPECT_EQ(rig.events(TaskEvent::Kind::ThreadStarted), 1);
    EXPECT_EQ(rig.events(TaskEvent::Kind::Seated), 1);
    rig.torqueUp(90.0);
    EXPECT_EQ(rig.events(TaskEvent::Kind::Click), 1);
    ASSERT_TRUE(rig.runner->progress()[1].done);
    EXPECT_NEAR(rig.runner->progress()[1].torque, 20.0, 0.4);
    EXPECT_EQ(rig.runner->outcome(), TaskOutcome::Succeeded);
    EXPECT_EQ(rig.events(TaskEvent::Kind::OverTorque), 0);
}

// A bolt in service (fitted at 20 N·m): it stands seated at that torque, a push does not move
// it, a task's tighten step is not done by its standing there; the ratchet set to loosen breaks
// it loose and the hand spins it out: what undid it is the ratchet, which broke it loose.
TEST(FasteningTask, AFittedBoltIsUndoneByWhatBreaksItLooseNotByTheHandThatSpinsItOut) {
    FastenerSpec spec = m8Bolt();
    spec.threadLength = 0.004;
    ToolSpec ratchet;
    ratchet.kind = ToolKind::Ratchet;
    ratchet.size = 0.013;
    ratchet.ratchetTightens = false;
    TaskRig rig(spec, ratchet, 20.0, std::nullopt, 0.1);
    rig.sim.fitThreadedJoint(rig.joint, 20.0);
    const double fitted = spec.seatAngle() + (20.0 - spec.runningTorque) / spec.seatStiffness;
    EXPECT_EQ(rig.thread().phase, ThreadPhase::Seated);
    EXPECT_DOUBLE_EQ(rig.thread().peakTorque, 20.0);
    EXPECT_DOUBLE_EQ(rig.thread().angle, fitted);
    const double seatedAt = 0.05 - spec.thread.pitch * (fitted - spec.seatAngle()) / (2.0 * kPi);
    EXPECT_NEAR(rig.height(), seatedAt, 1e-9);
    EXPECT_THROW(rig.sim.fitThreadedJoint(rig.joint, -1.0), std::invalid_argument);
    for (int i = 0; i < 30; ++i)
        rig.go(0.0);
    EXPECT_NEAR(rig.height(), seatedAt, 1e-9) << "it stays where the thread holds it";
    EXPECT_FALSE(rig.runner->progress()[0].done) << "standing in service is no thread step";
    EXPECT_FALSE(rig.runner->progress()[1].done) << "nor a tighten step";
    EXPECT_EQ(rig.events(TaskEvent::Kind::WrongTool), 0);
    // the ratchet breaks it loose: three swings the loosening way, freewheeling back
    rig.putOn(spec);
    ASSERT_EQ(rig.count(FasteningEvent::Kind::ToolOn), 1);
    for (int k = 0; k < 3; ++k) {
        rig.twist(-60.0, 20);
        rig.twist(60.0, 20);
    }
    EXPECT_TRUE(rig.thread().brokenAway);
    EXPECT_LT(rig.thread().angle, fitted - degToRad(90.0));
    ASSERT_TRUE(rig.sim.fastening().loosenedWith(rig.joint).has_value());
    EXPECT_EQ(*rig.sim.fastening().loosenedWith(rig.joint), ToolKind::Ratchet);
    for (int i = 0; i < 30; ++i) {  // lifted off the head, and put down aside
        rig.wandPose.position.y() += 0.001;
        rig.frame(1.0);
    }
    for (int i = 0; i < 60; ++i) {
        rig.wandPose.position.x() += 0.2 / 60.0;
        rig.frame(1.0);
    }
    for (int i = 0; i < 30; ++i)
        rig.frame(0.0);
    EXPECT_EQ(rig.count(FasteningEvent::Kind::ToolOff), 1);
    // spun out by hand (the wand on the bolt itself), quarter turns and regrips
    rig.wandPose.position = rig.sim.physics().pose(rig.bolt).position + Vec3(0.0, 0.03, 0.0);
    rig.wandPose.rotation = Quat::FromTwoVectors(-Vec3::UnitZ(), -Vec3::UnitY());
    for (int k = 0; k < 16 && rig.count(FasteningEvent::Kind::CameFree) == 0; ++k) {
        rig.go(0.0);
        rig.twist(-90.0, 20, 1.0);
        rig.go(0.0);
        rig.twist(90.0, 20, 0.0);
        rig.wandPose.position = rig.sim.physics().pose(rig.bolt).position + Vec3(0.0, 0.03, 0.0);
    }
    EXPECT_EQ(rig.count(FasteningEvent::Kind::CameFree), 1);
    EXPECT_EQ(rig.thread().phase, ThreadPhase::Free);
    ASSERT_TRUE(rig.sim.fastening().loosenedWith(rig.joint).has_value());
    EXPECT_EQ(*rig.sim.fastening().loosenedWith(rig.joint), ToolKind::Ratchet)
        << "what broke it loose undid it";
}

TEST(FasteningTask, PastTheToleranceWithASpannerIsOverTorqueAndAnotherToolIsNotTheStep) {
    FastenerSpec spec = m8Bolt();
    spec.threadLength = 0.0025;
    ToolSpec spanner;
    spanner.kind = ToolKind::Spanner;
    spanner.size = 0.013;
    spanner.lever = 0.2;
    {
        TaskRig rig(spec, spanner, 10.0, std::nullopt);
        rig.runDown(spec);
        rig.torqueUp(90.0);  // 25 N·m per rad: to about 40 N·m
        EXPECT_EQ(rig.events(TaskEvent::Kind::OverTorque), 1);
        EXPECT_FALSE(rig.runner->progress()[1].done);
        EXPECT_GT(rig.runner->progress()[1].torque, 10.5);
    }
    {
        TaskRig rig(spec, spanner, 10.0, ToolKind::TorqueWrench, 0.15);
        rig.runDown(spec);
        rig.torqueUp(20.0);  // about 10 N·m, but with a spanner
        EXPECT_NEAR(rig.runner->progress()[1].torque, 10.0, 1.5);
        EXPECT_FALSE(rig.runner->progress()[1].done);
        EXPECT_EQ(rig.events(TaskEvent::Kind::WrongTool), 1);
        EXPECT_EQ(rig.events(TaskEvent::Kind::OverTorque), 0);
    }
}

TEST(Fastening, BadJointsAndToolsAreRefused) {
    Simulation sim;
    BodyDescription fixture;
    fixture.name = "stand";
    fixture.shape = std::make_shared<PartShape>(PartShape{BoxShape{}});
    fixture.mass = 0.0;
    const PartId f = sim.addPart(fixture);
    BodyDescription part = fixture;
    part.name = "bolt";
    part.mass = 0.01;
    part.pose.position = Vec3(0.2, 0.1, 0.0);
    const PartId b = sim.addPart(part);
    EXPECT_THROW(sim.addThreadedJoint(f, m8Bolt(), Pose{}), std::invalid_argument);
    EXPECT_THROW(sim.addThreadedJoint(17, m8Bolt(), Pose{}), std::out_of_range);
    FastenerSpec bad = m8Bolt();
    bad.thread.pitch = 0.0;
    EXPECT_THROW(sim.addThreadedJoint(b, bad, Pose{}), std::invalid_argument);
    bad = m8Bolt();
    bad.threadLength = -1.0;
    EXPECT_THROW(sim.addThreadedJoint(b, bad, Pose{}), std::invalid_argument);
    EXPECT_EQ(sim.addThreadedJoint(b, m8Bolt(), Pose{}), 0);
    EXPECT_THROW(sim.addThreadedJoint(b, m8Bolt(), Pose{}), std::invalid_argument);
    ToolSpec t;
    t.kind = ToolKind::TorqueWrench;
    t.setting = 0.0;
    EXPECT_THROW(sim.addTool(b, t), std::invalid_argument);
    EXPECT_THROW(sim.addTool(f, ToolSpec{}), std::invalid_argument);
}

}  // namespace
}  // namespace handson
