#include <handson/devices/HandObjectRecording.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace handson {

namespace {

using nlohmann::json;

// Where each frame of the file begins (the format puts one frame a line): for error messages.
struct Lines {
    std::vector<std::size_t> starts;  // byte offset of each line
    long frameLine0 = 0;              // 1-based line of frame 0, 0 when frames are not a line each

    long lineOf(std::size_t offset) const {
        const auto it = std::upper_bound(starts.begin(), starts.end(), offset);
        return static_cast<long>(it - starts.begin());
    }
};

Lines indexLines(const std::string& text) {
    Lines l;
    l.starts.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') l.starts.push_back(i + 1);
    }
    for (std::size_t k = 0; k < l.starts.size(); ++k) {
        if (text.compare(l.starts[k], 5, "{\"t\":") == 0) {
            l.frameLine0 = static_cast<long>(k) + 1;
            break;
        }
    }
    return l;
}

class Reader {
  public:
    Reader(std::string path, const Lines& lines) : path_(std::move(path)), lines_(lines) {}

    [[noreturn]] void fail(long line, const std::string& field, const std::string& what) const {
        std::ostringstream s;
        s << path_;
        if (line > 0) s << ":" << line;
        s << ": " << field << ": " << what;
        throw RecordingError(s.str());
    }
    long frameLine(std::size_t k) const {
        return lines_.frameLine0 > 0 ? lines_.frameLine0 + static_cast<long>(k) : 0;
    }

    const json& at(const json& j, const char* key, const std::string& field, long line) const {
        if (!j.is_object() || !j.contains(key)) fail(line, field, "missing");
        return j.at(key);
    }
    double number(const json& j, const std::string& field, long line) const {
        if (!j.is_number()) fail(line, field, "not a number");
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(line, field, "not a finite number");
        return v;
    }
    std::string text(const json& j, const std::string& field, long line) const {
        if (!j.is_string()) fail(line, field, "not a string");
        return j.get<std::string>();
    }
    Vec3 vec3(const json& j, const std::string& field, long line) const {
        if (!j.is_array() || j.size() != 3) fail(line, field, "not an array of 3 numbers");
        return {number(j[0], field + "[0]", line), number(j[1], field + "[1]", line),
                number(j[2], field + "[2]", line)};
    }

  private:
    std::string path_;
    const Lines& lines_;
};

// the 1-based line on which top-level key `key` first appears (the format puts one a line, in
// an order where none is named inside an earlier one); 0 when it is not there
long keyLine(const std::string& text, const Lines& lines, const std::string& key) {
    const std::size_t at = text.find("\"" + key + "\":");
    return at == std::string::npos ? 0 : lines.lineOf(at);
}

}  // namespace

Vec3 benchShift(const HandObjectRecording& rec) {
    return Vec3(-rec.tableCentreX, 0.0, -rec.tableCentreZ);
}

std::vector<HandFrame> benchFrames(const HandObjectRecording& rec) {
    const Transform shift(Eigen::Translation3d(benchShift(rec)));
    const bool shifted = !benchShift(rec).isZero(0.0);
    std::vector<HandFrame> frames;
    frames.reserve(rec.frames.size());
    for (std::size_t k = 0; k < rec.frames.size(); ++k) {
        HandFrame f;
        f.timestamp = rec.frames[k].time;
        std::optional<TrackedHand> hand = rec.hand(k).hand;
        if (hand && shifted) hand = transformed(*hand, shift);
        f.hand(rec.side) = std::move(hand);
        frames.push_back(std::move(f));
    }
    return frames;
}

bool isHandObjectRecording(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::string start(256, '\0');
    in.read(start.data(), static_cast<std::streamsize>(start.size()));
    start.resize(static_cast<std::size_t>(in.gcount()));
    return start.find(std::string("\"") + kHandObjectFormatName + "\"") != std::string::npos;
}

