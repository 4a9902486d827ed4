#pragma once
// The constant model of one part in the simulation: what never changes while it runs (its
// collision shape, surface samples and kd-tree, bounds). The changing state is PartState; the
// contact pass, the interaction methods, the follow and the measures read this and write that,
// as MuJoCo's mj_step reads mjModel and writes mjData.

#include <handson/core/PartShape.h>
#include <handson/core/PhysicsWorld.h>
#include <handson/core/SurfaceIndex.h>

#include <memory>

namespace handson {

struct PartModel {
    PartId id = -1;  ///< the rigid body's id in the PhysicsWorld
    std::shared_ptr<const PartShape> shape;
    /// Surface samples and their kd-tree; parts of one shape and spacing share them.
    std::shared_ptr<const SurfaceIndex> surface;
    Eigen::AlignedBox3d localBounds;  ///< of the shape, in the part's frame
    double size = 0.0;                ///< m, the bounds' diagonal
};

}  // namespace handson
