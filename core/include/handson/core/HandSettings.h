#pragma once
// Every tunable of the virtual hand, with the paper's defaults (DESIGN.md §1) and where each
// comes from. One struct, passed by const reference; nothing here changes while simulating.

#include <handson/core/DropoutHold.h>
#include <handson/core/TimestampGuard.h>

#include <limits>
#include <string>
#include <string_view>

namespace handson {

/// How a skin particle is pulled toward its skin vertex (eq. 2).
enum class ParticleUpdate {
    /// eq. 2 with a velocity damping c = 1 - (1 - sqrt(beta))^2 that makes the step critically
    /// damped: a displaced particle returns to its vertex without overshoot.
    CriticallyDamped,
    /// eq. 2 exactly as printed: an undamped spring (step determinant 1), kept to show why it
    /// is not used: a displaced particle oscillates forever.
    PaperLiteral,
};

/// How the hand takes hold of parts (paper §4.3): the same scenes and tasks run with each.
enum class InteractionMethod {
    Ours,        ///< particle skin plus the assisted grasp (eq. 3, 4)
    Physics,     ///< particle skin only: the ablation, parts held by friction alone
    Gesture,     ///< Leap Interaction Engine style: a grab gesture near a part binds it rigidly
    Controller,  ///< HTC Vive wand style: trigger binds the nearest part, or one hit by a ray
};

std::string_view methodName(InteractionMethod m);
/// "ours", "physics", "gesture", "controller"; throws std::invalid_argument otherwise.
InteractionMethod methodFromName(const std::string& name);

/// How the assisted grasp (method ours) decides that a part is held and let go.
enum class GraspRule {
    /// From the tracked hand's geometry against the part (docs/real-grasps.md): a digit counts
    /// while its tracked bones lie within trackingGap of the surface (real tracking puts the
    /// fingers 5-10 mm off or inside a held object); eq. 3 on those digits begins a grasp; the
    /// part stays held while two of them still enclose it and the grip a hand can exert
    /// carries its weight and the carry's acceleration with friction; a holder lets go when its
    /// fingers open away from the part (openMargin farther than the closest they held it).
    TrackedContacts,
    /// The last round's rule, kept as an ablation: eq. 3 on the skin particles' contacts, the
    /// grip read from the tracked squeeze, let go when the thumb-index distance opens by
    /// openAperture (or the grab eases by openGrab).
    SkinAperture,
};
std::string_view graspRuleName(GraspRule r);

/// How gesture binding decides that a hand grabs a part (GestureBinding.h).
enum class GestureRule {
    /// the Leap Interaction Engine's heuristic grab classifier (fingertip probes, curl band,
    /// stickiness, cool-down; Ultraleap's GrabClassifierHeuristics, classifier* below)
    GrabClassifier,
    /// HandsOn's earlier stand-in: grab or pinch strength above gestureGrab
    Strength,
};
std::string_view gestureRuleName(GestureRule r);
/// "grab-classifier", "strength"; throws std::invalid_argument otherwise.
GestureRule gestureRuleFromName(const std::string& name);
/// "tracked-contacts", "skin-aperture"; throws std::invalid_argument otherwise.
GraspRule graspRuleFromName(const std::string& name);

struct HandSettings {
    // --- skin A (eq. 1) ---
    int skinVertexCount = 2161;      ///< vertices of the generated skin (paper: 2,161); >= 1,500
    int maxInfluencesPerVertex = 4;  ///< bones blended per skin vertex (linear blend skinning)

    // --- skin particles (eq. 2, eq. 5) ---
    int particleCount = 1088;       ///< particles on palm side, pads and tips (paper: 1,088)
    double particleRadius = 0.004;  ///< m; contact radius of one particle ("a few mm")
    ParticleUpdate particleUpdate = ParticleUpdate::CriticallyDamped;  ///< see ParticleUpdate
    double stiffnessGain = 10.0;  ///< eq. 5: beta = 1 / (1 + exp(-gain * v_h^2)), v_h in m/s

