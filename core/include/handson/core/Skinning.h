#pragma once
// Rest-pose linear blend skinning (eq. 1 as restated in DESIGN.md):
//   p_i(t) = sum_j w_ij M_j(t) M_j(0)^-1 p_i(0)

#include <handson/core/HandModel.h>

#include <Eigen/StdVector>

namespace handson {

using SkinMatrix = Eigen::Matrix<double, 3, 4>;
using SkinMatrices = std::array<SkinMatrix, kBoneCount>;

/// M_j(t) M_j(0)^-1 for every bone, as 3x4 affine matrices.
void skinningMatrices(const HandModel& model, const SkeletonPose& pose, SkinMatrices& out);

/// Deformed positions of every skin vertex; `out` is resized to the vertex count.
void skinVertices(const SkinMesh& skin, const SkinMatrices& matrices, std::vector<Vec3>& out);
/// Deformed positions of the vertices `which` only (what a substep's physics reads: the
/// particles' vertices); `out` is resized to the vertex count, the others are left as they were.
/// Each vertex comes out as skinVertices() gives it, bit for bit.
void skinVertices(const SkinMesh& skin, const SkinMatrices& matrices, const std::vector<int>& which,
                  std::vector<Vec3>& out);

}  // namespace handson
