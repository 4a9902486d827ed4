#include <handson/core/HandPoser.h>
#include <handson/devices/DesktopHand.h>

#include <algorithm>
#include <cmath>

namespace handson {

const std::vector<DesktopBinding>& desktopHandBindings() {
    static const std::vector<DesktopBinding> bindings = {
        {DesktopKey::Left, "mouse, A or Left arrow", "move left"},
        {DesktopKey::Right, "mouse, D or Right arrow", "move right"},
        {DesktopKey::Up, "mouse, W or Up arrow", "move up"},
        {DesktopKey::Down, "mouse, S or Down arrow", "move down"},
        {DesktopKey::Farther, "wheel forward or Page Up", "move away from you"},
        {DesktopKey::Closer, "wheel back or Page Down", "move toward you"},
        {DesktopKey::YawLeft, "Q", "turn left"},
        {DesktopKey::YawRight, "E", "turn right"},
        {DesktopKey::PitchUp, "R", "tilt the fingers up"},
        {DesktopKey::PitchDown, "F", "tilt the fingers down"},
        {DesktopKey::RollLeft, "Z", "roll the wrist left"},
        {DesktopKey::RollRight, "C", "roll the wrist right"},
        {DesktopKey::Grip, "hold Space or the left button", "close the hand (release: open)"},
        {DesktopKey::Pinch, "hold Shift or the right button", "pinch thumb and index"},
        {DesktopKey::LockGrip, "G", "keep the hand closed / open it again"},
        {DesktopKey::SwitchHand, "H", "switch between right and left hand"},
        {DesktopKey::Reset, "Backspace", "back to the start pose"},
    };
    return bindings;
}

DesktopHand::DesktopHand(DesktopHandSettings settings)
    : settings_(std::move(settings)), side_(settings_.side), position_(settings_.startPosition) {}

void DesktopHand::reset() {
    position_ = settings_.startPosition;
    if (side_ == Side::Left) position_.x() = -position_.x();
    yawDeg_ = pitchDeg_ = rollDeg_ = 0.0;
    grip_ = pinch_ = 0.0;
    gripLocked_ = false;
}

void DesktopHand::setKey(DesktopKey key, bool down) {
    const auto i = static_cast<std::size_t>(key);
    const bool wasDown = keys_[i];
    keys_[i] = down;
    if (!down || wasDown) return;
    switch (key) {
        case DesktopKey::LockGrip:
            gripLocked_ = !gripLocked_;
            break;
        case DesktopKey::SwitchHand:
            side_ = side_ == Side::Right ? Side::Left : Side::Right;
            position_.x() = -position_.x();
            break;
        case DesktopKey::Reset:
            reset();
            break;
        default:
            break;
    }
}

void DesktopHand::mouseMove(double dxPixels, double dyPixels) {
    if (!std::isfinite(dxPixels) || !std::isfinite(dyPixels)) return;
    position_.x() += dxPixels * settings_.metresPerPixel;
    position_.y() += dyPixels * settings_.metresPerPixel;
    clampPosition();
}

void DesktopHand::wheel(double steps) {
    if (!std::isfinite(steps)) return;
    position_.z() -= steps * settings_.metresPerWheelStep;
    clampPosition();
}

void DesktopHand::advance(double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) return;
    dt = std::min(dt, 0.25);  // a stalled GUI does not make the hand leap
    auto axis = [&](DesktopKey plus, DesktopKey minus) {
        return (held(plus) ? 1.0 : 0.0) - (held(minus) ? 1.0 : 0.0);
    };
    const Vec3 move(axis(DesktopKey::Right, DesktopKey::Left),
                    axis(DesktopKey::Up, DesktopKey::Down),
                    axis(DesktopKey::Closer, DesktopKey::Farther));
    position_ += settings_.speed * dt * move;
    clampPosition();
    const double turn = settings_.turnRate * dt;
    yawDeg_ += turn * axis(DesktopKey::YawLeft, DesktopKey::YawRight);
    pitchDeg_ = std::clamp(pitchDeg_ + turn * axis(DesktopKey::PitchUp, DesktopKey::PitchDown),
                           -80.0, 80.0);
    rollDeg_ = std::clamp(rollDeg_ + turn * axis(DesktopKey::RollRight, DesktopKey::RollLeft),
                          -180.0, 180.0);
    const double g = settings_.gripRate * dt;
    grip_ = std::clamp(grip_ + ((held(DesktopKey::Grip) || gripLocked_) ? g : -g), 0.0, 1.0);
    pinch_ = std::clamp(pinch_ + (held(DesktopKey::Pinch) ? g : -g), 0.0, 1.0);
}