    // --- simulation stepping ---
    double substep = 1.0 / 240.0;  ///< s; fixed substep (stacks hold at 1/240 s, not at 1/90 s)
    /// s; a hand that vanishes for up to this keeps its last pose (no drop of a held part)
    double handLostHoldSeconds = kDropoutHoldSeconds;

    // --- tracker frame validation ---
    double minBoneLength = 0.004;  ///< m; shorter phalanges are tracking garbage
    double maxBoneLength = 0.12;   ///< m; longer phalanges are tracking garbage
    double maxPalmSpeed = 8.0;     ///< m/s; a palm moving faster between frames has jumped
    double palmJumpSlack = 0.03;   ///< m; allowance added to maxPalmSpeed * dt
    /// s; after this long without an accepted frame a hand is re-acquired wherever it is
    double reacquireAfterSeconds = 0.25;
    /// m; no joint of a tracked hand lies farther than this from the scene's origin (the first
    /// frame included): beyond it a position is tracking garbage
    double maxHandDistance = 20.0;
    /// timestamps: jumps, pauses, clocks out of range (see TimestampGuard); maxFrameGap is also
    /// the longest span the hand simulator walks in substeps (a longer one restarts the hands)
    TimestampSettings timing;

    // --- contacts: particles and bones against parts ---
    InteractionMethod method = InteractionMethod::Ours;  ///< see InteractionMethod
    double sampleSpacing = 0.002;     ///< m; part surface sample spacing (<= particle radius)
    double contactStiffness = 600.0;  ///< N/m per particle contact, before the bound below
    /// rad/s; the stiffest a part's contacts may be in total: k_total <= m w^2, w dt ~ 0.5,
    /// so penalty forces never make the step unstable however many particles touch
    double maxContactFrequency = 110.0;
    double maxContactForce = 2.0;   ///< N per particle contact
    double maxHandForce = 40.0;     ///< N; all of one hand's contacts on one part together
    double contactDamping = 0.5;    ///< damping ratio of the normal contact spring
    double skinFriction = 0.9;      ///< Coulomb coefficient of skin on parts (|Ft| <= mu |Fn|)
    double boneStiffness = 2000.0;  ///< N/m of a bone capsule pushing a part
    double maxBoneForce = 6.0;      ///< N per bone and part: bounded, never an infinite push

