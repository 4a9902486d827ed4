#include <handson/scenes/CadScene.h>
#include <handson/scenes/Json.h>
#include <handson/scenes/Scene.h>

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace handson {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    throw SceneError(where, 0, 0, "", what);
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += ch;
        }
    }
    return out + "\"";
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", std::abs(v) < 1e-12 ? 0.0 : v);
    return buf;
}

std::string vec(const Vec3& v) {
    return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}

// a file name from a product's name: letters, digits, '-' and '_' only
std::string fileStem(const std::string& name) {
    std::string out;
    for (const char ch : name) {
        const auto c = static_cast<unsigned char>(ch);
        out += std::isalnum(c) || ch == '-' || ch == '_' ? ch : '_';
    }
    return out.empty() ? std::string("part") : out;
}

// an id for a part: lower case, '-' between words, unique in the scene
std::string partId(const std::string& name, std::map<std::string, int>& used) {
    std::string id;
    for (const char ch : name) {
        const auto c = static_cast<unsigned char>(ch);
        if (std::isalnum(c)) {
            id += static_cast<char>(std::tolower(c));
        } else if (!id.empty() && id.back() != '-') {
            id += '-';
        }
    }
    while (!id.empty() && id.back() == '-')
        id.pop_back();
    if (id.empty()) id = "part";
    const int n = ++used[id];
    return n == 1 ? id : id + "-" + std::to_string(n);
}

void writeBinaryStl(const fs::path& file, const RenderMesh& m) {
    std::ofstream out(file, std::ios::binary);
    if (!out) fail(file.string(), "cannot be written");
    char header[80] = {};
    std::snprintf(header, sizeof header, "HandsOn CAD import, metres");
    out.write(header, 80);
    const auto count = static_cast<std::uint32_t>(m.triangles.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : m.triangles) {
        const Vec3& a = m.vertices[static_cast<std::size_t>(t[0])];
        const Vec3& b = m.vertices[static_cast<std::size_t>(t[1])];
        const Vec3& c = m.vertices[static_cast<std::size_t>(t[2])];
        Vec3 n = (b - a).cross(c - a);
        if (n.norm() > 0.0) n.normalize();
        float f[12];
        for (int k = 0; k < 3; ++k) {
            f[k] = static_cast<float>(n[k]);
            f[3 + k] = static_cast<float>(a[k]);
            f[6 + k] = static_cast<float>(b[k]);
            f[9 + k] = static_cast<float>(c[k]);
        }
        out.write(reinterpret_cast<const char*>(f), sizeof f);
        const std::uint16_t attribute = 0;
        out.write(reinterpret_cast<const char*>(&attribute), 2);
    }
    if (!out) fail(file.string(), "could not be written whole (disk full?)");
}

bool matchesAny(const std::vector<std::string>& patterns, const CadPart& p) {
    return std::any_of(patterns.begin(), patterns.end(), [&](const std::string& g) {
        return globMatch(g, p.name) || globMatch(g, p.path) || globMatch(g, p.product);
    });
}

// A part as assembled, in the scene's frame, for the removal test: its triangles, its box,
// and points on its skin moved a little inward (so that a tight fit, a bolt modelled as wide as
// its hole, does not count as blocked by the hole's facets)
struct Placed {
    std::vector<Vec3> vertices;
    std::vector<std::array<int, 3>> triangles;
    Eigen::AlignedBox3d box;
    std::vector<Vec3> samples;
};

Placed placed(const RenderMesh& mesh, const Quat& turn, const Vec3& at, const Vec3& centre,
              double inset) {
    Placed p;
    p.triangles = mesh.triangles;
    p.vertices.reserve(mesh.vertices.size());
    for (const Vec3& v : mesh.vertices) {
        p.vertices.push_back(turn * (v - centre) + at);
        p.box.extend(p.vertices.back());
    }
    // points over the whole skin, not only its vertices (a long cylinder's are at its ends):
    // each triangle on a grid of about 4 mm, moved inward along the blend of its corners'
    // normals (at a rim the corners' normals lean both ways: the point moves off both faces)
    std::vector<Vec3> normals = mesh.vertexNormals();
    for (Vec3& nv : normals)
        nv = turn * nv;
    std::vector<Vec3> points;
    for (const auto& t : p.triangles) {
        const auto i0 = static_cast<std::size_t>(t[0]), i1 = static_cast<std::size_t>(t[1]),
                   i2 = static_cast<std::size_t>(t[2]);
        const Vec3& a = p.vertices[i0];
        const Vec3& b = p.vertices[i1];
        const Vec3& c = p.vertices[i2];
        const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
        const int k = std::clamp(static_cast<int>(std::ceil(longest / 0.004)), 1, 24);
        for (int u = 0; u <= k; ++u) {
            for (int v = 0; u + v <= k; ++v) {
                const double fu = (u + 1.0 / 3.0) / (k + 1.0), fv = (v + 1.0 / 3.0) / (k + 1.0);
                Vec3 normal = (1.0 - fu - fv) * normals[i0] + fu * normals[i1] + fv * normals[i2];
                if (normal.norm() > 1e-12) normal.normalize();
                points.push_back(a + fu * (b - a) + fv * (c - a) - inset * normal);
            }
        }
    }
    const std::size_t stride = std::max<std::size_t>(1, points.size() / 1500);
    for (std::size_t k = 0; k < points.size(); k += stride)
        p.samples.push_back(points[k]);
    return p;
}

