// The hand script file format (TaskScript.h): reading and checking a script's actions, each
// refused with its file, line and field. Compiling against a scene is TaskScriptCompile.cpp,
// the frame stream TaskScriptStream.cpp.

#include <handson/scenes/TaskScript.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "JsonReader.h"

namespace handson {
namespace {

using detail::Reader;

// an action lasts at most an hour: a longer one is a typo, and no task waits for it
double scriptSeconds(const Reader& r, const JsonValue& v, const std::string& field) {
    return r.atMost(v, field, r.positive(v, field, "s"), kMaxActionSeconds, "s");
}

// A unit direction (version 2): three numbers, not all zero.
Vec3 direction(const Reader& r, const JsonValue& v, const std::string& field) {
    const Vec3 d = r.vec3(v, field, "a direction (x, y, z)", scene_limits::kMaxPosition);
    if (d.norm() < 1e-6) r.fail(v, field, "expected a direction, got a zero vector");
    return d.normalized();
}

ScriptAction action(const Reader& r, const JsonValue& given, const std::string& field,
                    int version) {
    const bool v2 = version >= 2;
    r.object(given, field);
    // "hand" (version 2) belongs to every action: read it here, check the rest per action
    JsonValue v = given;
    std::optional<ScriptHand> hand;
    if (v2) {
        if (const JsonValue* h = given.find("hand")) {
            const std::string which = r.string(*h, field + ".hand");
            if (which != "left" && which != "right" && which != "both")
                r.fail(*h, field + ".hand", "expected \"left\", \"right\" or \"both\"");
            hand = which == "left"    ? ScriptHand::Left
                   : which == "right" ? ScriptHand::Right
                                      : ScriptHand::Both;
        }
        v.object.erase(std::remove_if(v.object.begin(), v.object.end(),
                                      [](const auto& kv) { return kv.first == "hand"; }),
                       v.object.end());
    }
    const std::string kind = r.string(r.require(v, "do", field), field + ".do");
    ScriptAction a;
    a.line = v.line;
    a.column = v.column;
    a.hand = hand;
    auto seconds = [&]() {
        if (const JsonValue* s = v.find("seconds"))
            a.seconds = scriptSeconds(r, *s, field + ".seconds");
    };
    if (kind == "wait") {
        r.onlyKeys(v, field, {"do", "seconds"});
        a.kind = ScriptAction::Kind::Wait;
        a.seconds = scriptSeconds(r, r.require(v, "seconds", field), field + ".seconds");
    } else if (kind == "reach") {
        if (v2) {
            r.onlyKeys(v, field, {"do", "part", "seconds", "depth_mm", "grip", "power", "palms"});
        } else {
            r.onlyKeys(v, field, {"do", "part", "seconds", "depth_mm", "grip"});
        }
        a.kind = ScriptAction::Kind::Reach;
        if (const JsonValue* pw = v.find("power")) {
            // the whole hand round a bar: its axis, a point on it and its diameter, or the
            // part's bounds say
            const std::string pf = field + ".power";
            r.object(*pw, pf);
            r.onlyKeys(*pw, pf, {"axis", "at", "diameter_mm"});
            if (v.find("grip") || v.find("depth_mm")) {
                r.fail(*pw, pf,
                       "a power grasp wraps the fingers round a bar: \"grip\" and \"depth_mm\" "
                       "say where a pinch goes, not with \"power\"");
            }
            a.power = true;
            if (const JsonValue* x = pw->find("axis")) {
                a.barAxis = direction(r, *x, pf + ".axis");
                if (std::abs(a.barAxis->y()) > 0.9)
                    r.fail(*x, pf + ".axis",
                           "the palm comes down on the bar from above: a bar standing upright "
                           "is not taken this way");
            }
            if (const JsonValue* at = pw->find("at"))
                a.gripAt =
                    r.vec3(*at, pf + ".at", "m, in the part's frame", scene_limits::kMaxDimension);
            if (const JsonValue* d = pw->find("diameter_mm"))
                a.barDiameter = r.atMost(*d, pf + ".diameter_mm",
                                         r.positive(*d, pf + ".diameter_mm", "mm"), 1000.0, "mm") *
                                1e-3;
        }
        if (const JsonValue* pm = v.find("palms")) {
            // two palms pressing the part between them: along which direction, through where
            const std::string pf = field + ".palms";
            r.object(*pm, pf);
            r.onlyKeys(*pm, pf, {"across", "at"});
            if (v.find("grip") || v.find("power")) {
                r.fail(*pm, pf,
                       "\"palms\" is two hands pressing the part between them: not with "
                       "\"grip\" or \"power\"");
            }
            const JsonValue& x = r.require(*pm, "across", pf);
            a.palmsAcross = direction(r, x, pf + ".across");
            if (std::abs(a.palmsAcross->y()) > 0.3) {
                r.fail(x, pf + ".across",
                       "the palms press on the part's sides: a horizontal direction");
            }
            a.palmsAcross->y() = 0.0;
            a.palmsAcross->normalize();
            if (const JsonValue* at = pm->find("at"))
                a.palmsAt =
                    r.vec3(*at, pf + ".at", "m, in the part's frame", scene_limits::kMaxDimension);
        }
        a.part = r.id(r.require(v, "part", field), field + ".part");
        seconds();
        if (const JsonValue* d = v.find("depth_mm"))
            a.depth = r.atMost(*d, field + ".depth_mm", r.positive(*d, field + ".depth_mm", "mm"),
                               1000.0, "mm") *
                      1e-3;
        if (const JsonValue* g = v.find("grip")) {
            const std::string gf = field + ".grip";
            r.object(*g, gf);
            if (v2) {
                r.onlyKeys(*g, gf, {"at", "width_mm", "across", "palm_facing"});
            } else {
                r.onlyKeys(*g, gf, {"at", "width_mm", "across"});
            }
            a.gripAt = r.vec3(r.require(*g, "at", gf), gf + ".at", "m, in the part's frame",
                              scene_limits::kMaxDimension);
            const JsonValue& width = r.require(*g, "width_mm", gf);
            a.gripWidth = r.atMost(width, gf + ".width_mm",
                                   r.positive(width, gf + ".width_mm", "mm"), 1000.0, "mm") *
                          1e-3;
            if (const JsonValue* x = g->find("across")) {
                if (v2 && x->isArray()) {
                    a.acrossAxis = direction(r, *x, gf + ".across");
                } else if (x->isArray()) {
                    r.fail(*x, gf + ".across",
                           "expected \"x\" or \"z\" (a direction needs version 2)");
                } else {
                    const std::string axis = r.string(*x, gf + ".across");
                    if (axis != "x" && axis != "z")
                        r.fail(*x, gf + ".across",
                               v2 ? "expected \"x\", \"z\" or a direction [x, y, z]"
                                  : "expected \"x\" or \"z\" (a direction needs version 2)");
                    a.across = axis[0];
                }
            }
            if (const JsonValue* f = g->find("palm_facing")) {
                a.palmFacing = direction(r, *f, gf + ".palm_facing");
                const Vec3 across = a.acrossAxis ? *a.acrossAxis
                                    : a.across
                                        ? Vec3(*a.across == 'x' ? Vec3::UnitX() : Vec3::UnitZ())
                                        : Vec3(Vec3::UnitY());
                if (std::abs(across.dot(*a.palmFacing)) > 0.9)
                    r.fail(*f, gf + ".palm_facing",
                           "the palm must face across the pinch, not along it");
            }
            if (a.acrossAxis && !a.palmFacing && std::abs(a.acrossAxis->y()) > 0.9) {
                r.fail(*g->find("across"), gf + ".across",
                       "a vertical pinch needs \"palm_facing\" (the palm cannot face down)");
            }
        }
    } else if (kind == "grasp") {
        r.onlyKeys(v, field, {"do", "seconds", "lift_mm"});
        a.kind = ScriptAction::Kind::Grasp;
        seconds();
        if (const JsonValue* l = v.find("lift_mm"))
            a.lift = r.between(*l, field + ".lift_mm", 0.0, 500.0, "mm") * 1e-3;
    } else if (kind == "carry") {
        r.onlyKeys(v, field, {"do", "target", "seconds"});
        a.kind = ScriptAction::Kind::Carry;
        a.target = r.id(r.require(v, "target", field), field + ".target");
        seconds();
    } else if (kind == "turn") {
        if (v2) {
            r.onlyKeys(v, field, {"do", "degrees", "seconds", "axis", "about"});
            if (const JsonValue* x = v.find("axis")) a.turnAxis = direction(r, *x, field + ".axis");
        } else {
            r.onlyKeys(v, field, {"do", "degrees", "seconds", "about"});
        }
        if (const JsonValue* x = v.find("about")) a.about = r.id(*x, field + ".about");
        a.kind = ScriptAction::Kind::Turn;
        a.degrees = r.between(r.require(v, "degrees", field), field + ".degrees", -3600.0, 3600.0,
                              "degrees");
        seconds();
    } else if (kind == "release") {
        r.onlyKeys(v, field, {"do", "seconds"});
        a.kind = ScriptAction::Kind::Release;
        seconds();
    } else if (kind == "pose") {
        r.onlyKeys(v, field, {"do", "palm", "grip", "pinch", "seconds"});
        a.kind = ScriptAction::Kind::Pose;
        a.palm = r.pose(r.require(v, "palm", field), field + ".palm");
        auto unit = [&](const char* key, double& out) {
            if (const JsonValue* g = v.find(key)) {
                out = r.number(*g, field + "." + key, "a number from 0 to 1");
                if (out < 0.0 || out > 1.0)
                    r.fail(*g, field + "." + key, "expected a number from 0 to 1");
            }
        };
        unit("grip", a.grip);
        unit("pinch", a.pinch);
        a.seconds = scriptSeconds(r, r.require(v, "seconds", field), field + ".seconds");
    } else {
        r.fail(v, field + ".do",
               "unknown action \"" + kind +
                   "\"; expected wait, reach, grasp, carry, turn, release or pose");
    }
    return a;
}

}  // namespace

TaskScriptFile parseTaskScript(const std::string& text, const std::string& file) {
    const JsonValue root = parseJson(text, file);
    const Reader r(file);
    r.object(root, "");
    const JsonValue& format = r.require(root, "format", "");
    if (r.string(format, "format") != "handson-script")
        r.fail(format, "format", "expected \"handson-script\"");
    const JsonValue& version = r.require(root, "version", "");
    const double number = r.number(version, "version", "the format version (1 or 2)");
    if (number != 1.0 && number != 2.0) {
        r.fail(version, "version",
               "unsupported script version; this HandsOn reads versions 1 and 2");
    }
    TaskScriptFile s;
    s.file = file;
    s.version = static_cast<int>(number);
    if (s.version >= 2) {
        r.onlyKeys(
            root, "",
            {"format", "version", "scene", "task", "hand", "rate_hz", "start", "aim", "actions"});
        if (const JsonValue* aim = root.find("aim")) {
            const std::string how = r.string(*aim, "aim");
            if (how != "declared" && how != "settled")
                r.fail(*aim, "aim", "expected \"declared\" or \"settled\"");
            s.aimSettled = how == "settled";
        }
    } else {
        r.onlyKeys(root, "",
                   {"format", "version", "scene", "task", "hand", "rate_hz", "start", "actions"});
    }
    const JsonValue& sceneValue = r.require(root, "scene", "");
    s.scene = r.id(sceneValue, "scene");
    s.sceneAt = {sceneValue.line, sceneValue.column};
    if (const JsonValue* t = root.find("task")) {
        s.task = r.id(*t, "task");
        s.taskAt = {t->line, t->column};
    }
    if (const JsonValue* h = root.find("hand")) {
        const std::string side = r.string(*h, "hand");
        if (s.version >= 2 && side == "both") {
            s.twoHands = true;
        } else if (side != "right" && side != "left") {
            r.fail(*h, "hand",
                   s.version >= 2 ? "expected \"right\", \"left\" or \"both\""
                                  : "expected \"right\" or \"left\" (two hands need version 2)");
        } else {
            s.side = side == "left" ? Side::Left : Side::Right;
        }
    }
    if (const JsonValue* rate = root.find("rate_hz")) {
        s.rate = r.between(*rate, "rate_hz", kMinScriptRate, kMaxScriptRate, "Hz");
    }
    if (const JsonValue* start = root.find("start"))
        s.start = r.vec3(*start, "start", "m", scene_limits::kMaxPosition);
    const JsonValue& actions = r.require(root, "actions", "");
    if (!actions.isArray() || actions.array.empty())
        r.fail(actions, "actions", "expected a non-empty list");
    for (std::size_t i = 0; i < actions.array.size(); ++i) {
        s.actions.push_back(
            action(r, actions.array[i], "actions[" + std::to_string(i) + "]", s.version));
        s.actions.back().index = static_cast<int>(i);
        const ScriptAction& a = s.actions.back();
        if (a.hand && !s.twoHands &&
            *a.hand != (s.side == Side::Left ? ScriptHand::Left : ScriptHand::Right)) {
            r.fail(*actions.array[i].find("hand"), "actions[" + std::to_string(i) + "].hand",
                   "the script moves its " + std::string(s.side == Side::Left ? "left" : "right") +
                       " hand only; \"hand\": \"both\" at the top moves two");
        }
    }
    return s;
}

TaskScriptFile loadTaskScript(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path, 0, 0, "", "no such file, or it cannot be read");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parseTaskScript(buffer.str(), path);
}

}  // namespace handson
