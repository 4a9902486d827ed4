#include <handson/core/PartShape.h>

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace handson {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

constexpr double kGolden = 2.39996322972865332;  // golden angle, rad

int cellsAlong(double length, double spacing) {
    return std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
}

// Fibonacci points on the part of a sphere with y/r in [yMin, yMax]: even, deterministic.
void sampleSphereZone(const Vec3& centre, double r, double yMin, double yMax, double spacing,
                      SurfaceSamples& out) {
    const double area = 2.0 * kPi * r * r * (yMax - yMin);
    const int n = std::max(1, static_cast<int>(std::ceil(area / (spacing * spacing))));
    for (int i = 0; i < n; ++i) {
        const double y = yMax - (yMax - yMin) * (i + 0.5) / n;
        const double ring = std::sqrt(std::max(0.0, 1.0 - y * y));
        const double a = kGolden * i;
        const Vec3 normal(ring * std::cos(a), y, ring * std::sin(a));
        out.points.push_back(centre + r * normal);
        out.normals.push_back(normal);
    }
}

// Rings around the y axis at height y, radius r, `rows` rows spanning [y0, y1].
void sampleTube(double r, double y0, double y1, double spacing, SurfaceSamples& out) {
    const int rows = cellsAlong(y1 - y0, spacing);
    const int around = cellsAlong(2.0 * kPi * r, spacing);
    for (int k = 0; k < rows; ++k) {
        const double y = y0 + (y1 - y0) * (k + 0.5) / rows;
        for (int i = 0; i < around; ++i) {
            const double a = 2.0 * kPi * (i + 0.5 * (k % 2)) / around;
            const Vec3 n(std::cos(a), 0.0, std::sin(a));
            out.points.push_back(Vec3(r * n.x(), y, r * n.z()));
            out.normals.push_back(n);
        }
    }
}

// A flat disc at height y facing `up` (+1 or -1), in concentric rings.
void sampleDisc(double r, double y, double up, double spacing, SurfaceSamples& out) {
    const int rings = cellsAlong(r, spacing);
    for (int k = 0; k < rings; ++k) {
        const double rk = r * (k + 0.5) / rings;
        const int around = cellsAlong(2.0 * kPi * rk, spacing);
        for (int i = 0; i < around; ++i) {
            const double a = 2.0 * kPi * (i + 0.5) / around;
            out.points.push_back(Vec3(rk * std::cos(a), y, rk * std::sin(a)));
            out.normals.push_back(Vec3(0.0, up, 0.0));
        }
    }
}

// A triangle with a barycentric grid fine enough for `spacing`.
void sampleTriangle(const Vec3& a, const Vec3& b, const Vec3& c, double spacing,
                    SurfaceSamples& out) {
    const Vec3 cross = (b - a).cross(c - a);
    const Vec3 n = cross.normalized();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int k = cellsAlong(longest, spacing);
    // a long sliver (the fans of a large revolved hull) would get k^2 samples for almost no area:
    // sample it by its area instead, with a low-discrepancy (R2) sequence, still deterministic.
    // Small triangles keep their dense pattern (small parts need it for opposing contacts).
    const double area = 0.5 * cross.norm();
    const double wanted = area / (spacing * spacing);
    if (k > 16 && static_cast<double>(k) * k > 4.0 * wanted + 4.0) {
        const long count = std::max(1L, std::lround(1.15 * wanted));
        constexpr double g = 1.32471795724474602596;  // the plastic number
        const double a1 = 1.0 / g, a2 = 1.0 / (g * g);
        for (long i = 0; i < count; ++i) {
            double u = std::fmod(0.5 + a1 * static_cast<double>(i + 1), 1.0);
            double v = std::fmod(0.5 + a2 * static_cast<double>(i + 1), 1.0);
            if (u + v > 1.0) {  // fold the square onto the triangle
                u = 1.0 - u;
                v = 1.0 - v;
            }
            out.points.push_back(a + u * (b - a) + v * (c - a));
            out.normals.push_back(n);
        }
        return;
    }
    // centroids of the k^2 sub-triangles
    for (int i = 0; i < k; ++i) {
        for (int j = 0; j + i < k; ++j) {
            const double u = (i + 1.0 / 3.0) / k, v = (j + 1.0 / 3.0) / k;
            out.points.push_back(a + u * (b - a) + v * (c - a));
            out.normals.push_back(n);
            if (i + j + 1 < k) {
                const double u2 = (i + 2.0 / 3.0) / k, v2 = (j + 2.0 / 3.0) / k;
                out.points.push_back(a + u2 * (b - a) + v2 * (c - a));
                out.normals.push_back(n);
            }
        }
    }
}

void sampleInto(const PartShape& shape, double spacing, SurfaceSamples& out);

void sampleGeometry(const BoxShape& box, double spacing, SurfaceSamples& out) {
    const Vec3& h = box.halfExtents;
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = cellsAlong(2.0 * h[u], spacing), nv = cellsAlong(2.0 * h[v], spacing);
        for (double sign : {-1.0, 1.0}) {
            for (int i = 0; i < nu; ++i) {
                for (int j = 0; j < nv; ++j) {
                    Vec3 p;
                    p[axis] = sign * h[axis];
                    p[u] = -h[u] + 2.0 * h[u] * (i + 0.5) / nu;
                    p[v] = -h[v] + 2.0 * h[v] * (j + 0.5) / nv;
                    Vec3 n = Vec3::Zero();
                    n[axis] = sign;
                    out.points.push_back(p);
                    out.normals.push_back(n);
                }
            }
        }
    }
}

}  // namespace

