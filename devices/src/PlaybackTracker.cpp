#include <handson/devices/PlaybackTracker.h>

#include <algorithm>
#include <cmath>

namespace handson {

PlaybackTracker::PlaybackTracker(std::vector<HandFrame> frames, RecordingHeader header, Clock clock)
    : TrackerBase(0.15, std::move(clock)), frames_(std::move(frames)), header_(std::move(header)) {
    if (!frames_.empty()) {
        start_ = frames_.front().timestamp;
        duration_ = frames_.back().timestamp - start_;
    }
}

std::unique_ptr<PlaybackTracker> PlaybackTracker::open(const std::string& path, Clock clock) {
    auto source = openRecording(path);
    RecordingHeader header;
    if (auto* own = dynamic_cast<HandsOnRecording*>(source.get())) header = own->header();
    if (header.source.empty()) header.source = "leap";
    header.device = source->description();
    long skipped = 0;
    std::vector<HandFrame> frames = readAllFrames(*source, &skipped);
    if (frames.empty()) throw RecordingError(path + ": no frame to play");
    return std::make_unique<PlaybackTracker>(std::move(frames), std::move(header),
                                             std::move(clock));
}

double PlaybackTracker::positionLocked() const {
    if (!playing_) return anchorPosition_;
    return anchorPosition_ + (now() - anchorWall_) * speed_;
}

void PlaybackTracker::start() {
    {
        std::lock_guard<std::mutex> lock(playMutex_);
        if (frames_.empty()) {
            setState(TrackerState::Error, "the recording has no frames");
            return;
        }
        if (!playing_) {
            anchorWall_ = now();
            playing_ = true;
        }
        setDevice(header_.device);
        setState(TrackerState::Streaming, "playing " + header_.device);
    }
    update();
}

void PlaybackTracker::stop() {
    std::lock_guard<std::mutex> lock(playMutex_);
    playing_ = false;
    anchorPosition_ = 0.0;
    next_ = 0;
    ++seeks_;
    resetTimeline();
    setState(TrackerState::Stopped);
}

void PlaybackTracker::pause() {
    std::lock_guard<std::mutex> lock(playMutex_);
    if (!playing_) return;
    anchorPosition_ = positionLocked();
    playing_ = false;
    setState(TrackerState::Searching, "paused");
}

void PlaybackTracker::resume() {
    start();
}

bool PlaybackTracker::paused() const {
    std::lock_guard<std::mutex> lock(playMutex_);
    return !playing_;
}

void PlaybackTracker::seek(double seconds) {
    std::lock_guard<std::mutex> lock(playMutex_);
    if (!std::isfinite(seconds)) return;
    seconds = std::clamp(seconds, 0.0, duration_);
    const double current = positionLocked();
    anchorPosition_ = seconds;
    anchorWall_ = now();
    // the first frame at or after the new position comes next
    next_ = static_cast<std::size_t>(
        std::lower_bound(frames_.begin(), frames_.end(), start_ + seconds,
                         [](const HandFrame& f, double t) { return f.timestamp < t; }) -
        frames_.begin());
    if (seconds < current) {
        ++seeks_;
        resetTimeline();
    } else {
        expectTimeJump();  // forward: the timeline goes on after a pause
    }
}

void PlaybackTracker::setSpeed(double speed) {
    std::lock_guard<std::mutex> lock(playMutex_);
    if (!(speed > 0.0) || !std::isfinite(speed)) return;
    anchorPosition_ = positionLocked();
    anchorWall_ = now();
    speed_ = speed;
}

void PlaybackTracker::setLoop(bool loop) {
    std::lock_guard<std::mutex> lock(playMutex_);
    loop_ = loop;
}

double PlaybackTracker::position() const {
    std::lock_guard<std::mutex> lock(playMutex_);
    return std::min(positionLocked(), duration_);
}

bool PlaybackTracker::finished() const {
    std::lock_guard<std::mutex> lock(playMutex_);
    return !loop_ && next_ >= frames_.size();
}

int PlaybackTracker::seekCount() const {
    std::lock_guard<std::mutex> lock(playMutex_);
    return seeks_;
}

void PlaybackTracker::update() {
    std::lock_guard<std::mutex> lock(playMutex_);
    if (!playing_ || frames_.empty()) return;
    double position = positionLocked();
    while (true) {
        while (next_ < frames_.size() && frames_[next_].timestamp - start_ <= position) {
            deliver(frames_[next_]);
            ++next_;
        }
        if (next_ < frames_.size() || !loop_ || duration_ <= 0.0) break;
        // loop: start again, the timeline restarts
        anchorPosition_ = position - duration_ - 1e-3;
        anchorWall_ = now();
        position = anchorPosition_;
        next_ = 0;
        ++seeks_;
        resetTimeline();
        if (position < 0.0) break;
    }
    if (next_ >= frames_.size() && !loop_) setState(TrackerState::HandsLost, "end of recording");
}

std::vector<HandFrame> PlaybackTracker::takeFrames() {
    update();
    return TrackerBase::takeFrames();
}

}  // namespace handson
