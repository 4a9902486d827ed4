#include <handson/scenes/PartLibrary.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace handson {
namespace {

using Vec2 = Eigen::Vector2d;  // (radius, height) in profiles, (x, z) in plan polygons

// --- meshes ------------------------------------------------------------------------------------

// Makes a closed component wind outward (its volume positive).
void orientOutward(RenderMesh& m) {
    if (m.volume() < 0.0) {
        for (auto& t : m.triangles)
            std::swap(t[1], t[2]);
    }
}

// Sweeps a closed (radius, height) loop about the y axis by `sweep` radians in `segments`
// steps; a partial sweep is closed by caps (a fan from the loop's centroid).
RenderMesh revolve(const std::vector<Vec2>& loop, int segments, double sweep = 2.0 * kPi) {
    RenderMesh m;
    const bool full = sweep >= 2.0 * kPi - 1e-9;
    const int rings = full ? segments : segments + 1;
    const int n = static_cast<int>(loop.size());
    for (int s = 0; s < rings; ++s) {
        const double a = sweep * s / segments;
        for (const Vec2& p : loop)
            m.vertices.emplace_back(p.x() * std::cos(a), p.y(), -p.x() * std::sin(a));
    }
    for (int s = 0; s < segments; ++s) {
        const int s1 = full ? (s + 1) % segments : s + 1;
        for (int i = 0; i < n; ++i) {
            const int i1 = (i + 1) % n;
            const int a = s * n + i, b = s * n + i1, c = s1 * n + i1, d = s1 * n + i;
            m.triangles.push_back({a, b, c});
            m.triangles.push_back({a, c, d});
        }
    }
    if (!full) {
        Vec2 centre = Vec2::Zero();
        for (const Vec2& p : loop)
            centre += p;
        centre /= n;
        for (int cap = 0; cap < 2; ++cap) {
            const int ring = cap == 0 ? 0 : segments;
            const double a = cap == 0 ? 0.0 : sweep;
            const int c = static_cast<int>(m.vertices.size());
            m.vertices.emplace_back(centre.x() * std::cos(a), centre.y(),
                                    -centre.x() * std::sin(a));
            for (int i = 0; i < n; ++i) {
                const int i1 = (i + 1) % n;
                if (cap == 0) {
                    m.triangles.push_back({c, ring * n + i1, ring * n + i});
                } else {
                    m.triangles.push_back({c, ring * n + i, ring * n + i1});
                }
            }
        }
    }
    orientOutward(m);
    return m;
}

// A plan polygon (x, z), star-shaped about the origin, extruded from y0 to y1.
RenderMesh extrude(const std::vector<Vec2>& polygon, double y0, double y1) {
    RenderMesh m;
    const int n = static_cast<int>(polygon.size());
    for (double y : {y0, y1})
        for (const Vec2& p : polygon)
            m.vertices.emplace_back(p.x(), y, p.y());
    const int bottom = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0.0, y0, 0.0);
    m.vertices.emplace_back(0.0, y1, 0.0);
    for (int i = 0; i < n; ++i) {
        const int i1 = (i + 1) % n;
        m.triangles.push_back({i, i1, n + i1});
        m.triangles.push_back({i, n + i1, n + i});
        m.triangles.push_back({bottom, i1, i});
        m.triangles.push_back({bottom + 1, n + i, n + i1});
    }
    orientOutward(m);
    return m;
}

// The ring between two plan polygons with the same number of points, extruded.
RenderMesh extrudeRing(const std::vector<Vec2>& outer, const std::vector<Vec2>& inner, double y0,
                       double y1) {
    RenderMesh m;
    const int n = static_cast<int>(outer.size());
    for (double y : {y0, y1}) {
        for (const Vec2& p : outer)
            m.vertices.emplace_back(p.x(), y, p.y());
        for (const Vec2& p : inner)
            m.vertices.emplace_back(p.x(), y, p.y());
    }
    auto o = [&](int level, int i) { return level * 2 * n + (i % n); };
    auto in = [&](int level, int i) { return level * 2 * n + n + (i % n); };
    for (int i = 0; i < n; ++i) {
        m.triangles.push_back({o(0, i), o(0, i + 1), o(1, i + 1)});
        m.triangles.push_back({o(0, i), o(1, i + 1), o(1, i)});
        m.triangles.push_back({in(0, i), in(1, i + 1), in(0, i + 1)});
        m.triangles.push_back({in(0, i), in(1, i), in(1, i + 1)});
        m.triangles.push_back({o(0, i), in(0, i + 1), o(0, i + 1)});
        m.triangles.push_back({o(0, i), in(0, i), in(0, i + 1)});
        m.triangles.push_back({o(1, i), o(1, i + 1), in(1, i + 1)});
        m.triangles.push_back({o(1, i), in(1, i + 1), in(1, i)});
    }
    // the sides were wound for the outer wall outward; check the whole
    orientOutward(m);
    return m;
}