ConvexHullShape ConvexHullShape::fromPoints(const std::vector<Vec3>& cloud) {
    if (cloud.size() < 4) throw std::invalid_argument("a convex hull needs at least 4 points");
    std::vector<double> coords;
    coords.reserve(cloud.size() * 3);
    for (const Vec3& p : cloud)
        coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    btConvexHullComputer hull;
    hull.compute(coords.data(), 3 * sizeof(double), static_cast<int>(cloud.size()), 0.0, 0.0);
    ConvexHullShape shape;
    std::vector<double> faceArea;
    for (int i = 0; i < hull.vertices.size(); ++i) {
        const btVector3& v = hull.vertices[i];
        shape.points.emplace_back(v.x(), v.y(), v.z());
    }
    for (int f = 0; f < hull.faces.size(); ++f) {
        // each face is a loop of edges; fan it into triangles
        const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
        const int a = first->getSourceVertex();
        const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
        const std::size_t firstTriangle = shape.triangles.size();
        while (e->getTargetVertex() != a) {
            shape.triangles.push_back({a, e->getSourceVertex(), e->getTargetVertex()});
            e = e->getNextEdgeOfFace();
        }
        if (shape.triangles.size() > firstTriangle) {
            const auto& t = shape.triangles[firstTriangle];
            const Vec3& p0 = shape.points[t[0]];
            shape.faces.emplace_back(
                p0, (shape.points[t[1]] - p0).cross(shape.points[t[2]] - p0).normalized());
            double area = 0.0;
            for (std::size_t k = firstTriangle; k < shape.triangles.size(); ++k) {
                const auto& u = shape.triangles[k];
                area += (shape.points[u[1]] - shape.points[u[0]])
                            .cross(shape.points[u[2]] - shape.points[u[0]])
                            .norm();
            }
            faceArea.push_back(area);
        }
    }
    // the largest faces first: a point far outside is most often beyond one of them, where a
    // distance asked only below some bound stops (signedDistanceBelow); the maximum over the
    // planes does not depend on their order
    std::vector<std::size_t> order(shape.faces.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return faceArea[x] > faceArea[y]; });
    std::vector<std::pair<Vec3, Vec3>> sorted;
    for (std::size_t k : order)
        sorted.push_back(shape.faces[k]);
    shape.faces = std::move(sorted);
    for (const Vec3& q : shape.points)
        shape.centre += q;
    if (!shape.points.empty()) shape.centre /= static_cast<double>(shape.points.size());
    PartShape probe{shape};
    if (shape.triangles.size() < 4 || !(probe.volume() > 1e-12)) {
        throw std::invalid_argument("the points of a convex hull span no volume");
    }
    return shape;
}

double PartShape::volume() const {
    return std::visit(
        Overloaded{
            [](const BoxShape& b) { return 8.0 * b.halfExtents.prod(); },
            [](const SphereShape& s) { return 4.0 / 3.0 * kPi * std::pow(s.radius, 3); },
            [](const CylinderShape& c) { return kPi * c.radius * c.radius * 2.0 * c.halfHeight; },
            [](const CapsuleShape& c) {
                return kPi * c.radius * c.radius * 2.0 * c.halfHeight +
                       4.0 / 3.0 * kPi * std::pow(c.radius, 3);
            },
            [](const ConvexHullShape& h) {
                double v = 0.0;
                for (const auto& t : h.triangles) {
                    v += h.points[t[0]].dot(h.points[t[1]].cross(h.points[t[2]])) / 6.0;
                }
                return std::abs(v);
            },
            [](const CompoundShape& c) {
                double v = 0.0;
                for (const auto& child : c.children)
                    v += child.second->volume();
                return v;
            }},
        geometry);
}

