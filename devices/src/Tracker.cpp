#include <handson/devices/Tracker.h>

#include <array>

namespace handson {

std::string_view trackerStateName(TrackerState s) {
    constexpr std::array<std::string_view, 7> names = {
        "stopped", "connecting", "searching", "streaming", "hands lost", "disconnected", "error"};
    return names[static_cast<std::size_t>(s)];
}

double TrackerBase::steadySeconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

TrackerBase::TrackerBase(double holdSeconds, Clock clock)
    : clock_(std::move(clock)), hold_(holdSeconds) {}

TrackerStatus TrackerBase::status() const {
    std::lock_guard<std::mutex> lock(mutex_);
    TrackerStatus s = status_;
    // frames may simply have stopped: the hands are lost once the hold is over
    if (s.state == TrackerState::Streaming && s.framesReceived > 0 &&
        !withinDropoutHold(clock_() - lastHandWall_, hold_.holdSeconds())) {
        s.state = TrackerState::HandsLost;
        s.confidence = 0.0;
    }
    if (clock_() - lastFrameWall_ > 1.0) s.frameRate = 0.0;
    if (!stale_.empty() && s.state == TrackerState::Streaming) {
        s.state = TrackerState::HandsLost;
        s.detail = stale_;
        s.confidence = 0.0;
    }
    return s;
}

std::vector<HandFrame> TrackerBase::takeFrames() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<HandFrame> out(std::make_move_iterator(queue_.begin()),
                               std::make_move_iterator(queue_.end()));
    queue_.clear();
    return out;
}

std::optional<double> TrackerBase::trackerTimeNowLocked() const {
    const std::optional<double> last = time_.last();
    // the last frame's time plus the wall time since it came
    if (!last) return std::nullopt;
    return *last + (clock_() - lastFrameWall_);
}

std::optional<HandFrame> TrackerBase::latest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::optional<double> now = trackerTimeNowLocked();
    if (!now) return std::nullopt;
    return hold_.at(*now);
}

bool TrackerBase::deliver(const HandFrame& input) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double wall = clock_();
    HandFrame frame = input;
    const TimeVerdict verdict = time_.check(frame.timestamp, wall);
    if (verdict != TimeVerdict::Accepted && verdict != TimeVerdict::AfterGap) {
        ++status_.messagesRejected;
        ++status_.rejectedByReason[verdict == TimeVerdict::OutOfOrder ? "out_of_order"
                                   : verdict == TimeVerdict::Jump     ? "timestamp_jump"
                                                                      : "non_finite_value"];
        return false;
    }
    if (verdict == TimeVerdict::AfterGap) ++status_.gaps;
    lastFrameWall_ = wall;
    hold_.apply(frame);
    queue_.push_back(frame);
    if (queue_.size() > kMaxQueuedFrames) {
        queue_.pop_front();
        ++status_.rejectedByReason["queue_overflow"];
    }
    ++status_.framesReceived;
    recentFrameTimes_.push_back(frame.timestamp);
    while (recentFrameTimes_.size() > 1 && frame.timestamp - recentFrameTimes_.front() > 1.0) {
        recentFrameTimes_.pop_front();
    }
    if (recentFrameTimes_.size() > 1) {
        const double span = recentFrameTimes_.back() - recentFrameTimes_.front();
        status_.frameRate = static_cast<double>(recentFrameTimes_.size() - 1) / span;
    }
    double confidence = 0.0;
    for (Side s : kSides) {
        if (frame.hand(s)) confidence += frame.hand(s)->confidence;
    }
    if (frame.handCount() > 0) {
        status_.confidence = confidence / frame.handCount();
        lastHandWall_ = wall;
        status_.state = TrackerState::Streaming;
        status_.detail.clear();
    } else if (!withinDropoutHold(wall - lastHandWall_, hold_.holdSeconds()) &&
               status_.state != TrackerState::Searching) {
        status_.state = TrackerState::HandsLost;
        status_.confidence = 0.0;
    }
    return true;
}

void TrackerBase::reject(const std::string& reason) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++status_.messagesRejected;
    ++status_.rejectedByReason[reason];
}

void TrackerBase::setState(TrackerState state, const std::string& detail) {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.state = state;
    status_.detail = detail;
    if (state == TrackerState::Stopped || state == TrackerState::Disconnected ||
        state == TrackerState::Error) {
        status_.frameRate = 0.0;
        status_.confidence = 0.0;
    }
}

void TrackerBase::setDevice(const std::string& device) {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.device = device;
}

void TrackerBase::countReconnect() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++status_.reconnects;
}

void TrackerBase::resetTimeline() {
    std::lock_guard<std::mutex> lock(mutex_);
    time_.reset();
    recentFrameTimes_.clear();
    hold_.reset();
}

void TrackerBase::setStale(const std::string& reason) {
    std::lock_guard<std::mutex> lock(mutex_);
    stale_ = reason;
}

void TrackerBase::expectTimeJump() {
    std::lock_guard<std::mutex> lock(mutex_);
    time_.expectJump();
}

double TrackerBase::lastFrameTime() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return time_.last().value_or(0.0);
}

double TrackerBase::trackerTimeNow() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return trackerTimeNowLocked().value_or(0.0);
}

}  // namespace handson
