#pragma once
// The changing state of one part in the simulation, beyond its rigid body (which Bullet keeps):
// its grasp state and holders (PartStatus, what the task runner, the view and the records
// read), and what each pass of a substep remembers about it. Each group is written by one pass
// and read by the others; the constant side is PartModel.

#include <handson/core/Effectors.h>
#include <handson/core/GraspTest.h>
#include <handson/core/Skeleton.h>

#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace handson {

enum class GraspState {
    Free,      ///< nothing touches it
    Touched,   ///< in contact, not held
    Grasped,   ///< held by opposition (eq. 3), following the hand (eq. 4)
    Bound,     ///< held rigidly: the hand is fast (ours), or gesture / controller binding
    Released,  ///< just let go; back to Touched or Free once contact settles
};
std::string_view graspStateName(GraspState s);

/// Why a hold ended (the assisted grasp's rules; the bindings' own opening for gesture and
/// controller): what a replay reports for each loss.
enum class ReleaseReason {
    None,         ///< not let go yet
    Opened,       ///< the holder's grip opened (a pinch parted, a grab eased, a trigger let go)
    SkinLeft,     ///< the holders' skin left the part for releaseAfterSeconds
    NotEnclosed,  ///< no two digits enclose it any more, for releaseAfterSeconds
    TooWeak,      ///< the grip is too weak for its weight (and its moment), for a while
    HandGone,     ///< the holding hand was lost beyond the tracking hold
    PalmsParted,  ///< two hands holding it parted
    Fixed,        ///< it became static (locked into its target)
};
std::string_view releaseReasonName(ReleaseReason r);

inline bool isHeld(GraspState s) {
    return s == GraspState::Grasped || s == GraspState::Bound;
}

/// What the simulation tells about one part: its grasp state and who holds it. The one owner of
/// "held": the task runner, the view and the measures read it here.
struct PartStatus {
    GraspState state = GraspState::Free;
    std::array<bool, 2> heldBy{};  ///< hands (or controllers) holding it: left, right
    int contacts = 0;              ///< particle and bone contacts in the last substep
    /// The pair of contacts (summed per bone) that opposes best (eq. 3, method ours), in the
    /// last substep: what makes or keeps the grasp, for the overlays. Empty when none opposes.
    using Opposition = handson::Opposition;  ///< see GraspTest.h
    std::optional<Opposition> opposition;
    /// N; what the holding hands squeeze the part with (see HandSettings::maxGripForce), and
    /// the friction that gives against the part's weight (N): held firmly while friction
    /// exceeds the weight, lagging and sagging below it, dropped below weakGripShare of it
    double gripForce = 0.0;
    double weight = 0.0;
    /// why the last hold ended (None before any ended)
    ReleaseReason releaseReason = ReleaseReason::None;
};

/// Contacts of one hand bone on one part in a substep, weighted by depth (the contact pass
/// writes them, the grasp test and the measures read them).
struct BoneContactTotal {
    Vec3 point = Vec3::Zero();   ///< sum of depth * point
    Vec3 normal = Vec3::Zero();  ///< sum of depth * normal
    double weight = 0.0;         ///< sum of depths
};

/// The contact pass's totals for one part, cleared at the start of a substep that follows one
/// with contacts.
struct PartContacts {
    std::array<std::array<BoneContactTotal, kBoneCount>, 2> bones{};  ///< per side, per bone
    /// A held part's: per side, per bone, the particles that do not touch it but lie within
    /// HandSettings::keepGap of its surface (weight: how far inside that gap). A digit whose
    /// skin the part's shift in the carry lifted off it by a millimetre still encloses it.
    std::array<std::array<BoneContactTotal, kBoneCount>, 2> near{};
    std::array<int, 2> bySide{};   ///< contacts per side
    std::array<double, 2> grip{};  ///< N per side: contactStiffness x tracked skin depth
    std::array<Vec3, 2> handVelocity{
        Vec3::Zero(), Vec3::Zero()};  ///< m/s per side: the touching particles' mean velocity
    /// The grip's stored compression, per side (kept across substeps): each touching skin
    /// particle's depth in the part (by particle, ascending) and each bone's, as the hand held
    /// it; once that hand no longer holds it, the least depth since. A part a hand let go of is
    /// pushed by that hand's skin and bones only with depth beyond these: the fingers that open
    /// off it do not shove it (a 30 mm ring pinched and let go slid 8.8 mm). Cleared for a
    /// particle or bone that leaves the part, and for a hand away from it.
    std::array<std::vector<std::pair<int, double>>, 2> stored{};
    std::array<std::array<double, kBoneCount>, 2> storedBone{};
};

/// The interaction method's memory: when the grasp state last changed, when the part was last
/// touched and opposed (eq. 3).
struct GraspTiming {
    double stateSince = 0.0;
    double lastContact = -1e9;
    std::optional<double> oppositionSince;
    double lastOpposition = -1e9;
    bool opposing = false;
    std::array<bool, 2> opposingHands{};
    std::array<double, 2> lastHolderContact{-1e9, -1e9};  ///< s, per side
    std::optional<double> weakSince;                      ///< the grip has been too weak since (s)
    /// per side (GraspRule::TrackedContacts): two tracked digits of that hand lie within
    /// trackingGap of the part, closing on it: its skin pushes the part as it would a held one
    /// (heldContactScale), so tracking error does not nudge it away before the grasp
    std::array<bool, 2> enclosing{};
    /// per side: the grip a hand let go of the part with by opening as wide as it opens
    /// (Effectors::openedFully). That hand takes the part again only once it has closed from it
    /// by fullOpenMargin, or its skin has left the part: an open hand rising from a mug it let
    /// go of, its thumb outside the wall and a finger inside, took it again at once.
    std::array<std::optional<Grip>, 2> openedFully{};
};

