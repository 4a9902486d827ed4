#pragma once
// Typed reads out of located JSON, failing at the value's own line and column (private to the
// scenes library: scene files and hand scripts share it).

#include <handson/core/Math.h>
#include <handson/scenes/Json.h>
#include <handson/scenes/Scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>

namespace handson::detail {

// Reads typed values out of the located JSON, failing at the value's own line and column.
class Reader {
  public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const JsonValue& at, const std::string& field,
                           const std::string& what) const {
        throw SceneError(file_, at.line, at.column, field, what);
    }

    const JsonValue& require(const JsonValue& object, const char* key,
                             const std::string& field) const {
        const JsonValue* v = object.find(key);
        if (!v) fail(object, join(field, key), "missing (required)");
        return *v;
    }

    void onlyKeys(const JsonValue& object, const std::string& field,
                  std::initializer_list<const char*> allowed) const {
        for (const auto& [key, value] : object.object) {
            if (std::find_if(allowed.begin(), allowed.end(),
                             [&](const char* a) { return key == a; }) == allowed.end()) {
                std::string list;
                for (const char* a : allowed)
                    list += std::string(list.empty() ? "" : ", ") + a;
                fail(value, join(field, key), "unknown field; expected one of: " + list);
            }
        }
    }

    const JsonValue& object(const JsonValue& v, const std::string& field) const {
        if (!v.isObject()) fail(v, field, "expected an object, got " + v.typeName());
        return v;
    }

    double number(const JsonValue& v, const std::string& field, const std::string& expected) const {
        if (!v.isNumber()) fail(v, field, "expected " + expected + ", got " + v.typeName());
        return v.number;
    }

    double positive(const JsonValue& v, const std::string& field, const std::string& unit) const {
        const double d = number(v, field, "a positive number (" + unit + ")");
        if (!(d > 0.0)) {
            fail(v, field, "expected a positive number (" + unit + "), got " + text(d));
        }
        return d;
    }

    /// `d` (read from `v`) if it is at most `max`, else a located error.
    double atMost(const JsonValue& v, const std::string& field, double d, double max,
                  const std::string& unit) const {
        if (d > max) {
            fail(v, field, "expected at most " + text(max) + " " + unit + ", got " + text(d));
        }
        return d;
    }

    /// A number in [min, max].
    double between(const JsonValue& v, const std::string& field, double min, double max,
                   const std::string& unit) const {
        const double d = number(v, field, "a number (" + unit + ")");
        if (!(d >= min && d <= max)) {
            fail(v, field,
                 "expected " + text(min) + " to " + text(max) + " " + unit + ", got " + text(d));
        }
        return d;
    }

    std::string string(const JsonValue& v, const std::string& field) const {
        if (!v.isString()) fail(v, field, "expected a string, got " + v.typeName());
        return v.string;
    }

    std::string id(const JsonValue& v, const std::string& field) const {
        const std::string s = string(v, field);
        const bool ok = !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
        });
        if (!ok) {
            fail(v, field,
                 "expected an id (1 to 64 letters, digits, '-', '_' or '.'), got \"" + s + "\"");
        }
        return s;
    }

    bool boolean(const JsonValue& v, const std::string& field) const {
        if (!v.isBool()) fail(v, field, "expected true or false, got " + v.typeName());
        return v.boolean;
    }

    /// Three numbers, each at most `maxAbs` from zero.
    Vec3 vec3(const JsonValue& v, const std::string& field, const std::string& unit,
              double maxAbs = 1e6) const {
        if (!v.isArray() || v.array.size() != 3) {
            fail(v, field, "expected a list of 3 numbers (" + unit + ")");
        }
        Vec3 out;
        for (int i = 0; i < 3; ++i) {
            const JsonValue& e = v.array[static_cast<std::size_t>(i)];
            const std::string f = field + "[" + std::to_string(i) + "]";
            out[i] = number(e, f, "a number (" + unit + ")");
            if (std::abs(out[i]) > maxAbs) {
                fail(e, f,
                     "expected a number from -" + text(maxAbs) + " to " + text(maxAbs) + " (" +
                         unit + "), got " + text(out[i]));
            }
        }
        return out;
    }

    Pose pose(const JsonValue& v, const std::string& field) const {
        object(v, field);
        onlyKeys(v, field, {"position", "rotation_deg"});
        Pose p;
        if (const JsonValue* pos = v.find("position"))
            p.position = vec3(*pos, field + ".position", "m", scene_limits::kMaxPosition);
        if (const JsonValue* rot = v.find("rotation_deg")) {
            const Vec3 r = vec3(*rot, field + ".rotation_deg", "degrees about x, y, z", 3600.0);
            // applied in the order x, then y, then z (about the world axes)
            p.rotation = (Eigen::AngleAxisd(degToRad(r.z()), Vec3::UnitZ()) *
                          Eigen::AngleAxisd(degToRad(r.y()), Vec3::UnitY()) *
                          Eigen::AngleAxisd(degToRad(r.x()), Vec3::UnitX()))
                             .normalized();
        }
        return p;
    }

    std::array<double, 3> colour(const JsonValue& v, const std::string& field) const {
        if (v.isString()) {
            const std::string& s = v.string;
            const bool hex =
                s.size() == 7 && s[0] == '#' && std::all_of(s.begin() + 1, s.end(), [](char c) {
                    return std::isxdigit(static_cast<unsigned char>(c));
                });
            if (!hex) fail(v, field, "expected a colour \"#rrggbb\" or [r, g, b] in 0..1");
            std::array<double, 3> c{};
            for (int i = 0; i < 3; ++i) {
                c[static_cast<std::size_t>(i)] =
                    std::stoi(s.substr(static_cast<std::size_t>(1 + 2 * i), 2), nullptr, 16) /
                    255.0;
            }
            return c;
        }
        if (v.isArray() && v.array.size() == 3) {
            std::array<double, 3> c{};
            for (std::size_t i = 0; i < 3; ++i) {
                c[i] = number(v.array[i], field, "a colour component in 0..1");
                if (c[i] < 0.0 || c[i] > 1.0)
                    fail(v.array[i], field, "a colour component is in 0..1");
            }
            return c;
        }
        fail(v, field, "expected a colour \"#rrggbb\" or [r, g, b] in 0..1");
    }

    static std::string join(const std::string& field, const std::string& key) {
        return field.empty() ? key : field + "." + key;
    }
    static std::string text(double d) {
        std::ostringstream s;
        s << d;
        return s.str();
    }
    const std::string& file() const { return file_; }

  private:
    std::string file_;
};

}  // namespace handson::detail
