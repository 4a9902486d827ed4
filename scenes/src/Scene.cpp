#include <handson/scenes/PartLibrary.h>
#include <handson/scenes/Scene.h>

#include "JsonReader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace handson {
namespace {

using detail::Reader;

namespace lim = scene_limits;

double unitToMetres(const Reader& r, const JsonValue& v, const std::string& field) {
    if (v.isNumber()) {
        return r.atMost(v, field, r.positive(v, field, "metres per file unit"), 1000.0,
                        "metres per file unit");
    }
    const std::string u = r.string(v, field);
    if (u == "m") return 1.0;
    if (u == "cm") return 0.01;
    if (u == "mm") return 0.001;
    if (u == "in") return 0.0254;
    r.fail(v, field,
           "expected a unit: \"m\", \"cm\", \"mm\", \"in\" or metres per unit, got \"" + u + "\"");
}

bool inside(const std::filesystem::path& file, const std::filesystem::path& folder) {
    const auto f = file.lexically_normal();
    const auto d = folder.lexically_normal();
    auto fi = f.begin();
    for (auto di = d.begin(); di != d.end(); ++di, ++fi) {
        if (di->empty()) continue;  // a trailing separator
        if (fi == f.end() || *fi != *di) return false;
    }
    return true;
}

// A mesh path resolves inside the scene's folder or a mesh library folder, links followed: a
// scene file from elsewhere must not read /etc/passwd or a user's private files
std::string resolveMeshPath(const Reader& r, const JsonValue& at, const std::string& field,
                            const std::string& given, const std::filesystem::path& sceneDir) {
    namespace fs = std::filesystem;
    if (given.empty()) r.fail(at, field, "expected a mesh file name");
    std::error_code ec;
    const fs::path base = fs::weakly_canonical(fs::absolute(sceneDir.empty() ? "." : sceneDir), ec);
    fs::path p = given;
    if (p.is_relative()) p = base / p;
    const fs::path real = fs::weakly_canonical(p, ec);
    std::vector<fs::path> allowed{base};
    for (const std::string& folder : meshLibraryFolders())
        allowed.push_back(fs::weakly_canonical(fs::absolute(folder), ec));
    const bool ok = std::any_of(allowed.begin(), allowed.end(),
                                [&](const fs::path& d) { return inside(real, d); });
    if (!ok) {
        r.fail(at, field,
               "the mesh file \"" + given + "\" lies outside the scene's folder " + base.string() +
                   " (and every folder in HANDSON_MESH_PATH): copy it next to the scene");
    }
    if (!fs::is_regular_file(real, ec)) r.fail(at, field, "no such mesh file: " + given);
    return real.string();
}

PartGeometry geometry(const Reader& r, const JsonValue& v, const std::string& field,
                      const std::filesystem::path& sceneDir) {
    r.object(v, field);
    const JsonValue& typeValue = r.require(v, "type", field);
    PartGeometry g;
    g.type = r.string(typeValue, field + ".type");
    if (g.type == "mesh") {
        r.onlyKeys(v, field, {"type", "file", "unit"});
        const JsonValue& fileValue = r.require(v, "file", field);
        const std::string given = r.string(fileValue, field + ".file");
        g.meshFile = resolveMeshPath(r, fileValue, field + ".file", given, sceneDir);
        if (const JsonValue* unit = v.find("unit"))
            g.meshUnit = unitToMetres(r, *unit, field + ".unit");
        return g;
    }
    const ShapeType* type = findShapeType(g.type);
    if (!type) {
        std::string known;
        for (const ShapeType& t : partLibrary())
            known += (known.empty() ? "" : ", ") + t.name;
        r.fail(typeValue, field + ".type",
               "unknown shape \"" + g.type + "\"; known: " + known + ", mesh");
    }
    for (const ShapeParam& p : type->params)
        g.params[p.name] = p.defaultValue;
    for (const auto& [key, value] : v.object) {
        if (key == "type") continue;
        const auto it = std::find_if(type->params.begin(), type->params.end(),
                                     [&](const ShapeParam& p) { return p.name == key; });
        if (it == type->params.end()) {
            std::string list;
            for (const ShapeParam& p : type->params)
                list += (list.empty() ? "" : ", ") + p.name;
            r.fail(value, field + "." + key,
                   "not a parameter of " + g.type + "; it has: " + (list.empty() ? "none" : list));
        }
        const double d = r.positive(value, field + "." + key, it->meaning);
        if (it->integer && std::floor(d) != d) {
            r.fail(value, field + "." + key, "expected a whole number (" + it->meaning + ")");
        }
        // counts, angles and lengths each have their limit
        const bool degrees = key.size() > 4 && key.compare(key.size() - 4, 4, "_deg") == 0;
        r.atMost(value, field + "." + key, d,
                 it->integer ? lim::kMaxCount
                 : degrees   ? 360.0
                             : lim::kMaxDimension,
                 it->integer || degrees ? "(" + it->meaning + ")" : "m (" + it->meaning + ")");
        g.params[key] = d;
    }
    if (const auto problem = checkGeometry(g)) {
        const JsonValue* at = v.find(problem->first);
        r.fail(at ? *at : v, field + "." + problem->first, problem->second);
    }
    return g;
}

// the across-flats size of an ISO 4017 hex head (ISO 272) for a metric diameter in mm
std::optional<double> isoHexAcrossFlats(double diameterMm) {
    constexpr std::array<std::pair<double, double>, 10> sizes = {{{3, 5.5},
                                                                  {4, 7},
                                                                  {5, 8},
                                                                  {6, 10},
                                                                  {8, 13},
                                                                  {10, 16},
                                                                  {12, 18},
                                                                  {14, 21},
                                                                  {16, 24},
                                                                  {20, 30}}};
    for (const auto& [d, s] : sizes) {
        if (std::abs(d - diameterMm) < 1e-9) return s * 1e-3;
    }
    return std::nullopt;
}

FastenerSpec fastener(const Reader& r, const JsonValue& v, const std::string& field,
                      std::string* into, std::string* in, std::optional<double>* fitted) {
    r.object(v, field);
    r.onlyKeys(v, field,
               {"size", "length_mm", "into", "in", "drive", "drive_size_mm", "drive_point_mm",
                "running_torque_nm", "seat_stiffness_nm_per_deg", "breakaway_ratio",
                "capture_radius_mm", "fitted_nm"});
    FastenerSpec f;
    const JsonValue& size = r.require(v, "size", field);
    try {
        f.thread = parseMetricThread(r.string(size, field + ".size"));
    } catch (const std::invalid_argument& e) {
        r.fail(size, field + ".size", e.what());
    }
    const JsonValue& length = r.require(v, "length_mm", field);
    f.threadLength = r.atMost(length, field + ".length_mm",
                              r.positive(length, field + ".length_mm", "mm"), 1000.0, "mm") *
                     1e-3;
    *into = r.id(r.require(v, "into", field), field + ".into");
    if (const JsonValue* c = v.find("in")) *in = r.id(*c, field + ".in");
    if (const JsonValue* d = v.find("drive")) {
        try {
            f.drive = driveFromName(r.string(*d, field + ".drive"));
        } catch (const std::invalid_argument& e) {
            r.fail(*d, field + ".drive", e.what());
        }
    }
    if (const JsonValue* d = v.find("drive_size_mm")) {
        f.driveSize = r.atMost(*d, field + ".drive_size_mm",
                               r.positive(*d, field + ".drive_size_mm", "mm"), 200.0, "mm") *
                      1e-3;
    } else {
        const std::optional<double> hex = isoHexAcrossFlats(f.thread.diameter * 1e3);
        if (f.drive != Drive::Hex || !hex)
            r.fail(v, field + ".drive_size_mm",
                   "missing: give the drive's size (ISO hex heads are known for M3 to M20)");
        f.driveSize = *hex;
    }
    f.drivePoint = Vec3(0.0, 0.003, 0.0);
    if (const JsonValue* d = v.find("drive_point_mm"))
        f.drivePoint = r.vec3(*d, field + ".drive_point_mm", "mm", 1000.0) * 1e-3;
    if (const JsonValue* d = v.find("running_torque_nm"))
        f.runningTorque = r.between(*d, field + ".running_torque_nm", 0.0, 1000.0, "N·m");
    if (const JsonValue* d = v.find("seat_stiffness_nm_per_deg")) {
        f.seatStiffness =
            r.atMost(*d, field + ".seat_stiffness_nm_per_deg",
                     r.positive(*d, field + ".seat_stiffness_nm_per_deg", "N·m per degree"), 1e4,
                     "N·m per degree") /
            degToRad(1.0);
    }
    if (const JsonValue* d = v.find("breakaway_ratio"))
        f.breakawayRatio = r.between(*d, field + ".breakaway_ratio", 0.0, 10.0, "");
    if (const JsonValue* d = v.find("capture_radius_mm")) {
        f.captureRadius = r.atMost(*d, field + ".capture_radius_mm",
                                   r.positive(*d, field + ".capture_radius_mm", "mm"), 50.0, "mm") *
                          1e-3;
    }
    if (const JsonValue* d = v.find("fitted_nm"))
        *fitted = r.between(*d, field + ".fitted_nm", 0.0, 5000.0, "N·m");
    return f;
}

ToolSpec tool(const Reader& r, const JsonValue& v, const std::string& field) {
    r.object(v, field);
    r.onlyKeys(v, field,
               {"kind", "drive", "size_mm", "lever_mm", "drive_point_mm", "drive_axis",
                "setting_nm", "ratchet"});
    ToolSpec t;
    const JsonValue& kind = r.require(v, "kind", field);
    try {
        t.kind = toolKindFromName(r.string(kind, field + ".kind"));
    } catch (const std::invalid_argument& e) {
        r.fail(kind, field + ".kind", e.what());
    }
    if (const JsonValue* d = v.find("drive")) {
        try {
            t.drive = driveFromName(r.string(*d, field + ".drive"));
        } catch (const std::invalid_argument& e) {
            r.fail(*d, field + ".drive", e.what());
        }
    }
    const JsonValue& size = r.require(v, "size_mm", field);
    t.size = r.atMost(size, field + ".size_mm", r.positive(size, field + ".size_mm", "mm"), 200.0,
                      "mm") *
             1e-3;
    const JsonValue& lever = r.require(v, "lever_mm", field);
    t.lever = r.atMost(lever, field + ".lever_mm", r.positive(lever, field + ".lever_mm", "mm"),
                       5000.0, "mm") *
              1e-3;
    if (const JsonValue* d = v.find("drive_point_mm"))
        t.drivePoint = r.vec3(*d, field + ".drive_point_mm", "mm", 5000.0) * 1e-3;
    if (const JsonValue* d = v.find("drive_axis")) {
        t.driveAxis = r.vec3(*d, field + ".drive_axis", "a direction");
        if (!(t.driveAxis.norm() > 1e-9))
            r.fail(*d, field + ".drive_axis", "expected a direction, got zero");
        t.driveAxis.normalize();
    }
    if (t.kind == ToolKind::TorqueWrench) {
        const JsonValue& setting = r.require(v, "setting_nm", field);
        t.setting = r.atMost(setting, field + ".setting_nm",
                             r.positive(setting, field + ".setting_nm", "N·m"), 5000.0, "N·m");
    } else if (const JsonValue* d = v.find("setting_nm")) {
        r.fail(*d, field + ".setting_nm", "only a torque-wrench has a setting");
    }
    if (const JsonValue* d = v.find("ratchet")) {
        const std::string way = r.string(*d, field + ".ratchet");
        if (way != "tighten" && way != "loosen")
            r.fail(*d, field + ".ratchet",
                   "expected \"tighten\" or \"loosen\", got \"" + way + "\"");
        t.ratchetTightens = way == "tighten";
    }
    return t;
}

SceneObject sceneObject(const Reader& r, const JsonValue& v, const std::string& field, bool fixture,
                        const std::filesystem::path& sceneDir) {
    r.object(v, field);
    if (fixture)
        r.onlyKeys(v, field,
                   {"id", "name", "shape", "mass", "density", "friction", "pose", "colour"});
    else
        r.onlyKeys(v, field,
                   {"id", "name", "shape", "mass", "density", "friction", "pose", "colour",
                    "thread", "tool"});
    SceneObject o;
    o.fixture = fixture;
    o.line = v.line;
    o.column = v.column;
    o.field = field;
    o.id = r.id(r.require(v, "id", field), field + ".id");
    o.name = o.id;
    if (const JsonValue* n = v.find("name")) o.name = r.string(*n, field + ".name");
    o.geometry = geometry(r, r.require(v, "shape", field), field + ".shape", sceneDir);
    const JsonValue* mass = v.find("mass");
    const JsonValue* density = v.find("density");
    if (mass && density) r.fail(*density, field + ".density", "give mass or density, not both");
    if (mass) o.mass = r.between(*mass, field + ".mass", lim::kMinMass, lim::kMaxMass, "kg");
    if (density) {
        o.density =
            r.between(*density, field + ".density", lim::kMinDensity, lim::kMaxDensity, "kg/m^3");
    }
    if (!fixture && !mass && !density) {
        r.fail(v, field + ".mass", "missing: a part needs a mass (kg) or a density (kg/m^3)");
    }
    if (const JsonValue* f = v.find("friction")) {
        o.friction = r.number(*f, field + ".friction", "a friction coefficient (0 to 2)");
        if (o.friction < 0.0 || o.friction > 2.0) {
            r.fail(*f, field + ".friction",
                   "expected a friction coefficient from 0 to 2, got " + Reader::text(o.friction));
        }
    }
    if (const JsonValue* p = v.find("pose")) o.pose = r.pose(*p, field + ".pose");
    if (const JsonValue* c = v.find("colour")) o.colour = r.colour(*c, field + ".colour");
    const JsonValue* threadValue = v.find("thread");
    const JsonValue* toolValue = v.find("tool");
    if (threadValue && toolValue)
        r.fail(*toolValue, field + ".tool", "a part is a fastener or a tool, not both");
    if (threadValue)
        o.thread = fastener(r, *threadValue, field + ".thread", &o.threadInto, &o.threadIn,
                            &o.threadFitted);
    if (toolValue) o.tool = tool(r, *toolValue, field + ".tool");
    return o;
}

Target target(const Reader& r, const JsonValue& v, const std::string& field) {
    r.object(v, field);
    r.onlyKeys(v, field,
               {"id", "pose", "tolerance_mm", "angle_tolerance_deg", "insertion_axis", "snap"});
    Target t;
    t.id = r.id(r.require(v, "id", field), field + ".id");
    t.pose = r.pose(r.require(v, "pose", field), field + ".pose");
    const JsonValue& tolerance = r.require(v, "tolerance_mm", field);
    t.positionTolerance =
        r.atMost(tolerance, field + ".tolerance_mm",
                 r.positive(tolerance, field + ".tolerance_mm", "mm"), lim::kMaxToleranceMm, "mm") *
        1e-3;
    if (const JsonValue* a = v.find("angle_tolerance_deg")) {
        t.angleTolerance = degToRad(
            r.atMost(*a, field + ".angle_tolerance_deg",
                     r.positive(*a, field + ".angle_tolerance_deg", "degrees"), 180.0, "degrees"));
    }
    if (const JsonValue* axis = v.find("insertion_axis")) {
        const Vec3 a = r.vec3(*axis, field + ".insertion_axis", "a direction");
        if (a.norm() < 1e-9)
            r.fail(*axis, field + ".insertion_axis", "expected a non-zero direction");
        t.insertionAxis = a.normalized();
    }
    if (const JsonValue* s = v.find("snap")) t.snap = r.boolean(*s, field + ".snap");
    return t;
}

// Texts in other languages: {"zh-CN": "..."}, each key a language tag (RFC 5646: "zh",
// "zh-CN", "pt-BR"), each text non-empty.
std::map<std::string, std::string> translations(const Reader& r, const JsonValue& v,
                                                const std::string& field) {
    r.object(v, field);
    std::map<std::string, std::string> out;
    for (const auto& [tag, text] : v.object) {
        const std::string f = field + "." + tag;
        bool ok = tag.size() >= 2 && tag.size() <= 35;
        std::size_t part = 0;
        for (std::size_t i = 0; i < tag.size() && ok; ++i) {
            const char c = tag[i];
            if (c == '-') {
                ok = part > 0;
                part = 0;
                continue;
            }
            const bool alnum =
                (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (i > 1 && c >= '0' && c <= '9');
            ok = alnum && ++part <= 8;
        }
        if (!ok || part == 0)
            r.fail(text, f, "expected a language tag such as \"zh-CN\" as the key");
        out[tag] = r.string(text, f);
        if (out[tag].empty()) r.fail(text, f, "expected a text");
    }
    return out;
}

Task task(const Reader& r, const JsonValue& v, const std::string& field,
          const SceneDescription& scene) {
    r.object(v, field);
    r.onlyKeys(v, field, {"id", "title", "titles", "time_limit_s", "steps"});
    Task t;
    t.id = r.id(r.require(v, "id", field), field + ".id");
    t.title = t.id;
    if (const JsonValue* title = v.find("title")) t.title = r.string(*title, field + ".title");
    if (const JsonValue* titles = v.find("titles"))
        t.titles = translations(r, *titles, field + ".titles");
    const JsonValue& limit = r.require(v, "time_limit_s", field);
    t.timeLimit =
        r.atMost(limit, field + ".time_limit_s", r.positive(limit, field + ".time_limit_s", "s"),
                 lim::kMaxTimeLimit, "s");
    const JsonValue& steps = r.require(v, "steps", field);
    if (!steps.isArray() || steps.array.empty()) {
        r.fail(steps, field + ".steps", "expected a non-empty list of steps");
    }
    std::vector<const JsonValue*> afterValues;
    for (std::size_t i = 0; i < steps.array.size(); ++i) {
        const JsonValue& s = steps.array[i];
        const std::string sf = field + ".steps[" + std::to_string(i) + "]";
        r.object(s, sf);
        r.onlyKeys(s, sf,
                   {"id", "instruction", "instructions", "part", "target", "action",
                    "remove_distance_mm", "after", "torque_nm", "tolerance_percent", "tool"});
        TaskStep step;
        const JsonValue& idValue = r.require(s, "id", sf);
        step.id = r.id(idValue, sf + ".id");
        for (const TaskStep& other : t.steps) {
            if (other.id == step.id)
                r.fail(idValue, sf + ".id", "duplicate step id \"" + step.id + "\"");
        }
        step.instruction = r.string(r.require(s, "instruction", sf), sf + ".instruction");
        if (step.instruction.empty())
            r.fail(s, sf + ".instruction", "expected an instruction text");
        if (const JsonValue* more = s.find("instructions"))
            step.instructions = translations(r, *more, sf + ".instructions");
        const JsonValue& partValue = r.require(s, "part", sf);
        step.part = r.id(partValue, sf + ".part");
        if (!scene.part(step.part)) {
            const bool isFixture =
                std::any_of(scene.fixtures.begin(), scene.fixtures.end(),
                            [&](const SceneObject& f) { return f.id == step.part; });
            r.fail(partValue, sf + ".part",
                   isFixture ? "\"" + step.part + "\" is a fixture, which does not move"
                             : "no part with id \"" + step.part + "\" in this scene");
        }
        const JsonValue* targetValue = s.find("target");
        const JsonValue* actionValue = s.find("action");
        if (targetValue && actionValue) {
            r.fail(*actionValue, sf + ".action", "give a target or an action, not both");
        }
        if (targetValue) {
            step.target = r.id(*targetValue, sf + ".target");
            if (!scene.target(step.target)) {
                r.fail(*targetValue, sf + ".target", "no target with id \"" + step.target + "\"");
            }
        } else if (actionValue) {
            const std::string a = r.string(*actionValue, sf + ".action");
            bool known = false;
            for (StepAction k : {StepAction::Remove, StepAction::Thread, StepAction::Tighten,
                                 StepAction::Loosen}) {
                if (a == stepActionName(k)) {
                    step.action = k;
                    known = true;
                }
            }
            if (!known)
                r.fail(*actionValue, sf + ".action",
                       "expected \"remove\", \"thread\", \"tighten\" or \"loosen\", got \"" + a +
                           "\"");
            const SceneObject* part = scene.part(step.part);
            if (step.action != StepAction::Remove && part && !part->thread)
                r.fail(
                    *actionValue, sf + ".action",
                    "\"" + a + "\" needs a threaded part; \"" + step.part + "\" has no \"thread\"");
            if (step.action == StepAction::Tighten) {
                const JsonValue& torque = r.require(s, "torque_nm", sf);
                step.torque = r.atMost(torque, sf + ".torque_nm",
                                       r.positive(torque, sf + ".torque_nm", "N·m"), 5000.0, "N·m");
                if (const JsonValue* tol = s.find("tolerance_percent"))
                    step.torqueTolerance =
                        r.between(*tol, sf + ".tolerance_percent", 0.0, 100.0, "%") / 100.0;
            }
            for (const char* only : {"torque_nm", "tolerance_percent"}) {
                const JsonValue* x = s.find(only);
                if (x && step.action != StepAction::Tighten)
                    r.fail(*x, sf + "." + only, "only a \"tighten\" step has a torque");
            }
            if (const JsonValue* tl = s.find("tool")) {
                if (step.action != StepAction::Tighten && step.action != StepAction::Loosen)
                    r.fail(*tl, sf + ".tool", "only \"tighten\" and \"loosen\" steps name a tool");
                try {
                    step.tool = toolKindFromName(r.string(*tl, sf + ".tool"));
                } catch (const std::invalid_argument& e) {
                    r.fail(*tl, sf + ".tool", e.what());
                }
            }
            if (const JsonValue* d = s.find("remove_distance_mm")) {
                step.removeDistance =
                    r.atMost(*d, sf + ".remove_distance_mm",
                             r.positive(*d, sf + ".remove_distance_mm", "mm"), 1e4, "mm") *
                    1e-3;
            }
        } else {
            r.fail(s, sf + ".target", "missing: a step needs a target or an action");
        }
        const JsonValue* after = s.find("after");
        afterValues.push_back(after);
        if (after) {
            if (!after->isArray()) r.fail(*after, sf + ".after", "expected a list of step ids");
            for (const JsonValue& a : after->array)
                step.after.push_back(r.id(a, sf + ".after"));
        }
        t.steps.push_back(std::move(step));
    }
    // every "after" names a step of this task, and the order has no cycle
    for (std::size_t i = 0; i < t.steps.size(); ++i) {
        for (std::size_t k = 0; k < t.steps[i].after.size(); ++k) {
            const std::string& a = t.steps[i].after[k];
            const std::string sf = field + ".steps[" + std::to_string(i) + "].after";
            if (std::none_of(t.steps.begin(), t.steps.end(),
                             [&](const TaskStep& s) { return s.id == a; })) {
                r.fail(afterValues[i]->array[k], sf, "no step with id \"" + a + "\" in this task");
            }
            if (a == t.steps[i].id)
                r.fail(afterValues[i]->array[k], sf, "a step cannot come after itself");
        }
    }
    std::map<std::string, int> state;  // 0 unvisited, 1 on the path, 2 done
    std::vector<std::string> path;
    std::function<void(std::size_t)> visit = [&](std::size_t i) {
        const TaskStep& s = t.steps[i];
        state[s.id] = 1;
        path.push_back(s.id);
        for (std::size_t k = 0; k < s.after.size(); ++k) {
            const auto j = static_cast<std::size_t>(
                std::find_if(t.steps.begin(), t.steps.end(),
                             [&](const TaskStep& o) { return o.id == s.after[k]; }) -
                t.steps.begin());
            if (state[s.after[k]] == 1) {
                std::string cycle;
                const auto from = std::find(path.begin(), path.end(), s.after[k]);
                for (auto it = from; it != path.end(); ++it)
                    cycle += *it + " -> ";
                cycle += s.after[k];
                r.fail(afterValues[i]->array[k], field + ".steps[" + std::to_string(i) + "].after",
                       "the step order has a cycle: " + cycle);
            }
            if (state[s.after[k]] == 0) visit(j);
        }
        path.pop_back();
        state[s.id] = 2;
    };
    for (std::size_t i = 0; i < t.steps.size(); ++i)
        if (state[t.steps[i].id] == 0) visit(i);
    return t;
}

}  // namespace

std::vector<std::string> meshLibraryFolders() {
    std::vector<std::string> out;
    const char* env = std::getenv("HANDSON_MESH_PATH");
    if (!env) return out;
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(':', start), list.size());
        if (end > start) out.push_back(list.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

const SceneObject* SceneDescription::part(const std::string& id) const {
    for (const SceneObject& p : parts)
        if (p.id == id) return &p;
    return nullptr;
}
const Target* SceneDescription::target(const std::string& id) const {
    for (const Target& t : targets)
        if (t.id == id) return &t;
    return nullptr;
}
const Task* SceneDescription::task(const std::string& id) const {
    for (const Task& t : tasks)
        if (t.id == id) return &t;
    return nullptr;
}

SceneDescription parseScene(const std::string& text, const std::string& file) {
    const JsonValue root = parseJson(text, file);
    const Reader r(file);
    r.object(root, "");
    r.onlyKeys(root, "",
               {"format", "version", "name", "title", "description", "camera", "bench", "parts",
                "fixtures", "targets", "tasks"});
    const JsonValue& format = r.require(root, "format", "");
    if (r.string(format, "format") != kSceneFormatName) {
        r.fail(format, "format", std::string("expected \"") + kSceneFormatName + "\"");
    }
    const JsonValue& version = r.require(root, "version", "");
    const double ver = r.number(version, "version", "the format version (1)");
    if (ver != kSceneFormatVersion) {
        r.fail(version, "version",
               "unsupported format version " + Reader::text(ver) + "; this HandsOn reads version " +
                   std::to_string(kSceneFormatVersion));
    }
    SceneDescription scene;
    scene.file = file;
    scene.name = r.id(r.require(root, "name", ""), "name");
    scene.title = scene.name;
    if (const JsonValue* t = root.find("title")) scene.title = r.string(*t, "title");
    if (const JsonValue* d = root.find("description"))
        scene.description = r.string(*d, "description");
    if (const JsonValue* c = root.find("camera")) {
        r.object(*c, "camera");
        r.onlyKeys(*c, "camera", {"eye", "target"});
        if (const JsonValue* e = c->find("eye"))
            scene.camera.eye = r.vec3(*e, "camera.eye", "m", 1000.0);
        if (const JsonValue* t = c->find("target"))
            scene.camera.target = r.vec3(*t, "camera.target", "m", 1000.0);
    }
    if (const JsonValue* b = root.find("bench")) {
        if (b->isBool()) {
            scene.bench = b->boolean;
        } else {
            r.object(*b, "bench");
            r.onlyKeys(*b, "bench", {"size"});
            if (const JsonValue* s = b->find("size")) {
                scene.benchSize = r.vec3(*s, "bench.size", "m", lim::kMaxBenchSize);
                for (int i = 0; i < 3; ++i) {
                    if (!(scene.benchSize[i] > 0.0))
                        r.fail(*s, "bench.size", "expected positive sizes (m)");
                }
            }
        }
    }
    const std::filesystem::path dir = std::filesystem::path(file).parent_path();
    std::set<std::string> objectIds;
    auto objects = [&](const char* key, bool fixture, std::vector<SceneObject>& out) {
        const JsonValue* list = root.find(key);
        if (!list) return;
        if (!list->isArray()) r.fail(*list, key, "expected a list");
        if (objectIds.size() + list->array.size() > lim::kMaxObjects) {
            r.fail(*list, key,
                   "a scene holds at most " + std::to_string(lim::kMaxObjects) +
                       " parts and fixtures together; this one has " +
                       std::to_string(objectIds.size() + list->array.size()));
        }
        for (std::size_t i = 0; i < list->array.size(); ++i) {
            const std::string f = std::string(key) + "[" + std::to_string(i) + "]";
            SceneObject o = sceneObject(r, list->array[i], f, fixture, dir);
            if (!objectIds.insert(o.id).second) {
                r.fail(*list->array[i].find("id"), f + ".id",
                       "duplicate id \"" + o.id + "\" (part and fixture ids are one namespace)");
            }
            out.push_back(std::move(o));
        }
    };
    objects("parts", false, scene.parts);
    objects("fixtures", true, scene.fixtures);
    if (const JsonValue* list = root.find("targets")) {
        if (!list->isArray()) r.fail(*list, "targets", "expected a list");
        std::set<std::string> ids;
        for (std::size_t i = 0; i < list->array.size(); ++i) {
            const std::string f = "targets[" + std::to_string(i) + "]";
            Target t = target(r, list->array[i], f);
            if (!ids.insert(t.id).second) {
                r.fail(*list->array[i].find("id"), f + ".id",
                       "duplicate target id \"" + t.id + "\"");
            }
            scene.targets.push_back(std::move(t));
        }
    }
    // a fastener's feature is a target; the hole is cut in a part or fixture
    if (const JsonValue* list = root.find("parts")) {
        for (std::size_t i = 0; i < scene.parts.size(); ++i) {
            const SceneObject& o = scene.parts[i];
            if (!o.thread) continue;
            const JsonValue& tv = *list->array[i].find("thread");
            const std::string f = o.field + ".thread";
            const Target* into = scene.target(o.threadInto);
            if (!into)
                r.fail(*tv.find("into"), f + ".into", "no target with id \"" + o.threadInto + "\"");
            if (o.threadFitted) {
                // in service: it stands seated in its feature, where the scene puts it
                const double off = (o.pose.position - into->pose.position).norm();
                const double tilt = std::acos(std::clamp(
                    (o.pose.rotation * Vec3::UnitY()).dot(into->pose.rotation * Vec3::UnitY()),
                    -1.0, 1.0));
                if (off > 0.001 || tilt > degToRad(2.0)) {
                    char what[160];
                    std::snprintf(what, sizeof what,
                                  "a fitted fastener stands seated in its feature: its pose is "
                                  "%.1f mm and %.1f degrees from target \"%s\"'s",
                                  off * 1e3, radToDeg(tilt), o.threadInto.c_str());
                    r.fail(*tv.find("fitted_nm"), f + ".fitted_nm", what);
                }
            }
            if (!o.threadIn.empty() && !objectIds.count(o.threadIn))
                r.fail(*tv.find("in"), f + ".in",
                       "no part or fixture with id \"" + o.threadIn + "\"");
            if (o.threadIn == o.id)
                r.fail(*tv.find("in"), f + ".in", "a fastener is not cut in itself");
        }
    }
    if (const JsonValue* list = root.find("tasks")) {
        if (!list->isArray()) r.fail(*list, "tasks", "expected a list");
        std::set<std::string> ids;
        for (std::size_t i = 0; i < list->array.size(); ++i) {
            const std::string f = "tasks[" + std::to_string(i) + "]";
            Task t = task(r, list->array[i], f, scene);
            if (!ids.insert(t.id).second) {
                r.fail(*list->array[i].find("id"), f + ".id", "duplicate task id \"" + t.id + "\"");
            }
            scene.tasks.push_back(std::move(t));
        }
    }
    return scene;
}

SceneDescription loadScene(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw SceneError(path, 0, 0, "", "no such file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path, 0, 0, "", "cannot open");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
        throw SceneError(path, 0, 0, "", "the file is empty");
    }
    return parseScene(text, path);
}

}  // namespace handson