/// No digit near: the gap of a digit that nothing of is within reach.
constexpr double kNoGap = 1e9;

/// A hold in progress: where each holder holds the part, set when the hold begins (Hold.h) and
/// adapted by the follow (Follow.h).
struct HoldOffsets {
    std::array<Pose, 2> offset{};  ///< part pose in the anchor's frame, per holding side
    /// per holding side: its grip as it took hold, then (ours) the firmest it has gripped with
    std::array<Grip, 2> gripAtGrasp{};
    std::array<Vec3, 2> slipReference{};
    std::optional<Pose> previousTarget;  ///< the follow's target at the previous substep
    /// bound until this substep: it moved rigidly with the hand, so it has no motion of its own
    /// to keep (the follow starts from the hand's, Follow.h)
    bool unbound = false;
    /// the thumb's and the index's tips in the palm frame at the previous substep, per side,
    /// while they pinch the part (for the rolling between them, Follow.h)
    std::array<std::optional<std::pair<Vec3, Vec3>>, 2> previousPads{};
    /// per side: whether its pinch is squeezed through the part now (PinchOnPart::through, as
    /// the grasp last saw it), and whether it was at any time of this hold
    std::array<bool, 2> squeezedNow{}, squeezed{};
    /// per side: let go by a pinch that had been squeezed through it, whose tips still straddle
    /// it: that hand's skin passes through the part until they are out of it (the fingers
    /// opening out of a part they went into do not shove it away)
    std::array<bool, 2> passThrough{};
    /// m, the palms' distance when two hands came to hold the part together
    std::optional<double> palmsApartAtGrasp;
    /// per holding side (GraspRule::TrackedContacts): m, the closest its second-closest tracked
    /// digit has been to the part in this hold (it opens openMargin beyond it)
    std::array<double, 2> closestGap{kNoGap, kNoGap};
    /// per holding side, per bone: the closest that bone has been to the part in this hold (m)
    std::array<std::array<double, kBoneCount>, 2> boneClosest{};
    /// per holding side: the palm's velocity (m/s) a substep ago and the acceleration (m/s^2)
    /// measured from it, over at least 40 ms (what the grip must carry besides the weight)
    std::array<Vec3, 2> holderVelocity{Vec3::Zero(), Vec3::Zero()};
    std::array<Vec3, 2> holderAcceleration{Vec3::Zero(), Vec3::Zero()};
    std::array<double, 2> holderVelocityTime{-1.0, -1.0};
    /// per holding side (GraspRule::TrackedContacts): the bones (bit b for bone b) that held
    /// it as the hold began; the hold's anchor is their mean point, turned with the palm
    /// (holdAnchor, Hold.h). 0: the effector's anchor (the palm, a wand)
    std::array<unsigned, 2> anchorBones{};
    /// per holding side (anchorBones set): each bone's base and end (palm: its centre twice)
    /// as the hold began, in the anchor's frame then; the anchor now is the rigid motion that
    /// best takes them to where they are now (holdAnchor, Hold.h)
    std::array<std::array<Vec3, 2 * kBoneCount>, 2> anchorPoints{};
    /// per holding side (GraspRule::TrackedContacts): still in the load phase
    /// (HandSettings::liftOnsetSpeed): the part stays where it stood, not carried, and the
    /// offset follows where the closing fingers hold it
    std::array<bool, 2> loading{};
    /// per holding side in the load phase: s since its offset was last taken (the rise of the
    /// part where that offset holds it, over this time, tells the lift's onset)
    std::array<double, 2> loadWindow{};
    /// where the part rests while every holder is in the load phase (world): the follow keeps
    /// it there (the closing fingers neither lift it nor push it away)
    std::optional<Pose> restingAt;
    /// m/s, the velocity a part let go left with (its holders' motion, Hold.h): while it is
    /// Released, the opening hand moves it no faster than this by more than maxTouchSlip
    Vec3 releaseVelocity = Vec3::Zero();
};

/// The measures' memory (Measures.h). `carried` is not "held": a part is carried while it moves
/// with a hand that grips it with two fingers, whether the method holds it or friction does
/// (the physics ablation); a carried part that leaves a hand still closed is a drop.
struct PartWatch {
    bool carried = false;
    double lastCarried = -1e9;
    int carrierSide = 0;
    Grip carrierGrip;           ///< the grip at its tightest while carrying
    double carriedSince = 0.0;  ///< s, when this carry began
    bool carriedHeld = false;   ///< the grasp held it at some time during this carry
    /// the part left a hand still closed at this time (s): a drop if it then falls
    std::optional<double> leftClosedHand;
    bool wasInContact = false;
    double contactEnded = -1e9;
    double handSpeedInContact = 0.0;
    bool flingCounted = false;
};

struct PartState {
    PartStatus status;
    PartContacts contacts;
    GraspTiming timing;
    HoldOffsets hold;
    PartWatch watch;
};

}  // namespace handson