void DesktopHand::clampPosition() {
    position_ = position_.cwiseMax(settings_.boundsMin).cwiseMin(settings_.boundsMax);
}

TrackedHand DesktopHand::hand() const {
    // palm down over the bench, fingers away from the user (-z); then yaw about the vertical,
    // pitch about the palm's x, roll about the forearm (the palm's z)
    Mat3 down;
    down.col(2) = -Vec3::UnitZ();
    down.col(1) = Vec3::UnitY();
    down.col(0) = down.col(1).cross(down.col(2));
    const double mirror = side_ == Side::Left ? -1.0 : 1.0;
    const Quat yaw(Eigen::AngleAxisd(degToRad(yawDeg_), Vec3::UnitY()));
    const Quat pitch(Eigen::AngleAxisd(mirror * degToRad(pitchDeg_), Vec3::UnitX()));
    const Quat roll(Eigen::AngleAxisd(mirror * degToRad(rollDeg_), Vec3::UnitZ()));
    Pose palm;
    palm.position = position_;
    palm.rotation = (yaw * Quat(down) * pitch * roll).normalized();
    TrackedHand h = poseHand(settings_.dimensions, side_, HandPose::fromGrip(palm, grip_, pinch_));
    h.trackerId = side_ == Side::Left ? 1 : 2;
    h.confidence = 1.0;
    return h;
}

HandFrame DesktopHand::frame(double timestamp) const {
    HandFrame f;
    f.timestamp = timestamp;
    f.hand(side_) = hand();
    return f;
}

DesktopHandTracker::DesktopHandTracker(DesktopHandSettings settings, double rate, Clock clock)
    : TrackerBase(0.15, std::move(clock)), hand_(std::move(settings)), rate_(rate) {}

void DesktopHandTracker::start() {
    std::lock_guard<std::mutex> lock(handMutex_);
    if (running_) return;
    running_ = true;
    startWall_ = now() - lastFrame_;  // a restart continues the timeline
    setDevice("mouse and keyboard");
    setState(TrackerState::Streaming);
}

void DesktopHandTracker::stop() {
    std::lock_guard<std::mutex> lock(handMutex_);
    running_ = false;
    setState(TrackerState::Stopped);
}

RecordingHeader DesktopHandTracker::recordingHeader() const {
    RecordingHeader h;
    h.source = "desktop";
    h.device = "desktop hand (mouse and keyboard)";
    h.frameRate = rate_;
    h.mount = "world";
    return h;
}

void DesktopHandTracker::setKey(DesktopKey key, bool down) {
    std::lock_guard<std::mutex> lock(handMutex_);
    hand_.setKey(key, down);
}

void DesktopHandTracker::mouseMove(double dxPixels, double dyPixels) {
    std::lock_guard<std::mutex> lock(handMutex_);
    hand_.mouseMove(dxPixels, dyPixels);
}

void DesktopHandTracker::wheel(double steps) {
    std::lock_guard<std::mutex> lock(handMutex_);
    hand_.wheel(steps);
}

void DesktopHandTracker::update() {
    std::lock_guard<std::mutex> lock(handMutex_);
    if (!running_) return;
    const double t = now() - startWall_;
    const double period = 1.0 / rate_;
    // one frame per period that has passed (a late timer catches up, at most a quarter second)
    double next = lastFrame_ + period;
    if (t - next > 0.25) next = t - 0.25;
    while (next <= t) {
        hand_.advance(next - lastFrame_);
        deliver(hand_.frame(next));
        lastFrame_ = next;
        next += period;
    }
}

std::vector<HandFrame> DesktopHandTracker::takeFrames() {
    update();
    return TrackerBase::takeFrames();
}

}  // namespace handson
