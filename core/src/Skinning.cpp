#include <handson/core/Skinning.h>

namespace handson {

void skinningMatrices(const HandModel& model, const SkeletonPose& pose, SkinMatrices& out) {
    for (int b = 0; b < kBoneCount; ++b) {
        const Transform m = pose.bones[b].toTransform() * model.restInverse[b];
        out[b] = m.matrix().topRows<3>();
    }
}

namespace {

// one vertex, the same arithmetic wherever it is called from
inline Vec3 skinVertex(const SkinMesh& skin, const SkinMatrices& matrices, std::size_t v) {
    const auto& bones = skin.bones[v];
    const auto& w = skin.weights[v];
    const Vec3& p = skin.restVertices[v];
    if (w[1] == 0.0) {
        // most vertices follow one bone only: no blend
        const SkinMatrix& m = matrices[bones[0]];
        return m.leftCols<3>() * p + m.col(3);
    }
    // transform by each bone and blend the points: cheaper than blending 3x4 matrices
    // for two to four bones (bench/HandBenchmark.cpp measures both)
    Vec3 sum = w[0] * (matrices[bones[0]].leftCols<3>() * p + matrices[bones[0]].col(3));
    for (int i = 1; i < kMaxInfluences && w[i] != 0.0; ++i) {
        const SkinMatrix& m = matrices[bones[i]];
        sum += w[i] * (m.leftCols<3>() * p + m.col(3));
    }
    return sum;
}

}  // namespace

void skinVertices(const SkinMesh& skin, const SkinMatrices& matrices, std::vector<Vec3>& out) {
    const std::size_t n = skin.restVertices.size();
    out.resize(n);
    for (std::size_t v = 0; v < n; ++v)
        out[v] = skinVertex(skin, matrices, v);
}

void skinVertices(const SkinMesh& skin, const SkinMatrices& matrices, const std::vector<int>& which,
                  std::vector<Vec3>& out) {
    out.resize(skin.restVertices.size());
    for (int v : which)
        out[static_cast<std::size_t>(v)] = skinVertex(skin, matrices, static_cast<std::size_t>(v));
}

}  // namespace handson
