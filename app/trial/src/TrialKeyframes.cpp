#include <handson/trial/TrialKeyframes.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace handson {

TrialKeyframes::TrialKeyframes(std::shared_ptr<const TrialInput> input, MakeRun makeRun)
    : input_(std::move(input)), makeRun_(std::move(makeRun)) {
    if (!input_ || input_->stream)
        throw std::invalid_argument("keyframes need an input with its frames in memory");
    double latest = -std::numeric_limits<double>::infinity();
    latest_.reserve(input_->frames.size());
    for (const HandFrame& f : input_->frames) {
        // (a NaN time is later than any: playFrames stops before it)
        latest = std::isnan(f.timestamp) ? std::numeric_limits<double>::infinity()
                                         : std::max(latest, f.timestamp);
        latest_.push_back(latest);
    }
}

void TrialKeyframes::build(const std::function<bool()>& stop) {
    std::unique_ptr<TrialRun> run = makeRun_();
    FrameCursor cursor(*input_);
    const auto keep = [&] {
        auto copy = std::make_shared<const TrialRun>(*run);
        std::lock_guard<std::mutex> lock(mutex_);
        keyframes_.push_back({cursor.index(), std::move(copy)});
    };
    keep();  // the run as it begins (a fresh run is at a keyframe)
    HandFrame frame;
    ControllerFrame wands;
    while (!run->finished() && cursor.nextTime()) {
        if (stop && stop()) return;
        cursor.take(frame, wands);
        run->push(frame, wands);
        if (run->atKeyframe()) keep();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    complete_ = true;
}

bool TrialKeyframes::complete() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return complete_;
}

std::size_t TrialKeyframes::size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return keyframes_.size();
}

double TrialKeyframes::builtUntil() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (keyframes_.empty() || keyframes_.back().next == 0) return 0.0;
    return input_->frames[keyframes_.back().next - 1].timestamp;
}

bool TrialKeyframes::onTheWay(std::size_t next, double seconds) const {
    return next == 0 || (next <= latest_.size() && latest_[next - 1] <= seconds);
}

TrialKeyframes::Position TrialKeyframes::seek(double seconds, Position from,
                                              const std::function<bool()>& stop) {
    std::shared_ptr<const TrialRun> start;
    std::size_t startNext = 0;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        for (auto k = keyframes_.rbegin(); k != keyframes_.rend(); ++k) {
            if (!onTheWay(k->next, seconds)) continue;
            start = k->run;
            startNext = k->next;
            break;
        }
    }
    Position at;
    if (from.run && onTheWay(from.next, seconds) && (!start || from.next >= startNext)) {
        at = std::move(from);
    } else if (start) {
        at.run = std::make_unique<TrialRun>(*start);
        at.next = startNext;
    } else {
        at.run = makeRun_();
    }
    FrameCursor cursor(*input_, at.next);
    playFrames(*at.run, cursor, seconds, stop);
    at.next = cursor.index();
    return at;
}

}  // namespace handson