Eigen::AlignedBox3d PartShape::bounds() const {
    return std::visit(
        Overloaded{
            [](const BoxShape& b) { return Eigen::AlignedBox3d(-b.halfExtents, b.halfExtents); },
            [](const SphereShape& s) {
                return Eigen::AlignedBox3d(Vec3::Constant(-s.radius), Vec3::Constant(s.radius));
            },
            [](const CylinderShape& c) {
                const Vec3 e(c.radius, c.halfHeight, c.radius);
                return Eigen::AlignedBox3d(-e, e);
            },
            [](const CapsuleShape& c) {
                const Vec3 e(c.radius, c.halfHeight + c.radius, c.radius);
                return Eigen::AlignedBox3d(-e, e);
            },
            [](const ConvexHullShape& h) {
                Eigen::AlignedBox3d box;
                for (const Vec3& p : h.points)
                    box.extend(p);
                return box;
            },
            [](const CompoundShape& c) {
                Eigen::AlignedBox3d box;
                for (const auto& [pose, child] : c.children) {
                    const Eigen::AlignedBox3d b = child->bounds();
                    const Transform t = pose.toTransform();
                    for (int i = 0; i < 8; ++i) {
                        box.extend(t * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
                    }
                }
                return box;
            }},
        geometry);
}

double PartShape::support(const Vec3& d) const {
    return std::visit(
        Overloaded{[&](const BoxShape& b) { return b.halfExtents.dot(d.cwiseAbs()); },
                   [&](const SphereShape& s) { return s.radius * d.norm(); },
                   [&](const CylinderShape& c) {
                       return c.radius * std::hypot(d.x(), d.z()) + c.halfHeight * std::abs(d.y());
                   },
                   [&](const CapsuleShape& c) {
                       return c.radius * d.norm() + c.halfHeight * std::abs(d.y());
                   },
                   [&](const ConvexHullShape& h) {
                       double best = -std::numeric_limits<double>::infinity();
                       for (const Vec3& p : h.points)
                           best = std::max(best, p.dot(d));
                       return best;
                   },
                   [&](const CompoundShape& c) {
                       double best = -std::numeric_limits<double>::infinity();
                       for (const auto& [pose, child] : c.children) {
                           best = std::max(best, pose.position.dot(d) +
                                                     child->support(pose.rotation.conjugate() * d));
                       }
                       return best;
                   }},
        geometry);
}

double PartShape::signedDistance(const Vec3& p) const {
    return signedDistanceBelow(p, std::numeric_limits<double>::infinity());
}

double PartShape::signedDistanceBelow(const Vec3& p, double above) const {
    return std::visit(
        Overloaded{[&](const BoxShape& b) {
                       const Vec3 q = p.cwiseAbs() - b.halfExtents;
                       return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
                   },
                   [&](const SphereShape& s) { return p.norm() - s.radius; },
                   [&](const CylinderShape& c) {
                       const Eigen::Vector2d d(std::hypot(p.x(), p.z()) - c.radius,
                                               std::abs(p.y()) - c.halfHeight);
                       return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
                   },
                   [&](const CapsuleShape& c) {
                       const Vec3 axis(0.0, std::clamp(p.y(), -c.halfHeight, c.halfHeight), 0.0);
                       return (p - axis).norm() - c.radius;
                   },
                   [&](const ConvexHullShape& h) {
                       // the max over the face planes: past `above` it can only grow
                       double d = -std::numeric_limits<double>::infinity();
                       for (const auto& [a, n] : h.faces) {
                           d = std::max(d, n.dot(p - a));
                           if (d >= above) return d;
                       }
                       return d;
                   },
                   [&](const CompoundShape& c) {
                       // the minimum over the children, the nearest hull asked first; the
                       // others need only say whether they come nearer
                       // p in each child's frame, worked out once (up to kCached children:
                       // the rotation is most of the cost of a compound's distance)
                       constexpr std::size_t kCached = 32;
                       std::array<Vec3, kCached> cached;
                       const bool cache = c.children.size() <= kCached;
                       auto transform = [&](std::size_t k) {
                           const Pose& pose = c.children[k].first;
                           return Vec3(pose.rotation.conjugate() * (p - pose.position));
                       };
                       if (cache) {
                           for (std::size_t k = 0; k < c.children.size(); ++k)
                               cached[k] = transform(k);
                       }
                       auto local = [&](std::size_t k) { return cache ? cached[k] : transform(k); };
                       std::size_t first = 0;
                       double nearest = std::numeric_limits<double>::infinity();
                       for (std::size_t k = 0; k < c.children.size(); ++k) {
                           const auto* hull =
                               std::get_if<ConvexHullShape>(&c.children[k].second->geometry);
                           if (!hull) continue;
                           const double d2 = (local(k) - hull->centre).squaredNorm();
                           if (d2 < nearest) {
                               nearest = d2;
                               first = k;
                           }
                       }
                       double d = above;
                       if (!c.children.empty())
                           d = std::min(
                               d, c.children[first].second->signedDistanceBelow(local(first), d));
                       for (std::size_t k = 0; k < c.children.size(); ++k) {
                           if (k == first) continue;
                           d = std::min(d, c.children[k].second->signedDistanceBelow(local(k), d));
                       }
                       return d;
                   }},
        geometry);
}

namespace {

void sampleInto(const PartShape& shape, double spacing, SurfaceSamples& out) {
    std::visit(
        Overloaded{
            [&](const BoxShape& b) { sampleGeometry(b, spacing, out); },
            [&](const SphereShape& s) {
                sampleSphereZone(Vec3::Zero(), s.radius, -1.0, 1.0, spacing, out);
            },
            [&](const CylinderShape& c) {
                sampleTube(c.radius, -c.halfHeight, c.halfHeight, spacing, out);
                sampleDisc(c.radius, c.halfHeight, 1.0, spacing, out);
                sampleDisc(c.radius, -c.halfHeight, -1.0, spacing, out);
            },
            [&](const CapsuleShape& c) {
                sampleTube(c.radius, -c.halfHeight, c.halfHeight, spacing, out);
                sampleSphereZone(Vec3(0, c.halfHeight, 0), c.radius, 0.0, 1.0, spacing, out);
                sampleSphereZone(Vec3(0, -c.halfHeight, 0), c.radius, -1.0, 0.0, spacing, out);
            },
            [&](const ConvexHullShape& h) {
                for (const auto& t : h.triangles) {
                    sampleTriangle(h.points[t[0]], h.points[t[1]], h.points[t[2]], spacing, out);
                }
            },
            [&](const CompoundShape& c) {
                std::vector<Transform> toChild;
                for (const auto& [pose, child] : c.children)
                    toChild.push_back(pose.toTransform().inverse());
                for (std::size_t i = 0; i < c.children.size(); ++i) {
                    const auto& [pose, child] = c.children[i];
                    SurfaceSamples own;
                    sampleInto(*child, spacing, own);
                    const Transform t = pose.toTransform();
                    for (std::size_t k = 0; k < own.size(); ++k) {
                        const Vec3 p = t * own.points[k];
                        // samples buried inside a sibling are not on the surface, nor are
                        // those on a face two children share (the cuts between a ring's
                        // sectors): a step out along its normal is inside the sibling. Left in,
                        // a cut's samples face sideways inside the part, and a pad pinching a
                        // washer across a cut was pushed along the rim by them
                        const Vec3 n = t.linear() * own.normals[k];
                        const double step = 0.25 * spacing;
                        bool buried = false;
                        for (std::size_t j = 0; j < c.children.size() && !buried; ++j) {
                            if (j == i) continue;
                            const PartShape* other = c.children[j].second.get();
                            const Transform& toOther = toChild[j];
                            buried = other->signedDistanceBelow(toOther * p, -step) < -step ||
                                     other->signedDistanceBelow(toOther * (p + step * n),
                                                                -0.5 * step) < -0.5 * step;
                        }
                        if (buried) continue;
                        out.points.push_back(p);
                        out.normals.push_back(t.linear() * own.normals[k]);
                    }
                }
            }},
        shape.geometry);
}

}  // namespace

SurfaceSamples sampleSurface(const PartShape& shape, double spacing, std::size_t maxSamples) {
    if (!(spacing > 0.0)) {
        throw std::invalid_argument("surface sample spacing must be positive, got " +
                                    std::to_string(spacing));
    }
    const Eigen::AlignedBox3d b = shape.bounds();
    const Vec3 e = b.sizes();
    const double areaBound = 2.0 * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x());
    if (areaBound / (spacing * spacing) > 4.0 * static_cast<double>(maxSamples)) {
        throw std::invalid_argument("surface sample spacing " + std::to_string(spacing) +
                                    " m is too fine for this part");
    }
    SurfaceSamples out;
    out.spacing = spacing;
    sampleInto(shape, spacing, out);
    if (out.size() > maxSamples) {
        throw std::invalid_argument("surface sampling gave " + std::to_string(out.size()) +
                                    " points, more than the limit of " +
                                    std::to_string(maxSamples));
    }
    return out;
}

}  // namespace handson
