#pragma once
// Scripted hands: keyframes of palm pose and grip (or explicit finger angles) turned into a
// HandFrame stream, for tests, demonstrations and synthetic trainees. Between keys the hand
// eases in and out (smoothstep: the peak speed is 1.5 times the mean), the palm by position
// lerp and rotation slerp, the fingers by their angles.
// Task scripts (scenes/TaskScript.h) compile their object-relative actions (reach, grasp,
// carry, release) to these keys. In core, not devices: it is no tracker, and scenes use it.

#include <handson/core/HandPoser.h>

#include <optional>
#include <vector>

namespace handson {

class HandScript {
  public:
    explicit HandScript(Side side, HandDimensions dims = HandDimensions::defaultAdult());

    /// At `time` (s, increasing) the palm is at `palm` with the hand closed by `grip` and `pinch`.
    HandScript& key(double time, const Pose& palm, double grip, double pinch = 0.0);
    /// At `time` the hand has exactly `pose` (palm and every finger angle).
    HandScript& key(double time, const HandPose& pose);
    /// Keeps the last key's pose until `time`.
    HandScript& holdUntil(double time);
    /// The tracker loses the hand from `from` to `to` (s): no hand in those frames.
    HandScript& dropout(double from, double to);

    double duration() const;
    Side side() const { return side_; }
    const HandDimensions& dimensions() const { return dims_; }
    /// The pose at `time` (clamped to the script), or nothing during a dropout.
    std::optional<HandPose> poseAt(double time) const;
    std::optional<TrackedHand> handAt(double time) const;

  private:
    struct Key {
        double time;
        HandPose pose;
    };
    Side side_;
    HandDimensions dims_;
    std::vector<Key> keys_;
    std::vector<std::pair<double, double>> dropouts_;
};

/// Frames at `rate` Hz from 0 to the longest script's end, each script driving its side.
std::vector<HandFrame> scriptFrames(const std::vector<const HandScript*>& scripts, double rate);

/// How to pinch a part `width` across between thumb and index pads, squeezing by `squeeze` on
/// each side: the pinch amount, and where the grip centre and the thumb-to-index axis lie in
/// the palm frame (right- or left-hand coordinates as `side` says).
struct PinchGrip {
    double pinch = 0.0;
    Vec3 centre = Vec3::Zero();
    Vec3 axis = Vec3::UnitX();
    bool fits = true;  ///< false when the part is wider than the open pinch
};
PinchGrip pinchGripFor(const HandDimensions& dims, Side side, double width, double squeeze = 0.002);

/// At pinch `pinch`: the point `about` of the way from the tips' midpoint (0) to the index tip
/// (1) as the grip centre, and the thumb-to-index axis (palm frame).
PinchGrip pinchAt(const HandDimensions& dims, Side side, double pinch, double about = 0.0);

/// A pinch aimed at a point: the palm poses, from `openPinch` to `closedPinch` in `steps` equal
/// steps of the pinch, that keep the point `about` of the way from the tips' midpoint to the
/// index tip where it is when the pinch is closed under `closedPalm` (the palm keeps its turn
/// and only moves). A person closes a pinch on a small part this way;
/// about a fixed palm the tips sweep 12-16 mm along the fingers and push a 5 mm part, or a washer,
/// out of the pinch.
std::vector<Pose> aimedClosing(const HandDimensions& dims, Side side, const Pose& closedPalm,
                               double openPinch, double closedPinch, double about = 0.0,
                               int steps = 6);
/// Pinches across this much or less are aimed (aimedClosing); a wider one closes about the
/// palm, the way a hand closes on a part it can see it will not push away.
constexpr double kAimedPinchWidth = 0.025;

/// The palm pose that puts the grip centre at `target` with the thumb-to-index axis along
/// `axis` (world) and the palm facing `palmFacing` (world) as nearly as it can.
Pose palmForGrip(const PinchGrip& grip, const Vec3& target, const Vec3& axis,
                 const Vec3& palmFacing = -Vec3::UnitY());

/// A power grasp of a bar: the palm on it facing down, the bar across the hand below the
/// knuckles, the fingers wrapped round it and pressed `squeeze` into it, the thumb coming from
/// out flat in the palm's plane to where it presses on the bar (a relaxed thumb hangs 5 cm below
/// the palm, under the bar, and would sweep it up through the palm as the hand opens).
struct PowerGrip {
    Pose palm;                ///< world: closed on the bar
    double grip = 0.0;        ///< closed (0 open .. 1 fist)
    double thumbShare = 1.0;  ///< closed, how far the thumb comes from out flat (0) to the grip's
    bool fits = true;         ///< false when no finger reaches round a bar that thick
    Vec3 barInPalm = Vec3::Zero();  ///< a point on the bar's axis, in the palm frame
    double radius = 0.0;            ///< the bar's (m)
};
/// The power grasp of the bar `diameter` across whose axis runs along `barAxis` (world) through
/// `centre` (world).
PowerGrip powerGripFor(const HandDimensions& dims, Side side, const Vec3& centre,
                       const Vec3& barAxis, double diameter, double squeeze = 0.002);
/// The palm of a lateral (key) pinch (HandPose::lateral) closed on a part `width` thick at
/// `centre` (world): the palm's x along `across` (world, from the index's side to the thumb:
/// across the part's faces), the part running off from the hand along `into` (world, level
/// with its faces), where the thumb's pad meets the index's middle phalanx at `centre`.
Pose lateralPalm(const HandDimensions& dims, Side side, const Vec3& centre, const Vec3& across,
                 const Vec3& into, double width);
/// The power grasp `g` closed to a fist (gesture binding's grab): the grip 1, the thumb as far
/// as it then comes onto the bar.
PowerGrip closedToFist(const HandDimensions& dims, Side side, PowerGrip g, double squeeze = 0.002);
/// The hand of a power grasp closed by `grip`, its thumb `thumbShare` of the way from out flat
/// in the palm's plane to where `grip` takes it (0: out flat, as a hand open over a bar).
HandPose powerPose(const Pose& palm, double grip, double thumbShare);

}  // namespace handson
