// A compiled hand script as a stream of tracker frames (TaskScript.h): the keys eased into
// frames at the script's rate, the trainee's tremor, the controller's wands held in the hands.

#include <handson/core/HandPoser.h>
#include <handson/core/HandScript.h>
#include <handson/scenes/TaskScript.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace handson {

namespace {

// The wand held in the hand of `frame` on side `side`: its tip a fixed point under the palm
// (where a pinch of a few centimetres would be), pointing where the fingers point, its trigger
// pulled while the script holds a part. `key` is that hand's key at or before the frame
// (advanced here).
void wandAt(const std::vector<MotionKey>& keys, Side side, std::size_t& key, const Vec3& wandTip,
            const HandFrame& frame, ControllerFrame& c) {
    while (key + 1 < keys.size() && keys[key + 1].time <= frame.timestamp)
        ++key;
    if (const auto& hand = frame.hand(side)) {
        ControllerState s;
        s.pose.position = hand->palm.position + hand->palm.rotation * wandTip;
        s.pose.rotation = hand->palm.rotation * Quat(Eigen::AngleAxisd(kPi, Vec3::UnitY()));
        s.trigger = keys[key].holding ? 1.0 : 0.0;
        c.controllers[static_cast<std::size_t>(sideIndex(side))] = s;
    }
}

// Both hands' wands for `frame`: the script's hand, and its second hand if it has one. `key`
// and `secondKey` are each hand's current motion key, carried from frame to frame.
ControllerFrame wandsAt(const CompiledScript& script, const std::array<Vec3, 2>& tips,
                        std::size_t& key, std::size_t& secondKey, const HandFrame& frame) {
    ControllerFrame c;
    wandAt(script.keys, script.side, key, tips[static_cast<std::size_t>(sideIndex(script.side))],
           frame, c);
    if (script.secondHand) {
        const Side s = script.secondHand->side;
        wandAt(script.secondHand->keys, s, secondKey, tips[static_cast<std::size_t>(sideIndex(s))],
               frame, c);
    }
    return c;
}

std::array<Vec3, 2> wandTips() {
    const HandDimensions dims = HandDimensions::defaultAdult();
    return {pinchGripFor(dims, Side::Left, 0.04).centre,
            pinchGripFor(dims, Side::Right, 0.04).centre};
}

}  // namespace

ScriptFrameStream::ScriptFrameStream(const CompiledScript& script, double endTime,
                                     const HandDimensions& dims)
    : script_(script), hand_(script.side, dims) {
    const auto keyInto = [](HandScript& hand, const MotionKey& k) {
        if (k.thumbOut) {
            hand.key(k.time, powerPose(k.palm, k.grip, *k.thumbOut));
        } else {
            hand.key(k.time, k.palm, k.grip, k.pinch);
        }
    };
    for (const MotionKey& k : script_.keys)
        keyInto(hand_, k);
    if (script_.secondHand) {
        second_.emplace(script_.secondHand->side, dims);
        for (const MotionKey& k : script_.secondHand->keys)
            keyInto(*second_, k);
    }
    // the frames scriptFrames() gives: i / rate for i = 0 .. floor(end * rate)
    const double end = std::min(script_.duration(), endTime);
    count_ = static_cast<long>(std::floor(end * script_.rate + 1e-9)) + 1;
    wandTip_ = wandTips();
    if (script_.tremorScale > 0.0) {
        // band-limited tremor: a few sinusoids around the measured centroid, random phases,
        // scaled to the measured per-axis RMS (a sum of n unit sinusoids has RMS sqrt(n / 2));
        // a second hand has its own
        tremor_ = defaultTremor();
        std::mt19937 rng(script_.seed * 40503u + 7u);
        std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi), spread(-2.0, 2.0);
        auto draw = [&](Waves& freq, Waves& phases) {
            for (auto& axis : freq)
                for (double& f : axis)
                    f = std::max(2.0, tremor_.centroidHz + spread(rng));
            for (auto& axis : phases)
                for (double& f : axis)
                    f = phase(rng);
        };
        draw(freq_, phase_);
        if (second_) draw(secondFreq_, secondPhase_);
    }
}

Vec3 ScriptFrameStream::tremorAt(double t, const Waves& freq, const Waves& phase) const {
    const double norm = 1.0 / std::sqrt(kWaves / 2.0);
    Vec3 offset;
    for (int a = 0; a < 3; ++a) {
        double s = 0.0;
        for (int w = 0; w < kWaves; ++w)
            s += std::sin(2.0 * kPi *
                              freq[static_cast<std::size_t>(a)][static_cast<std::size_t>(w)] * t +
                          phase[static_cast<std::size_t>(a)][static_cast<std::size_t>(w)]);
        offset[a] = script_.tremorScale * tremor_.rms[a] * norm * s;
    }
    return offset;
}

bool ScriptFrameStream::next(HandFrame& f, ControllerFrame& wands) {
    if (next_ >= count_) return false;
    f = HandFrame{};
    f.timestamp = static_cast<double>(next_) / script_.rate;
    ++next_;
    f.hand(script_.side) = hand_.handAt(f.timestamp);
    if (second_) f.hand(second_->side()) = second_->handAt(f.timestamp);
    if (script_.tremorScale > 0.0) {
        if (auto& hand = f.hand(script_.side)) {
            const Vec3 offset = tremorAt(f.timestamp, freq_, phase_);
            hand = transformed(*hand, Transform(Eigen::Translation3d(offset)));
        }
        if (second_) {
            if (auto& hand = f.hand(second_->side())) {
                const Vec3 offset = tremorAt(f.timestamp, secondFreq_, secondPhase_);
                hand = transformed(*hand, Transform(Eigen::Translation3d(offset)));
            }
        }
    }
    wands = wandsFor(f);
    return true;
}

ControllerFrame ScriptFrameStream::wandsFor(const HandFrame& f) {
    return wandsAt(script_, wandTip_, key_, secondKey_, f);
}

std::vector<HandFrame> scriptMotionFrames(const CompiledScript& script,
                                          const HandDimensions& dims) {
    ScriptFrameStream stream(script, std::numeric_limits<double>::infinity(), dims);
    std::vector<HandFrame> frames;
    frames.reserve(static_cast<std::size_t>(stream.frameCount()));
    HandFrame f;
    ControllerFrame unused;
    while (stream.next(f, unused))
        frames.push_back(std::move(f));
    return frames;
}

std::vector<ControllerFrame> scriptControllerFrames(const CompiledScript& script,
                                                    const std::vector<HandFrame>& frames) {
    std::vector<ControllerFrame> out;
    out.reserve(frames.size());
    const std::array<Vec3, 2> tips = wandTips();
    std::size_t key = 0, secondKey = 0;
    for (const HandFrame& f : frames)
        out.push_back(wandsAt(script, tips, key, secondKey, f));
    return out;
}

}  // namespace handson