// whether the ray from `o` along unit `d` meets the box
bool rayMeetsBox(const Vec3& o, const Vec3& d, const Eigen::AlignedBox3d& box) {
    double t0 = 0.0, t1 = 1e30;
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-12) {
            if (o[k] < box.min()[k] || o[k] > box.max()[k]) return false;
            continue;
        }
        double a = (box.min()[k] - o[k]) / d[k], b = (box.max()[k] - o[k]) / d[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1) return false;
    }
    return true;
}

// whether moving `mover` along `d` (for ever) runs into `other` (Moller-Trumbore on its
// triangles; grazing and touching contacts do not count)
bool blocks(const Placed& mover, const Placed& other, const Vec3& d) {
    Eigen::AlignedBox3d swept = mover.box;
    swept.extend(Eigen::AlignedBox3d(mover.box.min() + 10.0 * d, mover.box.max() + 10.0 * d));
    if (!swept.intersects(other.box)) return false;
    for (const Vec3& o : mover.samples) {
        if (!rayMeetsBox(o, d, other.box)) continue;
        for (const auto& t : other.triangles) {
            const Vec3& a = other.vertices[static_cast<std::size_t>(t[0])];
            const Vec3 e1 = other.vertices[static_cast<std::size_t>(t[1])] - a;
            const Vec3 e2 = other.vertices[static_cast<std::size_t>(t[2])] - a;
            const Vec3 h = d.cross(e2);
            const double det = e1.dot(h);
            if (std::abs(det) < 1e-14) continue;
            const Vec3 s = o - a;
            const double u = s.dot(h) / det;
            if (u < 0.0 || u > 1.0) continue;
            const Vec3 q = s.cross(e1);
            const double v = d.dot(q) / det;
            if (v < 0.0 || u + v > 1.0) continue;
            if (e2.dot(q) / det > 1e-5) return true;
        }
    }
    return false;
}

}  // namespace

bool globMatch(const std::string& pattern, const std::string& name) {
    return fnmatch(pattern.c_str(), name.c_str(), FNM_CASEFOLD) == 0;
}