HandObjectRecording readHandObjectRecording(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RecordingError(path + ": cannot open the file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    if (text.empty()) throw RecordingError(path + ": the file is empty");
    const Lines lines = indexLines(text);
    Reader r(path, lines);

    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        r.fail(lines.lineOf(e.byte > 0 ? e.byte - 1 : 0), "(json)",
               std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object()) r.fail(1, "(document)", "not a JSON object");
    const auto line = [&](const char* key) { return keyLine(text, lines, key); };

    HandObjectRecording rec;
    rec.path = path;
    const std::string format = r.text(r.at(doc, "format", "format", 1), "format", line("format"));
    if (format != kHandObjectFormatName)
        r.fail(line("format"), "format",
               "\"" + format + "\", not \"" + kHandObjectFormatName + "\"");
    const json& version = r.at(doc, "version", "version", 1);
    if (!version.is_number_integer() || version.get<long>() != kHandObjectFormatVersion)
        r.fail(line("version"), "version",
               "version " + version.dump() + " is not supported (this reader reads version 1)");

    if (doc.contains("source")) {
        const json& s = doc["source"];
        const long l = line("source");
        if (!s.is_object()) r.fail(l, "source", "not an object");
        if (s.contains("dataset")) rec.dataset = r.text(s["dataset"], "source.dataset", l);
        if (s.contains("subject")) rec.subject = r.text(s["subject"], "source.subject", l);
        if (s.contains("sequence")) rec.sequence = r.text(s["sequence"], "source.sequence", l);
    }
    rec.rateHz = r.number(r.at(doc, "rate_hz", "rate_hz", 1), "rate_hz", line("rate_hz"));
    if (!(rec.rateHz > 0.0 && rec.rateHz <= 10000.0))
        r.fail(line("rate_hz"), "rate_hz", "must be above 0 and at most 10000");

    if (doc.contains("world")) {
        const json& w = doc["world"];
        const long l = line("world");
        if (!w.is_object()) r.fail(l, "world", "not an object");
        if (w.contains("units") && r.text(w["units"], "world.units", l) != "m")
            r.fail(l, "world.units", "only metres (\"m\") are read");
        if (w.contains("up")) {
            const Vec3 up = r.vec3(w["up"], "world.up", l);
            if ((up - Vec3::UnitY()).norm() > 1e-9) r.fail(l, "world.up", "only [0,1,0] is read");
        }
        if (w.contains("table_top_y") &&
            std::abs(r.number(w["table_top_y"], "world.table_top_y", l)) > 1e-9)
            r.fail(l, "world.table_top_y", "only 0 is read");
        if (w.contains("table")) {
            const json& t = w["table"];
            if (t.contains("centre")) {
                const json& c = t["centre"];
                if (!c.is_array() || c.size() != 2) r.fail(l, "world.table.centre", "not [x, z]");
                rec.tableCentreX = r.number(c[0], "world.table.centre[0]", l);
                rec.tableCentreZ = r.number(c[1], "world.table.centre[1]", l);
            }
            if (t.contains("size")) {
                const json& c = t["size"];
                if (!c.is_array() || c.size() != 2) r.fail(l, "world.table.size", "not [sx, sz]");
                rec.tableSizeX = r.number(c[0], "world.table.size[0]", l);
                rec.tableSizeZ = r.number(c[1], "world.table.size[1]", l);
                if (!(rec.tableSizeX > 0.01 && rec.tableSizeZ > 0.01 && rec.tableSizeX < 100.0 &&
                      rec.tableSizeZ < 100.0))
                    r.fail(l, "world.table.size", "must be 1 cm to 100 m");
            }
        }
    }

    {
        const long l = line("hand");
        const json& h = r.at(doc, "hand", "hand", 1);
        const std::string side = r.text(r.at(h, "side", "hand.side", l), "hand.side", l);
        if (side == "right") {
            rec.side = Side::Right;
        } else if (side == "left") {
            rec.side = Side::Left;
        } else {
            r.fail(l, "hand.side", "\"" + side + "\" is neither \"left\" nor \"right\"");
        }
        if (h.contains("joints")) {
            const json& names = h["joints"];
            if (!names.is_array() || names.size() != kJoint21Count)
                r.fail(l, "hand.joints", "must name 21 joints");
            static const std::array<const char*, kJoint21Count> expected = {
                "wrist",      "thumb_cmc",  "thumb_mcp", "thumb_ip",   "thumb_tip",  "index_mcp",
                "index_pip",  "index_dip",  "index_tip", "middle_mcp", "middle_pip", "middle_dip",
                "middle_tip", "ring_mcp",   "ring_pip",  "ring_dip",   "ring_tip",   "little_mcp",
                "little_pip", "little_dip", "little_tip"};
            for (std::size_t k = 0; k < expected.size(); ++k) {
                const std::string field = "hand.joints[" + std::to_string(k) + "]";
                if (r.text(names[k], field, l) != expected[k])
                    r.fail(l, field,
                           "\"" + names[k].get<std::string>() + "\", expected \"" + expected[k] +
                               "\" (the MediaPipe order)");
            }
        }
    }

    {
        const long l = line("object");
        const json& o = r.at(doc, "object", "object", 1);
        rec.objectName = r.text(r.at(o, "name", "object.name", l), "object.name", l);
        const std::string mesh = r.text(r.at(o, "mesh", "object.mesh", l), "object.mesh", l);
        if (mesh.empty()) r.fail(l, "object.mesh", "empty");
        const std::filesystem::path meshPath(mesh);
        rec.meshPath = meshPath.is_absolute()
                           ? mesh
                           : (std::filesystem::path(path).parent_path() / meshPath)
                                 .lexically_normal()
                                 .string();
        rec.massKg = r.number(r.at(o, "mass_kg", "object.mass_kg", l), "object.mass_kg", l);
        if (!(rec.massKg > 0.0 && rec.massKg <= 1000.0))
            r.fail(l, "object.mass_kg", "must be above 0 and at most 1000 kg");
    }

    const json& frames = r.at(doc, "frames", "frames", 1);
    if (!frames.is_array()) r.fail(line("frames"), "frames", "not an array");
    if (frames.empty()) r.fail(line("frames"), "frames", "no frames");
    rec.frames.reserve(frames.size());
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const json& f = frames[k];
        const long l = r.frameLine(k);
        const std::string field = "frames[" + std::to_string(k) + "]";
        if (!f.is_object()) r.fail(l, field, "not an object");
        HandObjectFrame out;
        out.time = r.number(r.at(f, "t", field + ".t", l), field + ".t", l);
        if (!rec.frames.empty() && !(out.time > rec.frames.back().time))
            r.fail(l, field + ".t",
                   "does not increase (" + std::to_string(out.time) + " s after " +
                       std::to_string(rec.frames.back().time) + " s)");
        if (!rec.frames.empty() && out.time - rec.frames.back().time > 10.0)
            r.fail(l, field + ".t", "jumps more than 10 s after the frame before");
        const json& joints = r.at(f, "joints", field + ".joints", l);
        if (!joints.is_array() || joints.size() != kJoint21Count)
            r.fail(l, field + ".joints",
                   "must hold 21 points (has " +
                       std::to_string(joints.is_array() ? joints.size() : 0) + ")");
        for (std::size_t j = 0; j < kJoint21Count; ++j) {
            out.joints[j] = r.vec3(joints[j], field + ".joints[" + std::to_string(j) + "]", l);
            if (out.joints[j].norm() > 100.0)
                r.fail(l, field + ".joints[" + std::to_string(j) + "]",
                       "more than 100 m from the origin");
        }
        const json& o = r.at(f, "object", field + ".object", l);
        out.object.position = r.vec3(r.at(o, "position", field + ".object.position", l),
                                     field + ".object.position", l);
        if (out.object.position.norm() > 100.0)
            r.fail(l, field + ".object.position", "more than 100 m from the origin");
        const json& q = r.at(o, "quaternion_wxyz", field + ".object.quaternion_wxyz", l);
        const std::string qf = field + ".object.quaternion_wxyz";
        if (!q.is_array() || q.size() != 4) r.fail(l, qf, "not an array of 4 numbers");
        Quat rotation(r.number(q[0], qf + "[0]", l), r.number(q[1], qf + "[1]", l),
                      r.number(q[2], qf + "[2]", l), r.number(q[3], qf + "[3]", l));
        if (std::abs(rotation.norm() - 1.0) > 1e-3)
            r.fail(l, qf, "not a unit quaternion (|q| = " + std::to_string(rotation.norm()) + ")");
        out.object.rotation = rotation.normalized();
        rec.frames.push_back(out);
    }
    return rec;
}

}  // namespace handson
