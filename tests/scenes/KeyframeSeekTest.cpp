// Seeks from keyframes (TrialKeyframes): wherever a seek lands, the run shows exactly what the
// trial itself showed at that frame, bit for bit — every part's pose, velocity and grasp, both
// hands' bones and skin particles, the task's progress and events — backward and forward, with
// every method, on the longest built-in trial and on a real recording.

#include <handson/devices/Recording.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/trial/TrialKeyframes.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

#include "../support/Hash.h"
#include "../support/Recordings.h"

namespace handson {
namespace {

// Everything the window shows of a run, and what decides how it goes on, as one hash.
std::uint64_t stateHash(const SceneInstance& instance, const TaskRunner& runner) {
    using test::fnv1a;
    const Simulation& sim = instance.simulation();
    std::uint64_t h = test::kFnvOffset;
    const auto vec = [&](const Vec3& v) {
        const double d[3] = {v.x(), v.y(), v.z()};
        h = fnv1a(d, sizeof d, h);
    };
    const auto pose = [&](const Pose& p) {
        vec(p.position);
        const double q[4] = {p.rotation.w(), p.rotation.x(), p.rotation.y(), p.rotation.z()};
        h = fnv1a(q, sizeof q, h);
    };
    const double t = sim.time();
    h = fnv1a(&t, sizeof t, h);
    for (const ScenePart& part : instance.parts()) {
        pose(sim.physics().pose(part.simId));
        vec(sim.physics().linearVelocity(part.simId));
        vec(sim.physics().angularVelocity(part.simId));
        const PartStatus& s = sim.status(part.simId);
        const int state[4] = {static_cast<int>(s.state), s.heldBy[0] ? 1 : 0, s.heldBy[1] ? 1 : 0,
                              sim.physics().isAsleep(part.simId) ? 1 : 0};
        h = fnv1a(state, sizeof state, h);
    }
    for (Side side : {Side::Left, Side::Right}) {
        const HandState& hand = sim.hands().hand(side);
        h = fnv1a(&hand.active, sizeof hand.active, h);
        if (!hand.active) continue;
        for (const Pose& bone : hand.contactPose.bones)
            pose(bone);
        for (const Vec3& p : hand.particles.position)
            vec(p);
    }
    const int progress[3] = {runner.stepsDone(), runner.currentStep(),
                             static_cast<int>(runner.allEvents().size())};
    h = fnv1a(progress, sizeof progress, h);
    const long drops = runner.drops();
    return fnv1a(&drops, sizeof drops, h);
}

std::shared_ptr<const TrialInput> referenceInput(const SceneDescription& scene,
                                                 const std::string& task,
                                                 InteractionMethod method) {
    const std::string file = referenceScript(scene.name, task);
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return std::make_shared<const TrialInput>(
        materialized(scriptTrialInput(text.str(), file, scene, method, std::nullopt)));
}

struct Straight {
    std::vector<std::uint64_t> afterFrame;  ///< [k]: the state once frames 0..k are taken
    std::uint64_t start = 0;                ///< before the first frame
};

// The trial played once, straight through, as `handson-cli run` plays it: its state after every
// frame it took, indexed by the input's frames (a frame the gate dropped repeats the state).
Straight playStraight(const SceneDescription& scene, const std::string& task,
                      InteractionMethod method, const TrialInput& input) {
    Straight s;
    TrialRun run(scene, task, method, input.description);
    s.start = stateHash(run.instance(), run.runner());
    FrameCursor cursor(input);
    HandFrame frame;
    ControllerFrame wands;
    while (!run.finished() && cursor.nextTime()) {
        cursor.take(frame, wands);
        run.push(frame, wands);
        s.afterFrame.push_back(stateHash(run.instance(), run.runner()));
    }
    return s;
}

std::uint64_t expected(const Straight& s, std::size_t next) {
    return next == 0 ? s.start : s.afterFrame.at(std::min(next, s.afterFrame.size()) - 1);
}

// Seeks to `times` in turn (each from where the last left the run, as the window does) and
// checks each against the straight run.
void seekAndCompare(const SceneDescription& scene, const std::string& task,
                    InteractionMethod method, const std::shared_ptr<const TrialInput>& input,
                    const std::vector<double>& times) {
    const Straight straight = playStraight(scene, task, method, *input);
    TrialKeyframes keyframes(
        input, [&] { return std::make_unique<TrialRun>(scene, task, method, input->description); });
    keyframes.build();
    ASSERT_TRUE(keyframes.complete());
    const double seconds = input->frames.back().timestamp - input->frames.front().timestamp;
    // one at the start and one every kKeyframeSeconds of simulation (a trial that ends early
    // has fewer)
    EXPECT_GE(keyframes.size(), 2u);
    EXPECT_LE(static_cast<double>(keyframes.size()), 2.0 + seconds / TrialRun::kKeyframeSeconds);
    TrialKeyframes::Position at;
    int backward = 0;
    for (double t : times) {
        const std::size_t before = at.next;
        at = keyframes.seek(t, std::move(at));
        ASSERT_TRUE(at.run);
        // every frame at or before t is taken, none after (or the task ended first)
        const bool ended = at.run->finished() || at.next == input->frames.size();
        if (!ended) {
            EXPECT_GT(input->frames[at.next].timestamp, t);
        }
        if (at.next > 0) {
            EXPECT_LE(input->frames[at.next - 1].timestamp, t);
        }
        backward += at.next < before;
        EXPECT_EQ(stateHash(at.run->instance(), at.run->runner()), expected(straight, at.next))
            << scene.name << "/" << task << " " << methodName(method) << ": seek to " << t
            << " s (frame " << at.next << ") shows a state the trial did not have there";
    }
    EXPECT_GT(backward, 0) << "the seeks went backward at least once";
}

std::vector<double> randomTimes(const TrialInput& input, int count, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> at(input.frames.front().timestamp,
                                              input.frames.back().timestamp);
    std::vector<double> times;
    for (int i = 0; i < count; ++i)
        times.push_back(at(random));
    return times;
}

TEST(KeyframeSeek, TwentyRandomSeeksIntoTheLongestBuiltInTrialShowWhatTheTrialShowed) {
    // the A320 oil filter cover: the longest reference trial (about a minute, every part of the
    // fastening and the assisted grasp in it)
    const SceneDescription scene = findScene("a320-engine");
    const auto input = referenceInput(scene, "oil-filter-cover", InteractionMethod::Ours);
    ASSERT_GT(input->frames.back().timestamp, 40.0);
    seekAndCompare(scene, "oil-filter-cover", InteractionMethod::Ours, input,
                   randomTimes(*input, 20, 20261225u));
}

TEST(KeyframeSeek, SeeksAreExactWithEveryMethod) {
    const SceneDescription scene = findScene("workbench");
    for (InteractionMethod m :
         {InteractionMethod::Physics, InteractionMethod::Gesture, InteractionMethod::Controller}) {
        SCOPED_TRACE(std::string(methodName(m)));
        const auto input = referenceInput(scene, "place-all", m);
        seekAndCompare(scene, "place-all", m, input, randomTimes(*input, 6, 7u));
    }
}

TEST(KeyframeSeek, SeeksIntoFasteningAndCrowdedTrialsAreExact) {
    // bolts in their threads (the fastening pass's joints, fasteners let through their holes,
    // the torque wrench) and the race car's parts: what a keyframe's copy must carry besides
    // poses
    for (const auto& [name, task] : {std::pair<const char*, const char*>{"fastening", "torque"},
                                     {"fastening", "run-in"},
                                     {"race-car", "front-hubs-and-wing"}}) {
        SCOPED_TRACE(std::string(name) + "/" + task);
        const SceneDescription scene = findScene(name);
        const auto input = referenceInput(scene, task, InteractionMethod::Ours);
        seekAndCompare(scene, task, InteractionMethod::Ours, input, randomTimes(*input, 8, 11u));
    }
}

TEST(KeyframeSeek, SeeksIntoARealRecordingAreExact) {
    // two hands, frames with gaps and low confidence: a Leap recording, not a script
    const SceneDescription scene = findScene("workbench");
    auto source = openRecording((test::recordingsDir() / "confidence-74fps.jsonl").string());
    auto input = std::make_shared<TrialInput>();
    input->frames = readAllFrames(*source);
    input->description = source->description();
    ASSERT_GT(input->frames.size(), 1000u);
    // exactly on a frame's time, just before one, the first and the last frame, and random
    std::vector<double> times = randomTimes(*input, 8, 3u);
    times.push_back(input->frames[500].timestamp);
    times.push_back(std::nextafter(input->frames[200].timestamp, 0.0));
    times.push_back(input->frames.front().timestamp);
    times.push_back(input->frames.back().timestamp);
    seekAndCompare(scene, "place-all", InteractionMethod::Ours, input, times);
}

TEST(KeyframeSeek, ASeekBeforeTheKeyframesAreBuiltIsExactToo) {
    // the window seeks while its keyframes are still being built: from a fresh run, or from
    // the run it has
    const SceneDescription scene = findScene("workbench");
    const auto input = referenceInput(scene, "place-all", InteractionMethod::Ours);
    const Straight straight = playStraight(scene, "place-all", InteractionMethod::Ours, *input);
    TrialKeyframes keyframes(input, [&] {
        return std::make_unique<TrialRun>(scene, "place-all", InteractionMethod::Ours,
                                          input->description);
    });
    TrialKeyframes::Position at = keyframes.seek(5.0);
    EXPECT_EQ(stateHash(at.run->instance(), at.run->runner()), expected(straight, at.next));
    at = keyframes.seek(9.0, std::move(at));
    EXPECT_EQ(stateHash(at.run->instance(), at.run->runner()), expected(straight, at.next));
    at = keyframes.seek(2.0, std::move(at));
    EXPECT_EQ(stateHash(at.run->instance(), at.run->runner()), expected(straight, at.next));
}

TEST(KeyframeSeek, AStoppedSeekEndsOnTheWay) {
    const SceneDescription scene = findScene("workbench");
    const auto input = referenceInput(scene, "place-all", InteractionMethod::Ours);
    TrialKeyframes keyframes(input, [&] {
        return std::make_unique<TrialRun>(scene, "place-all", InteractionMethod::Ours,
                                          input->description);
    });
    int frames = 0;
    TrialKeyframes::Position at = keyframes.seek(30.0, {}, [&] { return ++frames > 50; });
    EXPECT_EQ(at.next, 50u);
    EXPECT_LT(input->frames[at.next - 1].timestamp, 30.0);
}

}  // namespace
}  // namespace handson
