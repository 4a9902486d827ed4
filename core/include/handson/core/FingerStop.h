#pragma once
// The hand as it touches what it holds. Real tracking puts fingers 5-10 mm inside the object
// they hold (DexYCB's fitted hands): the grasp is decided from where the tracker puts them, but
// the skeleton that touches, is skinned and is drawn has each finger bone that lies deeper
// than a few millimetres inside a held part turned out about its start joint (with the bones
// beyond it), as a real finger stops on the surface it presses.

#include <handson/core/HandModel.h>
#include <handson/core/PartModel.h>
#include <handson/core/Skeleton.h>

namespace handson {

/// Turns the finger bones of `pose` (world) that lie more than `depth` (m) inside `part`, placed
/// at `at`, about their start joints until they lie at most `depth` inside (within a few
/// iterations), each together with the bones beyond it on its finger. A bone is judged at
/// points along its axis beyond its start joint; the palm and the thumb's metacarpal are not
/// moved, nor a bone whose deepest point the surface faces along the bone (turning it would not
/// bring it out). Returns the number of turns made (0: the fingers were already out).
int stopFingersAt(const HandModel& hand, const PartModel& part, const Pose& at, double depth,
                  SkeletonPose& pose);

}  // namespace handson