CadSceneWritten writeCadScene(const CadAssembly& a, const CadSceneOptions& options,
                              const std::string& outDir) {
    if (a.parts.empty()) fail(a.file, "no parts to write");
    std::error_code ec;
    const fs::path out = fs::absolute(outDir, ec);
    if (fs::exists(out, ec) && !(fs::is_directory(out, ec) && fs::is_empty(out, ec)))
        fail(out.string(), "exists and is not an empty folder: choose another --out");
    const std::string name = options.name.empty() ? fs::path(a.file).stem().string() : options.name;

    // the assembly's frame to the scene's: Z up turned to Y up
    const Quat up =
        options.zUp ? Quat(Eigen::AngleAxisd(-0.5 * kPi, Vec3::UnitX())) : Quat::Identity();
    const std::size_t n = a.parts.size();
    CadSceneWritten written;
    // each part as assembled (scene frame, before the shift onto the bench): its mesh's centre
    // (what a scene's mesh part is placed by), its turn, and its box about that centre
    std::vector<Vec3> centre(n);
    std::vector<Quat> turn(n);
    std::vector<Eigen::AlignedBox3d> extent(n);
    Eigen::AlignedBox3d box;
    for (std::size_t i = 0; i < n; ++i) {
        const CadPart& p = a.parts[i];
        const Vec3 c = p.mesh->bounds().center();
        turn[i] = (up * p.pose.rotation).normalized();
        centre[i] = up * (p.pose.rotation * c + p.pose.position);
        for (const Vec3& v : p.mesh->vertices)
            extent[i].extend(Vec3(turn[i] * (v - c)));
        box.extend(Eigen::AlignedBox3d(centre[i] + extent[i].min(), centre[i] + extent[i].max()));
    }
    const Vec3 size = box.max() - box.min();
    if (size.maxCoeff() > scene_limits::kMaxDimension)
        fail(a.file, "the assembly is " + num(size.maxCoeff()) +
                         " m across, more than a scene holds (" + num(scene_limits::kMaxDimension) +
                         " m): is its unit right (--unit)?");
    // as assembled: standing on the bench, towards its back
    const Vec3 shift(-box.center().x(), -box.min().y() + 0.001, -box.max().z() - 0.05);

    std::vector<std::string>& notes = written.notes;
    // fixtures: the named ones, or the largest part
    std::vector<bool> fixture(n, false);
    if (!options.allMovable) {
        if (!options.fixtures.empty()) {
            for (std::size_t i = 0; i < n; ++i)
                fixture[i] = matchesAny(options.fixtures, a.parts[i]);
        } else if (n > 1) {
            std::size_t largest = 0;
            for (std::size_t i = 1; i < n; ++i) {
                if (a.parts[i].volume > a.parts[largest].volume) largest = i;
            }
            fixture[largest] = true;
        }
    }

    // The order of assembly, from the geometry: the reverse of a disassembly in which each step
    // takes out a part that can be pulled free along a straight line (up, the world's other
    // axes, or its own) past every part still there and the fixtures; of those free, the one
    // that stands highest. Its insertion axis is that line, reversed. A part goes in after the
    // parts still there when it came out that touch it (what it rests on or passes through).
    // With no part free (interlocked, or meshes that overlap), the highest is taken anyway and
    // the file says so.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < n; ++i) {
        if (!fixture[i]) order.push_back(i);
    }
    std::vector<Vec3> insertion(n, Vec3(0.0, -1.0, 0.0));
    std::vector<std::vector<std::size_t>> after(n);
    const auto top = [&](std::size_t i) { return centre[i].y() + extent[i].max().y(); };
    const auto touching = [&](std::size_t i, std::size_t j) {
        Eigen::AlignedBox3d bi(centre[i] + extent[i].min(), centre[i] + extent[i].max());
        const Eigen::AlignedBox3d bj(centre[j] + extent[j].min(), centre[j] + extent[j].max());
        bi.extend(bi.min() - Vec3::Constant(0.001));
        bi.extend(bi.max() + Vec3::Constant(0.001));
        return bi.intersects(bj);
    };
    constexpr std::size_t kMaxAnalysed = 300;
    if (order.size() <= kMaxAnalysed) {
        std::vector<Placed> shape(n);
        for (std::size_t i = 0; i < n; ++i)
            shape[i] = placed(*a.parts[i].mesh, turn[i], centre[i],
                              a.parts[i].mesh->bounds().center(), 0.0005);
        std::vector<bool> present(n, true);
        std::vector<std::size_t> removal;
        std::vector<std::size_t> left = order;
        while (!left.empty()) {
            std::size_t best = n;
            Vec3 bestDir = Vec3::UnitY();
            for (const std::size_t i : left) {
                std::vector<Vec3> dirs = {Vec3::UnitY(), Vec3::UnitX(),  -Vec3::UnitX(),
                                          Vec3::UnitZ(), -Vec3::UnitZ(), -Vec3::UnitY()};
                for (int k = 0; k < 3; ++k) {
                    dirs.push_back(turn[i] * Vec3::Unit(k));
                    dirs.push_back(-(turn[i] * Vec3::Unit(k)));
                }
                for (const Vec3& d : dirs) {
                    bool free = true;
                    for (std::size_t j = 0; j < n && free; ++j) {
                        if (j != i && present[j] && blocks(shape[i], shape[j], d)) free = false;
                    }
                    if (free) {
                        if (best == n || top(i) > top(best) + 1e-6) {
                            best = i;
                            bestDir = d;
                        }
                        break;
                    }
                }
            }
            if (best == n) {
                best = *std::max_element(
                    left.begin(), left.end(),
                    [&](std::size_t x, std::size_t y) { return top(x) < top(y); });
                notes.push_back(a.parts[best].name +
                                " cannot be pulled free along a straight line: its order is a "
                                "guess (highest first out)");
            }
            present[best] = false;
            insertion[best] = -bestDir;
            for (std::size_t j = 0; j < n; ++j) {
                if (present[j] && !fixture[j] && touching(best, j)) after[best].push_back(j);
            }
            removal.push_back(best);
            left.erase(std::find(left.begin(), left.end(), best));
        }
        order.assign(removal.rbegin(), removal.rend());
    } else {
        // (too many to test pairwise: bottom up)
        std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
            return centre[x].y() + extent[x].min().y() < centre[y].y() + extent[y].min().y() - 1e-6;
        });
        notes.push_back("more than " + std::to_string(kMaxAnalysed) +
                        " movable parts: ordered bottom up, not by removal");
    }

    // the movable parts laid out on the bench in front, in that order, in rows, apart; each
    // turned as it goes in (the target's turn), standing on its lowest point
    const double benchHalfX = 0.5 * std::max(1.6, size.x() + 0.4);
    // (rows as wide as the assembly, at least 70 cm: within reach in front of it)
    const double rowHalf = std::min(benchHalfX - 0.08, std::max(0.35, 0.5 * size.x() + 0.1));
    std::vector<Vec3> laid(n);
    double x = -rowHalf, rowZ = 0.05, rowDepth = 0.0;
    for (const std::size_t i : order) {
        const Vec3 e = extent[i].sizes();
        if (x + e.x() > rowHalf && x > -rowHalf) {
            x = -rowHalf;
            rowZ += rowDepth + 0.03;
            rowDepth = 0.0;
        }
        laid[i] =
            Vec3(x - extent[i].min().x(), -extent[i].min().y() + 0.001, rowZ - extent[i].min().z());
        x += e.x() + 0.03;
        rowDepth = std::max(rowDepth, e.z());
    }
    const double benchDepth = std::max(0.9, 2.0 * std::max(rowZ + rowDepth + 0.1, size.z() + 0.15));
    const Vec3 benchSize(2.0 * benchHalfX, 0.04, benchDepth);
    if (rowZ + rowDepth > scene_limits::kMaxBenchSize / 2.0)
        fail(a.file, "its parts do not fit on a bench laid out in rows");

    // write into a temporary folder beside, renamed into place when all is written
    const fs::path parent = out.parent_path();
    fs::create_directories(parent, ec);
    const fs::path temp = parent / ("." + out.filename().string() + ".importing");
    fs::remove_all(temp, ec);
    if (!fs::create_directories(temp / "meshes", ec))
        fail(temp.string(), "cannot be created: " + ec.message());
    try {
        std::map<const RenderMesh*, std::string> meshFile;
        std::map<std::string, int> stems, ids;
        std::vector<std::string> id(n);
        std::ostringstream parts, fixtures, targets, steps;
        const auto poseJson = [&](const Vec3& position, const Quat& rotation) {
            const Vec3 euler = rotation.toRotationMatrix().eulerAngles(2, 1, 0);  // z, y, x
            return "{\"position\": " + vec(position) + ", \"rotation_deg\": " +
                   vec(Vec3(radToDeg(euler[2]), radToDeg(euler[1]), radToDeg(euler[0]))) + "}";
        };
        for (std::size_t i = 0; i < n; ++i) {
            const CadPart& p = a.parts[i];
            id[i] = partId(p.name, ids);
            auto [it, fresh] = meshFile.emplace(p.mesh.get(), std::string());
            if (fresh) {
                std::string stem = fileStem(p.product);
                const int k = ++stems[stem];
                if (k > 1) stem += "-" + std::to_string(k);
                it->second = "meshes/" + stem + ".stl";
                writeBinaryStl(temp / it->second, *p.mesh);
                ++written.meshFiles;
            }
            double density = options.density;
            for (const auto& [pattern, d] : options.densities) {
                if (globMatch(pattern, p.name) || globMatch(pattern, p.path)) {
                    density = d;
                    break;
                }
            }
            const double mass =
                std::clamp(density * p.volume, scene_limits::kMinMass, scene_limits::kMaxMass);
            const std::array<double, 3> colour =
                p.colour ? *p.colour : std::array<double, 3>{0.62, 0.64, 0.67};
            std::ostringstream e;
            e << "    {\"id\": " << jsonString(id[i]) << ", \"name\": " << jsonString(p.name)
              << ",\n     \"shape\": {\"type\": \"mesh\", \"file\": " << jsonString(it->second)
              << "},";
            if (!fixture[i]) e << " \"mass\": " << num(mass) << ",";
            e << " \"friction\": 0.5,\n     \"pose\": "
              << poseJson(fixture[i] ? Vec3(centre[i] + shift) : laid[i], turn[i])
              << ", \"colour\": [" << num(std::clamp(colour[0], 0.0, 1.0)) << ", "
              << num(std::clamp(colour[1], 0.0, 1.0)) << ", "
              << num(std::clamp(colour[2], 0.0, 1.0)) << "]}";
            std::ostringstream& list = fixture[i] ? fixtures : parts;
            if (list.tellp() > 0) list << ",\n";
            list << e.str();
            if (fixture[i]) {
                ++written.fixtures;
                continue;
            }
            ++written.parts;
            written.totalMass += mass;
            // its target: where it is assembled, snapping in within a quarter of its size
            const double tolerance =
                std::clamp(0.25 * extent[i].sizes().minCoeff(), 0.003, 0.015) * 1000.0;
            if (targets.tellp() > 0) targets << ",\n";
            targets << "    {\"id\": " << jsonString(id[i] + "-place")
                    << ", \"pose\": " << poseJson(centre[i] + shift, turn[i])
                    << ", \"tolerance_mm\": " << num(std::round(tolerance * 10.0) / 10.0)
                    << ", \"angle_tolerance_deg\": 20, \"insertion_axis\": " << vec(insertion[i])
                    << ", \"snap\": true}";
        }
        for (const std::size_t i : order) {
            std::string list;
            for (const std::size_t j : after[i])
                list += (list.empty() ? "" : ", ") + jsonString(id[j]);
            if (steps.tellp() > 0) steps << ",\n";
            steps << "       {\"id\": " << jsonString(id[i]) << ", \"instruction\": "
                  << jsonString("Put the " + a.parts[i].name + " in its place")
                  << ", \"part\": " << jsonString(id[i])
                  << ", \"target\": " << jsonString(id[i] + "-place");
            if (!list.empty()) steps << ", \"after\": [" << list << "]";
            steps << "}";
        }
        const fs::path sceneFile = temp / (fileStem(name) + ".json");
        std::ofstream s(sceneFile);
        if (!s) fail(sceneFile.string(), "cannot be written");
        const std::string title = fs::path(a.file).filename().string();
        s << "{\n  \"format\": \"handson-scene\",\n  \"version\": 1,\n  \"name\": "
          << jsonString(fileStem(name)) << ",\n  \"title\": " << jsonString("Imported: " + title)
          << ",\n  \"description\": "
          << jsonString("Imported from " + title + " (" + a.format +
                        (a.schema.empty() ? "" : ", " + a.schema) + ", " + a.fileUnit +
                        "): " + std::to_string(written.parts) +
                        " movable parts laid out in front, " + std::to_string(written.fixtures) +
                        " fixed where assembled; the task puts each part where it is assembled.")
          << ",\n  \"camera\": {\"eye\": " << vec(Vec3(0.0, 0.45 + size.y(), 0.75))
          << ", \"target\": " << vec(Vec3(0.0, 0.3 * size.y(), -0.05)) << "},\n"
          << "  \"bench\": {\"size\": " << vec(benchSize) << "},\n  \"parts\": [\n"
          << parts.str() << "\n  ],\n  \"fixtures\": [\n"
          << fixtures.str() << "\n  ],\n  \"targets\": [\n"
          << targets.str() << "\n  ],\n  \"tasks\": [\n";
        if (!order.empty()) {
            s << "    {\"id\": \"assemble\", \"title\": " << jsonString("Assemble " + title)
              << ", \"time_limit_s\": " << 60 + 30 * order.size() << ",\n     \"steps\": [\n"
              << steps.str() << "\n     ]}\n";
        }
        s << "  ]\n}\n";
        s.close();
        if (!s) fail(sceneFile.string(), "could not be written whole");
        // the scene reads back (a check of what was written, not of the user's file)
        SceneDescription check = loadScene(sceneFile.string());
        (void)check;
        if (fs::exists(out, ec)) fs::remove(out, ec);  // the empty folder
        fs::rename(temp, out, ec);
        if (ec) fail(out.string(), "cannot be put in place: " + ec.message());
        written.sceneFile = (out / sceneFile.filename()).string();
        written.steps = order.size();
    } catch (...) {
        fs::remove_all(temp, ec);
        throw;
    }
    return written;
}

}  // namespace handson