    // --- assisted grasp (eq. 3, eq. 4) ---
    /// see GraspRule. The product's default is still the skin-aperture rule: the tracked rule
    /// is what `grasp-replay` plays real grasps with, not yet validated on the grasp matrix,
    /// the built-in tasks and their pinned trials (docs/real-grasps.md)
    GraspRule graspRule = GraspRule::SkinAperture;
    /// The tracked rule: besides eq. 3's pairs, the tracked bones within reach carry a part
    /// together when pad forces on them can balance its weight in force and moment
    /// (ContactWrench.h): fingers hooked through a handle, inside a bowl, a wrap with the digits
    /// staggered along a handle. It begins a grasp, keeps a part enclosed, and keeps a hand that
    /// opened holding while its bones still balance the part in the air. false: pairs only
    /// (the ablation `--no-force-balance`)
    bool forceBalance = true;
    /// m/s: the tracked rule's load phase. A part grasped where it stands (on the bench, on
    /// another part) is not lifted by the grasp: the fingers close and settle on it and it stays
    /// where it stood, until the hand lifts it: where the hold's offset of one tracked frame
    /// before would put it rises faster than this. The carry starts from where the fingers
    /// ended up (a hold taken as the pads first touched carried the part 1-3 cm off where the
    /// person's hand had it). 0: the hold carries from the moment of the grasp (the ablation
    /// `--no-load-phase`)
    double liftOnsetSpeed = 0.01;
    /// m: the tracked rule: a bone capsule pushes a part no hand holds only with its depth
    /// beyond this. Real tracking puts fingers 5-10 mm inside the object they approach (DexYCB's
    /// fitted hands), and a tracked bone shoved a jug 14 mm away in one frame before the fingers
    /// closed on it. The skin's particles still push (they stop at the surface)
    double trackedBoneSlack = 0.005;
    /// m: the tracked rule: a finger bone of a hand that holds a part, tracked deeper than this
    /// inside it, is turned out about its start joint to this depth in the skeleton that
    /// touches, is skinned and is drawn (FingerStop.h; HandState::contactPose): 0, the fingers
    /// stop at the surface (DexYCB's fitted fingers lie a median 10.5 mm inside a held object
    /// at the 90th percentile). The grasp is still decided from where the tracker puts the
    /// fingers. Negative: the fingers touch where the tracker puts them (the ablation
    /// `--no-finger-stop`)
    double heldFingerDepth = 0.0;
    /// A part a hand let go of is pushed by that hand's skin and bones only with the depth beyond
    /// what they held it with (PartContacts::stored): the fingers that open off it do not shove
    /// it. false: every particle and bone in it pushes with its whole depth, as eq. 2's skin
    /// does (the ablation)
    bool storedCompression = true;
    /// m: a tracked digit this close to a part's surface (or inside it) touches it for the grasp:
    /// DexYCB's fitted fingertips sit a median 6-7 mm off a held object's surface (p90 14 mm)
    double trackingGap = 0.01;
    /// m: a holder opens when its second-closest digit lies this much farther from the part
    /// than the closest it has held it with (a pinch opening 15 mm moves each tip 7.5 mm)
    double openMargin = 0.006;
    /// N: the most a hand squeezes with, by the digits on the part: two (a tip pinch), three or
    /// more (a palmar pinch), the palm with fingers (a power grip). Mathiowetz et al. 1985
    /// (Arch Phys Med Rehabil 66:69), adult norms, women's means rounded down: tip pinch
    /// 4.5-5 kg, palmar pinch 6.5-7 kg, grip 25-30 kg
    double pinchCapacity = 45.0;
    double palmarCapacity = 65.0;
    double powerCapacity = 250.0;
    /// the grip a holder applies over the least that carries the part by friction: people
    /// grip 10-40 % above the slip force (Westling and Johansson 1984, Exp Brain Res 53:277)
    double gripSafety = 1.4;
    double graspAngleDeg = 35.0;  ///< eq. 3 phi: opposition within this friction-cone angle
    double keepAngleDeg = 45.0;   ///< once grasped, opposition holds up to this angle
    /// A hook (a handle carried in curled fingers, the thumb apart): two or more fingers touch
    /// the part from below (contact normals within hookAngleDeg of the gravity direction), one
    /// touches it beyond its centre from the palm facing away from the palm (they wrap round
    /// it), and the hand's grab strength is at least hookGrab. The part's weight rests on the
    /// fingers, so no friction is asked of the grip; it is let go when the grab eases (openGrab)
    /// or the fingers leave it.
    double hookAngleDeg = 45.0;
    double hookGrab = 0.3;
    /// m: once grasped, a digit whose skin lies within this of the part's surface still
    /// encloses it (the hysteresis of the angle's, for the gap)
    double keepGap = 0.002;
    /// m; two pads oppose across a thin part when their contact patches overlap within this
    /// (see graspTest(): a soft-finger contact, not eq. 3's points)
    double graspPatchRadius = 0.01;
    /// m: a pad whose contacts' mean point lies this near an edge of the part (a surface
    /// normal within it turned more than 45 degrees from the pad's) wraps round that edge and
    /// may press on the face across it (BoneContactSum::edgeNormal): a fingertip pad on a
    /// 0.8 mm shim's top at its rim pushes on the rim. Fingertip pulp deforms 2-3 mm under a
    /// pinch's force (Serina et al. 1997, J Biomech 30:1035); 0: eq. 3 on the mean normals
    /// alone (the ablation `ours+no-pad-wrap`)
    double padWrap = 0.0025;
    /// share of the skin's contact forces that still acts on a grasped part: enough for the
    /// fingers to roll and turn it, not so much that the squeeze shoves it out of the grip
    double heldContactScale = 0.3;
    double graspOnSeconds = 0.02;       ///< opposition must hold this long before a part is grasped
    double releaseAfterSeconds = 0.12;  ///< opposition lost this long releases the part
    double openAperture = 0.015;  ///< m; the thumb and index tips parting this much opens the grip
    double openGrab = 0.25;       ///< grab strength falling this much opens the grip
    /// m: a pinch that opened at least this much and is as wide as the hand opens has opened
    /// too (Effectors::openedFully), however little it had left: a mug pinched across its body
    /// was carried on by the open hand. Skin rule only; 0: the aperture and grab alone
    double fullOpenMargin = 0.005;
    double followGain = 0.5;       ///< eq. 4 alpha: share of the pose error closed each substep
    double offsetAdaptRate = 1.0;  ///< 1/s; how fast the grasp offset follows finger rolling
    double maxOffsetTurnRate =
        1.0;  ///< rad/s; the fastest the grasp offset may turn (fingers turning a part)
    /// m/s; the most eq. 4 corrects a held part's velocity by, grasped or bound (in free space
    /// a bound part moves with its target and never needs it)
    double maxFollowCorrection = 0.5;
    double bindSpeed = 1.0;  ///< m/s; gamma: above it a grasped part binds rigidly
    /// m/s; no new grasp begins while a hand touching the part moves faster than this (the
    /// choice of Masurovsky et al., MTI 2020, against accidental grasps; an ablation: by
    /// default none is blocked)
    double blockGraspSpeed = std::numeric_limits<double>::infinity();
    double unbindSpeed = 0.7;           ///< m/s; below it a bound part is grasped again
    double touchReleaseSeconds = 0.05;  ///< no contact this long: a touched part is free again
    /// N; the most one hand squeezes a part with (a strong power grip); the grip force of a
    /// hand is the sum over its touching particles of contactStiffness times how deep its
    /// tracked skin lies inside the part (the squeeze the user's fingers make)
    double maxGripForce = 200.0;
    /// a held part is dropped when the friction its grip gives (skinFriction x grip force)
    /// stays below this share of its weight for releaseAfterSeconds: the grip is clearly too
    /// weak for it; a grasp does not begin below it either
    double weakGripShare = 0.5;
    /// m/s; how much faster than the hand touching it a touched, unheld part may move:
    /// closing fingers never fling a light part
    double maxTouchSlip = 0.25;

