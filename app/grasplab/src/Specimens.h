#pragma once
// The parts of the grasp matrix: one specimen per family and size, lying or standing as such a
// part lies on a workbench (on a stand where the fingers must get under it), and the grips a
// technician would use on it, in the part's own frame.

#include <handson/grasplab/GraspMatrix.h>

#include <handson/core/Math.h>

#include <vector>

namespace handson::grasplab {

/// One hand's grip on a specimen, in the part's frame (so that it follows where the part
/// settled).
struct HandGrip {
    enum class Kind { Pinch, Power, Press, Hook, Lateral };
    Kind kind = Kind::Pinch;
    Side side = Side::Right;
    Vec3 centre = Vec3::Zero();  ///< pinch: between the pads; power: on the bar's axis; press:
                                 ///< the contact point on the face
    /// pinch: thumb to index; power: the bar's axis; press: the face's outward normal; lateral:
    /// from the index's side to the thumb (across the part's faces)
    Vec3 axis = Vec3::UnitX();
    Vec3 palmFacing = -Vec3::UnitY();  ///< pinch: where the palm faces
    Vec3 approach = Vec3::UnitY();     ///< the hand comes from this side (unit)
    double width = 0.0;                ///< pinch: across the pads; power: the bar's diameter
    /// pinch: which point of the pinch stays put as it closes, from the pads' midpoint (0) to
    /// the index tip (1: the index placed in a hole by the wall it pinches, the thumb closing)
    double closeAbout = 0.0;
    /// pinch: the middle finger closes with the index, its pad beside the index's (a tripod)
    bool tripod = false;
};

struct Fixture {
    PartShape shape;
    Pose pose;
};

struct Specimen {
    PartShape shape;
    Pose pose;  ///< as declared: resting on the bench or its stand
    std::vector<Fixture> stands;
    double standHeight = 0.0;     ///< m; the part is set down this much lower (on the bench)
    std::vector<HandGrip> grips;  ///< empty: this grasp type does not apply to the part
    double referenceMass = 0.0;   ///< kg, of the part in steel
};

/// The specimen of `family` at `size`, with the grips of `grasp` (none if it does not apply).
Specimen makeSpecimen(Family family, double size, GraspType grasp);

/// The sizes the matrix tries for a family, and the grasp types that apply at a size.
std::vector<double> familySizes(Family family);
std::vector<GraspType> graspTypesFor(Family family, double size);

}  // namespace handson::grasplab