RenderMesh boxMesh(const Vec3& half) {
    RenderMesh m;
    for (int i = 0; i < 8; ++i) {
        m.vertices.emplace_back((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                (i & 4) ? half.z() : -half.z());
    }
    m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    orientOutward(m);
    return m;
}

std::vector<Vec2> circle(double r, int n, double phase = 0.0) {
    std::vector<Vec2> out;
    for (int i = 0; i < n; ++i) {
        const double a = phase + 2.0 * kPi * i / n;
        out.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return out;
}

// The same polygon sampled with `perSide` points on each side (so rings match a circle's count).
std::vector<Vec2> hexagon(double acrossFlats, int perSide) {
    const double r = acrossFlats / std::sqrt(3.0);  // centre to corner
    std::vector<Vec2> out;
    for (int side = 0; side < 6; ++side) {
        const double a0 = kPi / 6.0 + side * kPi / 3.0, a1 = a0 + kPi / 3.0;
        const Vec2 p0(r * std::cos(a0), r * std::sin(a0)), p1(r * std::cos(a1), r * std::sin(a1));
        for (int k = 0; k < perSide; ++k)
            out.push_back(p0 + (p1 - p0) * (static_cast<double>(k) / perSide));
    }
    return out;
}

// Quarter-circle-rounded corners for profiles: points from angle a0 to a1 about centre.
void arc(std::vector<Vec2>& out, const Vec2& centre, double radius, double a0, double a1, int n) {
    for (int i = 0; i <= n; ++i) {
        const double a = a0 + (a1 - a0) * i / n;
        out.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
    }
}

// --- collision shapes --------------------------------------------------------------------------

std::shared_ptr<const PartShape> shapeOf(PartShape s) {
    return std::make_shared<const PartShape>(std::move(s));
}

std::shared_ptr<const PartShape> hullOf(const std::vector<Vec3>& points) {
    return shapeOf(PartShape{ConvexHullShape::fromPoints(points)});
}

// Splits a mesh that goes round the y axis into `sectors` convex pieces: the hull of the
// vertices in each angular sector (rings of a revolved mesh fall on the sector borders).
std::shared_ptr<const PartShape> sectorHulls(const RenderMesh& mesh, int sectors,
                                             double sweep = 2.0 * kPi) {
    CompoundShape compound;
    const double width = sweep / sectors;
    for (int k = 0; k < sectors; ++k) {
        const double a0 = k * width - 1e-6, a1 = (k + 1) * width + 1e-6;
        std::vector<Vec3> points;
        for (const Vec3& v : mesh.vertices) {
            const double r = std::hypot(v.x(), v.z());
            double a = std::atan2(-v.z(), v.x());
            if (a < -1e-6) a += 2.0 * kPi;
            if (r < 1e-9 || (a >= a0 && a <= a1) ||
                (k == sectors - 1 && sweep >= 2.0 * kPi - 1e-9 && a < 1e-6)) {
                points.push_back(v);
            }
        }
        compound.children.emplace_back(Pose{}, hullOf(points));
    }
    return shapeOf(PartShape{std::move(compound)});
}

// A box at `at` in both the render mesh and the compound: parts built of boxes.
void addBox(RenderMesh& mesh, CompoundShape& compound, const Vec3& half, const Vec3& at) {
    mesh.append(boxMesh(half), Transform(Eigen::Translation3d(at)));
    Pose p;
    p.position = at;
    compound.children.emplace_back(p, shapeOf(PartShape{BoxShape{half}}));
}

double param(const PartGeometry& g, const char* name) {
    const auto it = g.params.find(name);
    if (it == g.params.end()) throw std::invalid_argument(g.type + ": no parameter " + name);
    return it->second;
}

// Centres a model on the centre of its bounds (mesh and collision together).
PartAsset centred(RenderMesh mesh, std::shared_ptr<const PartShape> collision) {
    const Vec3 c = mesh.bounds().center();
    PartAsset m;
    if (c.norm() > 1e-12) {
        for (Vec3& v : mesh.vertices)
            v -= c;
        Pose offset;
        offset.position = -c;
        CompoundShape compound;
        compound.children.emplace_back(offset, std::move(collision));
        collision = shapeOf(PartShape{std::move(compound)});
    }
    m.mesh = std::move(mesh);
    m.collision = std::move(collision);
    m.volume = m.mesh.volume();
    return m;
}

constexpr int kRound = 48;  // segments of a round part

PartAsset build(const PartGeometry& g) {
    const std::string& t = g.type;
    if (t == "box") {
        const Vec3 half(param(g, "width") / 2, param(g, "height") / 2, param(g, "depth") / 2);
        return centred(boxMesh(half), shapeOf(PartShape{BoxShape{half}}));
    }
    if (t == "sphere") {
        const double r = param(g, "radius");
        std::vector<Vec2> loop;
        arc(loop, Vec2::Zero(), r, -kPi / 2, kPi / 2, 16);
        return centred(revolve(loop, kRound), shapeOf(PartShape{SphereShape{r}}));
    }
    if (t == "cylinder") {
        const double r = param(g, "radius"), h = param(g, "height");
        const std::vector<Vec2> loop = {{0, -h / 2}, {r, -h / 2}, {r, h / 2}, {0, h / 2}};
        return centred(revolve(loop, kRound), shapeOf(PartShape{CylinderShape{r, h / 2}}));
    }
    if (t == "capsule") {
        const double r = param(g, "radius"), half = param(g, "length") / 2 - r;
        std::vector<Vec2> loop;
        arc(loop, Vec2(0, -half), r, -kPi / 2, 0, 8);
        arc(loop, Vec2(0, half), r, 0, kPi / 2, 8);
        return centred(revolve(loop, kRound), shapeOf(PartShape{CapsuleShape{r, half}}));
    }
    if (t == "cone") {
        const double r = param(g, "radius"), h = param(g, "height");
        const std::vector<Vec2> loop = {{0, 0}, {r, 0}, {0, h}};
        RenderMesh m = revolve(loop, kRound);
        return centred(m, hullOf(m.vertices));
    }
    if (t == "torus") {
        const double R = param(g, "major_radius"), r = param(g, "minor_radius");
        std::vector<Vec2> loop;
        for (int i = 0; i < 16; ++i) {
            const double a = 2 * kPi * i / 16;
            loop.emplace_back(R + r * std::cos(a), r * std::sin(a));
        }
        RenderMesh m = revolve(loop, kRound);
        return centred(m, sectorHulls(m, 12));
    }
    if (t == "tube" || t == "washer") {
        const double ro = param(g, "outer_radius"), ri = param(g, "inner_radius");
        const double h = t == "tube" ? param(g, "height") : param(g, "thickness");
        const std::vector<Vec2> loop = {{ri, -h / 2}, {ro, -h / 2}, {ro, h / 2}, {ri, h / 2}};
        RenderMesh m = revolve(loop, kRound);
        return centred(m, sectorHulls(m, t == "tube" ? 12 : 8));
    }
    if (t == "hex_nut") {
        const double d = param(g, "diameter"), w = param(g, "width"), h = param(g, "height");
        RenderMesh m = extrudeRing(hexagon(w, 8), circle(d / 2, 48, kPi / 6), -h / 2, h / 2);
        return centred(m, sectorHulls(m, 6));
    }
    if (t == "hex_bolt") {
        const double d = param(g, "diameter"), l = param(g, "length");
        const double w = param(g, "head_width"), hh = param(g, "head_height");
        RenderMesh m = extrude(hexagon(w, 1), 0.0, hh);
        const std::vector<Vec2> shank = {{0, -l}, {d / 2, -l}, {d / 2, 0}, {0, 0}};
        const RenderMesh s = revolve(shank, 24);
        CompoundShape c;
        c.children.emplace_back(Pose{}, hullOf(m.vertices));
        Pose shankPose;
        shankPose.position = Vec3(0, -l / 2, 0);
        c.children.emplace_back(shankPose, shapeOf(PartShape{CylinderShape{d / 2, l / 2}}));
        m.append(s);
        return centred(m, shapeOf(PartShape{std::move(c)}));
    }
    if (t == "gear") {
        const int teeth = static_cast<int>(param(g, "teeth"));
        const double mod = param(g, "module"), th = param(g, "thickness");
        const double bore = param(g, "bore_radius");
        const double pitch = mod * teeth / 2, addendum = pitch + mod, root = pitch - 1.25 * mod;
        // per tooth: root, flank up, tip, flank down (4 points, 8 with the finer sampling)
        std::vector<Vec2> outer, inner;
        const int perTooth = 8;
        for (int k = 0; k < teeth; ++k) {
            const double a = 2 * kPi * k / teeth, w = 2 * kPi / teeth;
            const double rs[perTooth] = {root,     root,     addendum, addendum,
                                         addendum, addendum, root,     root};
            const double fr[perTooth] = {0.0, 0.15, 0.3, 0.4, 0.5, 0.6, 0.75, 0.9};
            for (int i = 0; i < perTooth; ++i) {
                outer.emplace_back(rs[i] * std::cos(a + fr[i] * w),
                                   rs[i] * std::sin(a + fr[i] * w));
            }
        }
        inner = circle(bore, teeth * perTooth);
        RenderMesh m = extrudeRing(outer, inner, -th / 2, th / 2);
        return centred(m, sectorHulls(m, teeth));
    }
    if (t == "l_bracket") {
        const double l = param(g, "length"), w = param(g, "width"), h = param(g, "height");
        const double th = param(g, "thickness");
        // a foot along x on the bench and an upright at x = 0
        const Vec3 footHalf(l / 2, th / 2, w / 2), upHalf(th / 2, (h - th) / 2, w / 2);
        RenderMesh m = boxMesh(footHalf);
        for (Vec3& v : m.vertices)
            v += Vec3(l / 2, th / 2, 0);
        RenderMesh up = boxMesh(upHalf);
        m.append(up, Transform(Eigen::Translation3d(th / 2, th + (h - th) / 2, 0)));
        CompoundShape c;
        Pose a, b;
        a.position = Vec3(l / 2, th / 2, 0);
        b.position = Vec3(th / 2, th + (h - th) / 2, 0);
        c.children.emplace_back(a, shapeOf(PartShape{BoxShape{footHalf}}));
        c.children.emplace_back(b, shapeOf(PartShape{BoxShape{upHalf}}));
        return centred(m, shapeOf(PartShape{std::move(c)}));
    }
    if (t == "wheel") {
        const double R = param(g, "radius"), rim = param(g, "rim_radius"), w = param(g, "width");
        const double bore = param(g, "bore_radius");
        // the wheel's axis is y: a tyre with rounded shoulders over a rim, a dished centre
        // with a centre bore that goes over the hub's spigot
        std::vector<Vec2> loop;
        const double shoulder = std::min(0.3 * (R - rim), 0.45 * w);
        loop.emplace_back(bore, -0.35 * w);
        loop.emplace_back(rim, -w / 2);
        arc(loop, Vec2(R - shoulder, -w / 2 + shoulder), shoulder, -kPi / 2, 0, 6);
        arc(loop, Vec2(R - shoulder, w / 2 - shoulder), shoulder, 0, kPi / 2, 6);
        loop.emplace_back(rim, w / 2);
        loop.emplace_back(bore, 0.25 * w);
        RenderMesh m = revolve(loop, kRound);
        // convex sectors round the bore: the spigot goes through it, nothing fills it
        return centred(m, sectorHulls(m, 16));
    }
    if (t == "brake_disc") {
        const double R = param(g, "radius"), th = param(g, "thickness");
        const double hub = param(g, "hub_radius"), bore = param(g, "bore_radius");
        const double hat = param(g, "hat_height");
        const std::vector<Vec2> loop = {{bore, hat},
                                        {hub, hat},
                                        {hub, th},
                                        {R, th},
                                        {R, 0},
                                        {hub - th * 0.4, 0},
                                        {hub - th * 0.4, hat - th * 0.3},
                                        {bore, hat - th * 0.3}};
        RenderMesh m = revolve(loop, kRound);
        // the plate's ring and the hat's, each in sectors: one hull per sector of both filled
        // the step between them, a cone from the hat's top edge to the plate's rim, and a
        // pinch on the hat's wall met that slope instead
        const double wall = hub - th * 0.4;
        const RenderMesh plate = revolve({{wall, th}, {R, th}, {R, 0}, {wall, 0}}, kRound);
        const RenderMesh hatRing = revolve(
            {{bore, hat}, {hub, hat}, {hub, th}, {wall, th}, {bore, hat - th * 0.3}}, kRound);
        CompoundShape both;
        for (const RenderMesh* ring : {&plate, &hatRing}) {
            const auto sectors = sectorHulls(*ring, 16);
            for (const auto& child : std::get<CompoundShape>(sectors->geometry).children)
                both.children.push_back(child);
        }
        return centred(m, shapeOf(PartShape{std::move(both)}));
    }
    if (t == "fan_disc") {
        const double R = param(g, "radius"), hub = param(g, "hub_radius"),
                     th = param(g, "thickness");
        const int blades = static_cast<int>(param(g, "blades"));
        const std::vector<Vec2> hubLoop = {
            {0, -th / 2}, {hub, -th / 2}, {hub, th / 2}, {0, th * 0.9}};
        RenderMesh m = revolve(hubLoop, kRound);
        CompoundShape c;
        c.children.emplace_back(Pose{}, hullOf(m.vertices));
        const double span = R - hub, chord = std::min(0.8 * th, 2 * kPi * hub / blades);
        const Vec3 half(span / 2, chord / 2, std::max(0.004, 0.04 * chord));
        const RenderMesh blade = boxMesh(half);
        for (int k = 0; k < blades; ++k) {
            const double a = 2 * kPi * k / blades;
            const Quat q = Quat(Eigen::AngleAxisd(a, Vec3::UnitY())) *
                           Quat(Eigen::AngleAxisd(degToRad(35.0), Vec3::UnitX()));
            const Vec3 at = q * Vec3(hub + span / 2, 0, 0);
            Transform tr = Transform::Identity();
            tr.translate(at);
            tr.rotate(q);
            m.append(blade, tr);
            Pose p;
            p.position = at;
            p.rotation = q;
            c.children.emplace_back(p, shapeOf(PartShape{BoxShape{half}}));
        }
        return centred(m, shapeOf(PartShape{std::move(c)}));
    }
    if (t == "cowl_panel") {
        const double R = param(g, "radius"), th = param(g, "thickness"), l = param(g, "length");
        const double sweep = degToRad(param(g, "angle_deg"));
        const std::vector<Vec2> loop = {{R - th, -l / 2}, {R, -l / 2}, {R, l / 2}, {R - th, l / 2}};
        const int segments = 24;
        RenderMesh m = revolve(loop, segments, sweep);
        return centred(m, sectorHulls(m, 6, sweep));
    }
    if (t == "piston") {
        const double r = param(g, "radius"), h = param(g, "height");
        const double groove = 0.04 * r;
        std::vector<Vec2> loop = {{0, -h / 2}, {r * 0.97, -h / 2}, {r, -h / 2 + 0.1 * h}};
        for (int i = 0; i < 3; ++i) {  // three ring grooves near the crown
            const double y = h / 2 - 0.12 * h - i * 0.1 * h;
            loop.emplace_back(r, y - 0.03 * h);
            loop.emplace_back(r - groove, y - 0.03 * h);
            loop.emplace_back(r - groove, y);
            loop.emplace_back(r, y);
        }
        loop.emplace_back(r, h / 2);
        loop.emplace_back(0, h / 2);
        RenderMesh m = revolve(loop, kRound);
        return centred(m, hullOf(m.vertices));
    }
    if (t == "brake_caliper") {
        const double w = param(g, "width"), h = param(g, "height"), d = param(g, "depth");
        const double gap = param(g, "gap");
        const double side = (d - gap) / 2, bridge = 0.3 * h;
        // two pad housings either side of the disc gap, joined by a bridge over the top
        RenderMesh m;
        CompoundShape c;
        auto add = [&](const Vec3& half, const Vec3& at) { addBox(m, c, half, at); };
        add(Vec3(w / 2, (h - bridge) / 2, side / 2), Vec3(0, (h - bridge) / 2, -(gap + side) / 2));
        add(Vec3(w / 2, (h - bridge) / 2, side / 2), Vec3(0, (h - bridge) / 2, (gap + side) / 2));
        add(Vec3(w / 2, bridge / 2, d / 2), Vec3(0, h - bridge / 2, 0));
        return centred(m, shapeOf(PartShape{std::move(c)}));
    }
    if (t == "oil_filter_cover") {
        const double r = param(g, "radius"), h = param(g, "height");
        const double fr = param(g, "flange_radius"), ft = param(g, "flange_thickness");
        std::vector<Vec2> loop = {{0, 0}, {fr, 0}, {fr, ft}, {r, ft}};
        arc(loop, Vec2(r - 0.25 * h, h - 0.25 * h), 0.25 * h, 0, kPi / 2, 6);
        loop.emplace_back(0, h);
        RenderMesh m = revolve(loop, kRound);
        return centred(m, hullOf(m.vertices));
    }
    if (t == "igniter_plug") {
        const double l = param(g, "length"), r = param(g, "radius"), hex = param(g, "hex_width");
        // a thin shaft, a thread, a hex body and the ceramic top
        const double hexR = hex / std::sqrt(3.0);
        const std::vector<Vec2> loop = {
            {0, 0},           {r * 0.6, 0},    {r * 0.6, 0.05 * l}, {r, 0.05 * l}, {r, 0.45 * l},
            {hexR, 0.45 * l}, {hexR, 0.6 * l}, {r * 0.9, 0.6 * l},  {r * 0.8, l},  {0, l}};
        RenderMesh m = revolve(loop, 24);
        // the thread as a cylinder (it goes into a port)
        CompoundShape c;
        Pose thread;
        thread.position = Vec3(0, 0.225 * l, 0);
        c.children.emplace_back(thread, shapeOf(PartShape{CylinderShape{r, 0.225 * l}}));
        // the hex and the ceramic top as hulls of their own (one hull would be a cone)
        std::vector<Vec3> hexPart, top;
        for (const Vec3& v : m.vertices) {
            if (v.y() >= 0.45 * l - 1e-9 && v.y() <= 0.6 * l + 1e-9) hexPart.push_back(v);
            if (v.y() >= 0.6 * l - 1e-9) top.push_back(v);
        }
        c.children.emplace_back(Pose{}, hullOf(hexPart));
        c.children.emplace_back(Pose{}, hullOf(top));
        return centred(m, shapeOf(PartShape{std::move(c)}));
    }
    if (t == "lug_plate") {
        // a plate with a row of square holes along x (bolts stand in them)
        const double l = param(g, "length"), w = param(g, "width"), th = param(g, "thickness");
        const int holes = static_cast<int>(param(g, "holes"));
        const double hole = 2 * param(g, "hole_radius");
        RenderMesh m;
        CompoundShape c;
        auto add = [&](const Vec3& half, const Vec3& at) { addBox(m, c, half, at); };
        const double strip = (w - hole) / 2;
        add(Vec3(l / 2, th / 2, strip / 2), Vec3(0, 0, -(hole + strip) / 2));
        add(Vec3(l / 2, th / 2, strip / 2), Vec3(0, 0, (hole + strip) / 2));
        const double pitch = l / holes;
        for (int k = 0; k <= holes; ++k) {
            // the bars between the holes (and at both ends)
            const double x0 = k == 0 ? -l / 2 : -l / 2 + (k - 0.5) * pitch + hole / 2;
            const double x1 = k == holes ? l / 2 : -l / 2 + (k + 0.5) * pitch - hole / 2;
            if (x1 - x0 > 1e-6)
                add(Vec3((x1 - x0) / 2, th / 2, hole / 2), Vec3((x0 + x1) / 2, 0, 0));
        }
        // a tapped hole: at the foot of each hole the thread's narrower bore (a bolt lowered
        // into the hole stands on it, at its thread's mouth, until it is turned in)
        const double depth = param(g, "tapped_depth"), tap = 2 * param(g, "tapped_radius");
        if (depth > 0.0) {
            const double y = -th / 2 + depth / 2, ring = (hole - tap) / 2;
            for (int k = 0; k < holes; ++k) {
                const double x = -l / 2 + (k + 0.5) * pitch;
                add(Vec3(hole / 2, depth / 2, ring / 2), Vec3(x, y, -(tap + ring) / 2));
                add(Vec3(hole / 2, depth / 2, ring / 2), Vec3(x, y, (tap + ring) / 2));
                add(Vec3(ring / 2, depth / 2, tap / 2), Vec3(x - (tap + ring) / 2, y, 0));
                add(Vec3(ring / 2, depth / 2, tap / 2), Vec3(x + (tap + ring) / 2, y, 0));
            }
        }
        return centred(m, shapeOf(PartShape{std::move(c)}));
    }
    if (t == "steering_wheel") {
        const double R = param(g, "radius"), gr = param(g, "grip_radius");
        const double hub = param(g, "hub_radius");
        std::vector<Vec2> ring;
        for (int i = 0; i < 12; ++i) {
            const double a = 2 * kPi * i / 12;
            ring.emplace_back(R + gr * std::cos(a), gr * std::sin(a));
        }
        RenderMesh m = revolve(ring, kRound);
        auto rim = sectorHulls(m, 12);
        CompoundShape c = std::get<CompoundShape>(rim->geometry);
        const std::vector<Vec2> hubLoop = {
            {0, -1.5 * gr}, {hub, -1.5 * gr}, {hub, 1.5 * gr}, {0, 1.5 * gr}};
        m.append(revolve(hubLoop, 24));
        c.children.emplace_back(Pose{}, shapeOf(PartShape{CylinderShape{hub, 1.5 * gr}}));
        const double span = R - hub;
        const Vec3 half(span / 2, 0.6 * gr, 0.9 * gr);
        for (int k = 0; k < 3; ++k) {
            const double a = kPi / 2 + 2 * kPi * k / 3;
            const Quat q(Eigen::AngleAxisd(a, Vec3::UnitY()));
            const Vec3 at = q * Vec3(hub + span / 2, 0, 0);
            Transform tr = Transform::Identity();
            tr.translate(at);
            tr.rotate(q);
            m.append(boxMesh(half), tr);
            Pose p;
            p.position = at;
            p.rotation = q;
            c.children.emplace_back(p, shapeOf(PartShape{BoxShape{half}}));
        }
        return centred(m, shapeOf(PartShape{std::move(c)}));
    }
    if (t == "rear_wing") {
        const double span = param(g, "span"), chord = param(g, "chord");
        const double th = param(g, "thickness"), plate = param(g, "plate_height");
        RenderMesh m;
        CompoundShape c;
        auto add = [&](const Vec3& half, const Vec3& at) { addBox(m, c, half, at); };
        const double pt = std::max(0.004, th / 2);
        add(Vec3(span / 2 - pt, th / 2, chord / 2), Vec3(0, plate * 0.6, 0));  // the wing
        add(Vec3(pt / 2, plate / 2, chord * 0.6), Vec3(-span / 2 + pt / 2, plate / 2, 0));
        add(Vec3(pt / 2, plate / 2, chord * 0.6), Vec3(span / 2 - pt / 2, plate / 2, 0));
        return centred(m, shapeOf(PartShape{std::move(c)}));
    }
    throw std::invalid_argument("unknown shape \"" + t + "\"");
}

}  // namespace

const std::vector<ShapeType>& partLibrary() {
    static const std::vector<ShapeType> types = {
        {"box",
         "a box",
         {{"width", 0.05, "m, along x"},
          {"height", 0.05, "m, along y"},
          {"depth", 0.05, "m, along z"}}},
        {"sphere", "a sphere", {{"radius", 0.03, "m"}}},
        {"cylinder", "a cylinder on its axis (y)", {{"radius", 0.025, "m"}, {"height", 0.08, "m"}}},
        {"capsule",
         "a cylinder with round ends",
         {{"radius", 0.015, "m"}, {"length", 0.08, "m, end to end"}}},
        {"cone", "a cone, point up", {{"radius", 0.03, "m"}, {"height", 0.06, "m"}}},
        {"torus",
         "a ring",
         {{"major_radius", 0.04, "m, to the tube's centre"}, {"minor_radius", 0.01, "m"}}},
        {"tube",
         "a hollow cylinder",
         {{"outer_radius", 0.02, "m"}, {"inner_radius", 0.015, "m"}, {"height", 0.1, "m"}}},
        {"hex_bolt",
         "a hex-head bolt (M8 by default), head up",
         {{"diameter", 0.008, "m, of the thread"},
          {"length", 0.04, "m, under the head"},
          {"head_width", 0.013, "m, across flats"},
          {"head_height", 0.0053, "m"}}},
        {"hex_nut",
         "a hex nut (M8 by default)",
         {{"diameter", 0.008, "m, of the thread"},
          {"width", 0.013, "m, across flats"},
          {"height", 0.0065, "m"}}},
        {"washer",
         "a flat washer",
         {{"outer_radius", 0.008, "m"}, {"inner_radius", 0.0043, "m"}, {"thickness", 0.0016, "m"}}},
        {"gear",
         "a spur gear",
         {{"teeth", 20, "count", true},
          {"module", 0.002, "m, pitch diameter per tooth"},
          {"thickness", 0.01, "m"},
          {"bore_radius", 0.005, "m"}}},
        {"l_bracket",
         "an L-shaped bracket",
         {{"length", 0.08, "m, of the foot"},
          {"width", 0.04, "m"},
          {"height", 0.06, "m"},
          {"thickness", 0.005, "m"}}},
        {"wheel",
         "a road wheel: rim and tyre, axis y",
         {{"radius", 0.3, "m, of the tyre"},
          {"rim_radius", 0.2, "m"},
          {"width", 0.22, "m"},
          {"bore_radius", 0.03, "m, the centre bore"}}},
        {"brake_disc",
         "a brake disc with its hat",
         {{"radius", 0.14, "m"},
          {"thickness", 0.025, "m"},
          {"hub_radius", 0.08, "m"},
          {"bore_radius", 0.035, "m"},
          {"hat_height", 0.045, "m"}}},
        {"fan_disc",
         "a fan disc with blades",
         {{"radius", 0.3, "m, to the blade tips"},
          {"hub_radius", 0.1, "m"},
          {"thickness", 0.06, "m"},
          {"blades", 18, "count", true}}},
        {"cowl_panel",
         "a curved cowl panel",
         {{"radius", 0.4, "m"},
          {"angle_deg", 120, "degrees of arc"},
          {"length", 0.5, "m, along y"},
          {"thickness", 0.01, "m"}}},
        {"piston",
         "an engine piston with ring grooves",
         {{"radius", 0.043, "m"}, {"height", 0.07, "m"}}},
        {"brake_caliper",
         "a brake caliper straddling the disc",
         {{"width", 0.12, "m"},
          {"height", 0.1, "m"},
          {"depth", 0.06, "m"},
          {"gap", 0.03, "m, for the disc"}}},
        {"oil_filter_cover",
         "a flanged oil filter cover",
         {{"radius", 0.05, "m"},
          {"height", 0.03, "m"},
          {"flange_radius", 0.07, "m"},
          {"flange_thickness", 0.006, "m"}}},
        {"igniter_plug",
         "an igniter plug",
         {{"length", 0.12, "m"},
          {"radius", 0.007, "m, of the thread"},
          {"hex_width", 0.022, "m, across flats"}}},
        {"lug_plate",
         "a plate with a row of square holes for bolts (holes along x, centred)",
         {{"length", 0.12, "m, along x"},
          {"width", 0.04, "m"},
          {"thickness", 0.02, "m"},
          {"holes", 2, "count", true},
          {"hole_radius", 0.005, "m, half the hole's side"},
          {"tapped_depth", 0.0, "m, a tapped bore this deep at the foot of each hole (0: none)"},
          {"tapped_radius", 0.0, "m, half the tapped bore's side (less than hole_radius)"}}},
        {"steering_wheel",
         "a steering wheel with three spokes",
         {{"radius", 0.14, "m, to the rim's centre"},
          {"grip_radius", 0.014, "m"},
          {"hub_radius", 0.03, "m"}}},
        {"rear_wing",
         "a rear wing with end plates",
         {{"span", 0.9, "m"},
          {"chord", 0.25, "m"},
          {"thickness", 0.02, "m"},
          {"plate_height", 0.25, "m"}}},
    };
    return types;
}

const ShapeType* findShapeType(const std::string& name) {
    for (const ShapeType& t : partLibrary())
        if (t.name == name) return &t;
    return nullptr;
}

std::optional<std::pair<std::string, std::string>> checkGeometry(const PartGeometry& g) {
    auto p = [&](const char* n) { return g.params.at(n); };
    auto less = [&](const char* small,
                    const char* big) -> std::optional<std::pair<std::string, std::string>> {
        if (p(small) >= p(big)) {
            return std::make_pair(std::string(small), std::string("must be less than ") + big);
        }
        return std::nullopt;
    };
    const std::string& t = g.type;
    if (t == "capsule" && p("length") < 2 * p("radius")) {
        return std::make_pair(std::string("length"),
                              std::string("must be at least twice the radius"));
    }
    if (t == "torus") return less("minor_radius", "major_radius");
    if (t == "tube" || t == "washer") return less("inner_radius", "outer_radius");
    if (t == "hex_nut" || t == "hex_bolt") {
        const char* w = t == "hex_nut" ? "width" : "head_width";
        if (p("diameter") >= p(w))
            return std::make_pair(std::string("diameter"), std::string("must be less than ") + w);
    }
    if (t == "gear") {
        if (p("teeth") < 6)
            return std::make_pair(std::string("teeth"), std::string("must be at least 6"));
        if (p("bore_radius") >= p("module") * p("teeth") / 2 - 1.25 * p("module")) {
            return std::make_pair(std::string("bore_radius"),
                                  std::string("must be less than the root radius"));
        }
    }
    if (t == "lug_plate" && (p("tapped_depth") > 0.0 || p("tapped_radius") > 0.0)) {
        if (p("tapped_depth") <= 0.0 || p("tapped_radius") <= 0.0)
            return std::make_pair(
                std::string(p("tapped_depth") > 0.0 ? "tapped_radius" : "tapped_depth"),
                std::string("a tapped bore needs both tapped_depth and "
                            "tapped_radius"));
        if (auto e = less("tapped_radius", "hole_radius")) return e;
        if (auto e = less("tapped_depth", "thickness")) return e;
    }
    if (t == "l_bracket") {
        if (p("thickness") >= p("height"))
            return std::make_pair(std::string("thickness"),
                                  std::string("must be less than height"));
        if (p("thickness") >= p("length"))
            return std::make_pair(std::string("thickness"),
                                  std::string("must be less than length"));
    }
    if (t == "wheel") {
        if (auto e = less("bore_radius", "rim_radius")) return e;
        return less("rim_radius", "radius");
    }
    if (t == "brake_disc") {
        if (auto e = less("bore_radius", "hub_radius")) return e;
        if (auto e = less("hub_radius", "radius")) return e;
        if (p("hat_height") <= p("thickness"))
            return std::make_pair(std::string("hat_height"),
                                  std::string("must be more than thickness"));
    }
    if (t == "fan_disc") {
        if (auto e = less("hub_radius", "radius")) return e;
        if (p("blades") < 2)
            return std::make_pair(std::string("blades"), std::string("must be at least 2"));
    }
    if (t == "cowl_panel") {
        if (auto e = less("thickness", "radius")) return e;
        if (p("angle_deg") > 180)
            return std::make_pair(std::string("angle_deg"), std::string("must be at most 180"));
    }
    if (t == "brake_caliper") return less("gap", "depth");
    if (t == "oil_filter_cover") return less("radius", "flange_radius");
    if (t == "igniter_plug" && p("radius") * 2 >= p("hex_width")) {
        return std::make_pair(std::string("radius"),
                              std::string("must be less than half the hex width"));
    }
    if (t == "lug_plate") {
        if (p("hole_radius") * 2 >= p("width")) {
            return std::make_pair(std::string("hole_radius"),
                                  std::string("leaves no plate beside the holes"));
        }
        if (p("hole_radius") * 2 * p("holes") >= p("length")) {
            return std::make_pair(std::string("holes"), std::string("do not fit along the length"));
        }
    }
    if (t == "steering_wheel") {
        if (p("hub_radius") + p("grip_radius") >= p("radius")) {
            return std::make_pair(std::string("hub_radius"),
                                  std::string("leaves no room for the spokes"));
        }
    }
    if (t == "rear_wing" && p("thickness") >= p("plate_height")) {
        return std::make_pair(std::string("thickness"),
                              std::string("must be less than plate_height"));
    }
    return std::nullopt;
}

PartAsset buildLibraryPart(const PartGeometry& geometry) {
    const ShapeType* type = findShapeType(geometry.type);
    if (!type) throw std::invalid_argument("unknown shape \"" + geometry.type + "\"");
    PartGeometry g = geometry;
    for (const ShapeParam& p : type->params) {
        auto it = g.params.find(p.name);
        if (it == g.params.end()) g.params[p.name] = p.defaultValue;
        // (a parameter whose default is 0 is optional: 0 is none of it, a tapped bore)
        const double v = g.params[p.name];
        if (!(v > 0.0) && !(p.defaultValue == 0.0 && v == 0.0)) {
            throw std::invalid_argument(g.type + "." + p.name + " must be positive");
        }
    }
    if (const auto problem = checkGeometry(g)) {
        throw std::invalid_argument(g.type + "." + problem->first + " " + problem->second);
    }
    return build(g);
}

void RenderMesh::append(const RenderMesh& other, const Transform& where) {
    const int base = static_cast<int>(vertices.size());
    for (const Vec3& v : other.vertices)
        vertices.push_back(where * v);
    for (const auto& t : other.triangles)
        triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

double RenderMesh::volume() const {
    double v = 0.0;
    for (const auto& t : triangles) {
        v += vertices[static_cast<std::size_t>(t[0])].dot(
            vertices[static_cast<std::size_t>(t[1])].cross(
                vertices[static_cast<std::size_t>(t[2])]));
    }
    return v / 6.0;
}

double RenderMesh::area() const {
    double a = 0.0;
    for (const auto& t : triangles) {
        const Vec3& p = vertices[static_cast<std::size_t>(t[0])];
        a += 0.5 * (vertices[static_cast<std::size_t>(t[1])] - p)
                       .cross(vertices[static_cast<std::size_t>(t[2])] - p)
                       .norm();
    }
    return a;
}

Eigen::AlignedBox3d RenderMesh::bounds() const {
    Eigen::AlignedBox3d b;
    for (const Vec3& v : vertices)
        b.extend(v);
    return b;
}

std::vector<Vec3> RenderMesh::vertexNormals() const {
    std::vector<Vec3> n(vertices.size(), Vec3::Zero());
    for (const auto& t : triangles) {
        const Vec3& a = vertices[static_cast<std::size_t>(t[0])];
        const Vec3 face = (vertices[static_cast<std::size_t>(t[1])] - a)
                              .cross(vertices[static_cast<std::size_t>(t[2])] - a);
        for (int k : t)
            n[static_cast<std::size_t>(k)] += face;
    }
    for (Vec3& v : n) {
        const double len = v.norm();
        v = len > 0 ? Vec3(v / len) : Vec3(Vec3::UnitY());
    }
    return n;
}

}  // namespace handson
