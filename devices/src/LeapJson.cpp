#include <handson/core/PrintableText.h>
#include <handson/devices/LeapJson.h>

#include <nlohmann/json.hpp>

#include <limits>

namespace handson {
namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Any number-ish value: numbers as they are; null, "undefined", "NaN" and other junk as NaN.
double number(const json& v) {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) {
        const std::string& s = v.get_ref<const std::string&>();
        if (s == "Infinity" || s == "inf") return std::numeric_limits<double>::infinity();
        if (s == "-Infinity" || s == "-inf") return -std::numeric_limits<double>::infinity();
    }
    return kNaN;
}

std::optional<double> optionalNumber(const json& object, const char* key) {
    const auto it = object.find(key);
    if (it == object.end()) return std::nullopt;
    return number(*it);
}

std::optional<Vec3> optionalVec3(const json& object, const char* key) {
    const auto it = object.find(key);
    if (it == object.end()) return std::nullopt;
    if (!it->is_array() || it->size() != 3) return Vec3::Constant(kNaN);
    return Vec3(number((*it)[0]), number((*it)[1]), number((*it)[2]));
}

int integer(const json& object, const char* key, int fallback) {
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number()) return fallback;
    const double v = it->get<double>();
    if (!std::isfinite(v) || v < std::numeric_limits<int>::min() ||
        v > std::numeric_limits<int>::max()) {
        return fallback;
    }
    return static_cast<int>(v);
}

// Replaces the bare tokens NaN, Infinity and -Infinity (outside strings) with null, which
// JSON has: some trackers write non-finite floats that way.
std::string withNonFiniteTokensAsNull(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            out += c;
            if (c == '\\' && i + 1 < text.size()) {
                out += text[++i];
            } else if (c == '"') {
                inString = false;
            }
            continue;
        }
        if (c == '"') {
            inString = true;
            out += c;
            continue;
        }
        bool replaced = false;
        for (std::string_view token : {"-Infinity", "Infinity", "-NaN", "NaN"}) {
            if (text.substr(i, token.size()) == token) {
                out += "null";
                i += token.size() - 1;
                replaced = true;
                break;
            }
        }
        if (!replaced) out += c;
    }
    return out;
}

LeapParseResult fail(RejectReason reason, std::string detail) {
    LeapParseResult r;
    r.reason = reason;
    r.detail = printable(detail, 160);  // parser messages quote the input's bytes
    return r;
}

}  // namespace

LeapParseResult parseLeapFrame(std::string_view text) {
    json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded()) {
        doc = json::parse(withNonFiniteTokensAsNull(text), nullptr, false);
    }
    if (doc.is_discarded()) {
        try {
            const json reparsed = json::parse(text);  // throws with the position of the error
            (void)reparsed;
        } catch (const json::parse_error& e) {
            return fail(RejectReason::MalformedJson, e.what());
        } catch (const json::out_of_range& e) {
            return fail(RejectReason::NonFiniteValue, e.what());  // a number beyond a double
        }
        return fail(RejectReason::MalformedJson, "not valid JSON");
    }
    if (!doc.is_object()) return fail(RejectReason::NotAFrame, "not a JSON object");
    if (doc.contains("event")) return fail(RejectReason::NotAFrame, "a device event, not a frame");
    const auto hands = doc.find("hands");
    if (hands == doc.end() || !hands->is_array()) {
        return fail(RejectReason::NotAFrame, doc.contains("version")
                                                 ? "the service greeting, not a frame"
                                                 : "no \"hands\" array");
    }
    const auto timestamp = doc.find("timestamp");
    if (timestamp == doc.end() || !timestamp->is_number()) {
        return fail(RejectReason::NotAFrame, "no numeric \"timestamp\"");
    }
    const double ts = timestamp->get<double>();
    if (!std::isfinite(ts)) {
        return fail(RejectReason::NonFiniteValue, "\"timestamp\" is not a finite number");
    }
    // 1e16 us is 317 years: no clock reads more (and differences of such times cannot overflow)
    if (std::abs(ts) > 1.0e16) {
        return fail(RejectReason::TimestampJump, "\"timestamp\" lies beyond any clock");
    }

    LeapFrame frame;
    frame.timestampUs = static_cast<std::int64_t>(ts);
    frame.id = integer(doc, "id", 0);
    for (const json& h : *hands) {
        if (!h.is_object()) continue;  // e.g. "undefined" from the newer bridge
        LeapHand hand;
        hand.id = integer(h, "id", -1);
        if (const auto type = h.find("type"); type != h.end() && type->is_string()) {
            hand.type = type->get<std::string>();
        }
        hand.palmPosition = optionalVec3(h, "palmPosition");
        hand.palmNormal = optionalVec3(h, "palmNormal");
        hand.direction = optionalVec3(h, "direction");
        hand.palmVelocity = optionalVec3(h, "palmVelocity");
        hand.wrist = optionalVec3(h, "wrist");
        hand.grabStrength = optionalNumber(h, "grabStrength");
        hand.pinchStrength = optionalNumber(h, "pinchStrength");
        hand.confidence = optionalNumber(h, "confidence");
        frame.hands.push_back(std::move(hand));
    }
    if (const auto pointables = doc.find("pointables");
        pointables != doc.end() && pointables->is_array()) {
        for (const json& p : *pointables) {
            if (!p.is_object()) continue;
            LeapPointable out;
            out.id = integer(p, "id", -1);
            out.handId = integer(p, "handId", -1);
            if (const auto type = p.find("type"); type != p.end() && type->is_number()) {
                out.type = integer(p, "type", -1);
            }
            if (const auto tool = p.find("tool"); tool != p.end() && tool->is_boolean()) {
                out.tool = tool->get<bool>();
            }
            out.carp = optionalVec3(p, "carpPosition");
            out.mcp = optionalVec3(p, "mcpPosition");
            out.pip = optionalVec3(p, "pipPosition");
            out.dip = optionalVec3(p, "dipPosition");
            out.tip = optionalVec3(p, "tipPosition");
            out.btip = optionalVec3(p, "btipPosition");
            out.width = optionalNumber(p, "width");
            frame.pointables.push_back(std::move(out));
        }
    }
    LeapParseResult r;
    r.frame = std::move(frame);
    return r;
}

}  // namespace handson
