#pragma once
// The desktop hand: a virtual hand driven by mouse and keyboard, so that a trainer without a
// tracker can author tasks and try every scene. Toolkit-free: the GUI maps its key and mouse
// events onto DesktopKey, mouseMove() and wheel(); the bindings it shows come from
// desktopHandBindings().
//
// Motion: the mouse (or the arrow keys) moves the hand in the screen plane, the wheel (or
// PageUp/PageDown) in depth; Q/E turn it about the vertical, R/F tilt it, Z/C roll the wrist;
// holding Space (or the left button) closes the grip, Shift (or the right button) pinches;
// G locks the grip closed; H switches between the right and the left hand; Backspace resets.

#include <handson/core/HandDimensions.h>
#include <handson/devices/Tracker.h>

#include <array>
#include <mutex>
#include <string>
#include <vector>

namespace handson {

enum class DesktopKey {
    Left,
    Right,
    Up,
    Down,
    Closer,   ///< toward the user (+z)
    Farther,  ///< away from the user (-z)
    YawLeft,
    YawRight,
    PitchUp,
    PitchDown,
    RollLeft,
    RollRight,
    Grip,        ///< held: the grip closes; released: it opens
    Pinch,       ///< held: thumb and index close
    LockGrip,    ///< pressed: the grip stays closed until pressed again
    SwitchHand,  ///< pressed: right <-> left
    Reset,       ///< pressed: back to the start pose, open hand
};
constexpr int kDesktopKeyCount = 17;

struct DesktopBinding {
    DesktopKey key;
    std::string keys;    ///< what to press, for the help text, e.g. "A or Left arrow"
    std::string action;  ///< what it does
};
/// Every binding, in the order the GUI lists them.
const std::vector<DesktopBinding>& desktopHandBindings();

struct DesktopHandSettings {
    Side side = Side::Right;
    Vec3 startPosition{0.0, 0.15, 0.05};  ///< m, world: above the bench, in front of the user
    double speed = 0.25;                  ///< m/s while a move key is held
    double turnRate = 90.0;               ///< deg/s while a turn key is held
    double gripRate = 2.5;                ///< grip (0..1) per second while closing or opening
    double metresPerPixel = 0.0006;       ///< mouse motion to hand motion
    double metresPerWheelStep = 0.01;     ///< one wheel notch in depth
    Vec3 boundsMin{-0.6, 0.0, -0.6};      ///< m, where the hand may go
    Vec3 boundsMax{0.6, 0.7, 0.5};
    HandDimensions dimensions = HandDimensions::defaultAdult();
};

class DesktopHand {
  public:
    explicit DesktopHand(DesktopHandSettings settings = {});

    /// A key went down (`down`) or up. Pressed-once keys act on the way down.
    void setKey(DesktopKey key, bool down);
    /// Mouse motion in pixels, right and up positive: moves the hand in the screen plane.
    void mouseMove(double dxPixels, double dyPixels);
    /// Wheel notches, away from the user positive: moves the hand in depth.
    void wheel(double steps);
    /// Integrates held keys over `dt` seconds.
    void advance(double dt);

    /// The hand now, as a tracker would give it.
    TrackedHand hand() const;
    HandFrame frame(double timestamp) const;

    Side side() const { return side_; }
    const Vec3& position() const { return position_; }
    double grip() const { return grip_; }
    double pinch() const { return pinch_; }
    double yawDeg() const { return yawDeg_; }
    double pitchDeg() const { return pitchDeg_; }
    double rollDeg() const { return rollDeg_; }
    void reset();

  private:
    bool held(DesktopKey k) const { return keys_[static_cast<std::size_t>(k)]; }
    void clampPosition();
    DesktopHandSettings settings_;
    std::array<bool, kDesktopKeyCount> keys_{};
    Side side_;
    Vec3 position_;
    double yawDeg_ = 0.0, pitchDeg_ = 0.0, rollDeg_ = 0.0;
    double grip_ = 0.0, pinch_ = 0.0;
    bool gripLocked_ = false;
};

/// The desktop hand as a Tracker. The GUI forwards input and calls update() from its timer;
/// each update() that finds at least 1/rate seconds passed delivers one frame.
class DesktopHandTracker : public TrackerBase {
  public:
    explicit DesktopHandTracker(DesktopHandSettings settings = {}, double rate = 60.0,
                                Clock clock = TrackerBase::steadySeconds);
    std::string kind() const override { return "desktop"; }
    void start() override;
    void stop() override;
    RecordingHeader recordingHeader() const override;
    std::vector<HandFrame> takeFrames() override;

    void setKey(DesktopKey key, bool down);
    void mouseMove(double dxPixels, double dyPixels);
    void wheel(double steps);
    /// Advances the hand to now and delivers the frames due.
    void update();

  private:
    std::mutex handMutex_;
    DesktopHand hand_;
    double rate_;
    bool running_ = false;
    double startWall_ = 0.0;
    double lastFrame_ = 0.0;  ///< tracker time of the last delivered frame
};

}  // namespace handson