    // --- the comparison methods ---
    /// gesture: the rule; the product's default is still Strength until the built-in trials
    /// are rerun with the classifier (docs/real-grasps.md)
    GestureRule gestureRule = GestureRule::Strength;
    // the Leap Interaction Engine's grab classifier: its ClassifierParameters' defaults
    // (Ultraleap, Interaction Engine, GrabClassifierHeuristics.cs)
    double classifierFingerRadius = 0.01;     ///< m, a fingertip probe's radius
    double classifierThumbRadius = 0.015;     ///< m, the thumb tip's
    double classifierMaxCurl = 0.65;          ///< a finger straighter than this grabs nothing
    double classifierMinCurl = -0.1;          ///< nor one curled past this
    double classifierFingerStickiness = 0.0;  ///< curl hysteresis once inside
    double classifierThumbStickiness = 0.05;
    double classifierCooldown = 0.2;  ///< s after a release with no grab of that part
    /// curl change per 20 ms below which a probe may go in (closing, not opening), and while
    /// grabbed
    double classifierMaxCurlVelocity = 0.0;
    double classifierGrabbedMaxCurlVelocity = -0.05;
    double classifierHandReach = 0.1;  ///< m, the part within this of the palm
    double gestureGrab = 0.8;          ///< gesture: grab or pinch strength that binds
    double gestureRelease = 0.5;       ///< gesture: below this the hand has opened
    double gestureReach = 0.04;        ///< m; gesture: part surface within this of the grip point
    double controllerReach = 0.06;     ///< m; controller: part surface within this of the wand tip
    double controllerRayLength = 3.0;  ///< m; controller: the ray that grabs at a distance
    double triggerPress = 0.6;         ///< controller: trigger value that grabs
    double triggerRelease = 0.3;       ///< controller: trigger value that releases

    // --- measures ---
    double flingMargin = 0.5;  ///< m/s; a part faster than the hand by this was flung
};

}  // namespace handson
