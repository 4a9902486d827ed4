#pragma once
// An index over a part's surface samples, queried with points in the part's frame: a uniform
// grid of cells about three sample spacings wide (exact: every query visits every cell its ball
// overlaps). It replaced a FLANN single kd-tree, whose traversal was half of a trial's time
// (docs/performance.md); the same queries, each in about half the time.

#include <handson/core/PartShape.h>

#include <memory>
#include <optional>

namespace handson {

class SurfaceIndex {
  public:
    explicit SurfaceIndex(SurfaceSamples samples);
    ~SurfaceIndex();
    SurfaceIndex(SurfaceIndex&&) noexcept;
    SurfaceIndex& operator=(SurfaceIndex&&) noexcept;

    /// The sample nearest to `p` if one lies within `radius` (m), else nothing. Far points cost
    /// almost nothing: the search is bounded by the radius.
    std::optional<int> nearestWithin(const Vec3& p, double radius) const;

    /// Every sample within `radius` of `p`, appended to `out` (unordered).
    void allWithin(const Vec3& p, double radius, std::vector<int>& out) const;

    const SurfaceSamples& samples() const { return samples_; }

  private:
    struct Impl;
    SurfaceSamples samples_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace handson
