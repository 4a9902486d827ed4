#pragma once
// The paper's assisted grasp (method ours): the grasp state machine of each part, driven by the
// contact pass. Touched parts become Grasped when eq. 3 finds opposing contacts for
// graspOnSeconds; a second hand that opposes joins the hold; a held part is Bound (rigidly)
// while its holders move faster than gamma (bindSpeed) and Grasped again below unbindSpeed; it
// is Released when every holder opened or its skin left the part for releaseAfterSeconds, or
// when the grip is clearly too weak for the part's weight (docs/physics-and-grasp.md, "Mass"):
// the friction of the holders' grip force stays below weakGripShare of the weight that long, or
// (one hand) the moment the grip presses back with over a pad's width (graspPatchRadius) stays
// below weakGripShare of the weight's moment about where the hand holds it.
// Without the grasp test (the physics ablation) parts are only Touched or Free: friction holds.
// A static part (a fixture, or one the task runner locked into its target) is never held.

#include <handson/core/Interaction.h>
#include <handson/core/PartState.h>

#include <array>

namespace handson {

struct PartModel;
struct StepContext;

/// How hand `side`'s pinch lies on a part, from its tracked tips (where the user's fingers are,
/// not where the skin stopped): `across`, the line from the thumb's tip to the index's or the
/// middle finger's passes through the part (sampled at nine points): the part is between them;
/// `through`, one of those tips is itself inside the part: the pinch is squeezed past where the
/// skin gives, as a user who goes on closing it does (a tracked hand squeezing, the desktop
/// hand's pinch held down). A flat hand on a face has neither.
struct PinchOnPart {
    bool across = false;
    bool through = false;
};
PinchOnPart pinchOnPart(const StepContext& ctx, const PartModel& model, Side side);

/// N: the grip force of `hands` (left, right) on the part, the sum of their PartContacts::grip.
double gripForce(const PartState& part, const std::array<bool, 2>& hands);
/// Per-bone contact sums added up per digit: the palm first, then each finger from the thumb.
std::array<BoneContactTotal, kFingerCount + 1> digitTotals(
    const std::array<BoneContactTotal, kBoneCount>& bones);
/// N: the friction that grip gives on the part (skinFriction times it): what must carry the
/// part's weight and acceleration.
double gripFriction(const HandSettings& settings, const PartState& part,
                    const std::array<bool, 2>& hands);

class AssistedGrasp final : public Interaction {
  public:
    /// `graspTest` false: the physics-only ablation (InteractionMethod::Physics).
    explicit AssistedGrasp(bool graspTest) : graspTest_(graspTest) {}
    std::unique_ptr<Interaction> clone() const override {
        return std::make_unique<AssistedGrasp>(*this);
    }
    void update(StepContext& ctx, double time) override;

  private:
    void updatePart(StepContext& ctx, const PartModel& model, PartState& part, double time) const;
    /// GraspRule::TrackedContacts (HandSettings::graspRule): from the tracked hand's geometry
    void updateTracked(StepContext& ctx, const PartModel& model, PartState& part,
                       double time) const;
    bool graspTest_;
};

}  // namespace handson
