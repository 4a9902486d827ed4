#include <handson/core/TimestampGuard.h>
#include <handson/devices/HandObjectRecording.h>
#include <handson/devices/LeapPlayback.h>
#include <handson/devices/Recording.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace handson {
namespace {

using nlohmann::json;

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool blank(const std::string& line) {
    return line.find_first_not_of(" \t\r\n") == std::string::npos;
}

[[noreturn]] void fail(const std::string& where, const std::string& field,
                       const std::string& what) {
    throw RecordingError(where + ": field '" + field + "': " + what);
}

json vec(const Vec3& v) {
    return json::array({v.x(), v.y(), v.z()});
}

double number(const json& v, const std::string& where, const std::string& field) {
    if (!v.is_number()) fail(where, field, "expected a number, got " + std::string(v.type_name()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where, field, "not a finite number");
    return d;
}

const json& member(const json& object, const char* key, const std::string& where,
                   const std::string& field) {
    const auto it = object.find(key);
    if (it == object.end()) fail(where, field.empty() ? key : field + "." + key, "missing");
    return *it;
}

std::vector<double> numbers(const json& v, std::size_t count, const std::string& where,
                            const std::string& field) {
    if (!v.is_array() || v.size() != count) {
        fail(where, field, "expected " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        out.push_back(number(v[i], where, field + "[" + std::to_string(i) + "]"));
    }
    return out;
}

Vec3 vec3(const json& v, const std::string& where, const std::string& field) {
    const auto n = numbers(v, 3, where, field);
    return Vec3(n[0], n[1], n[2]);
}

json handToJson(const TrackedHand& h) {
    json fingers = json::array();
    json widths = json::array();
    for (const FingerJoints& f : h.fingers) {
        json joints = json::array();
        for (const Vec3& j : f.joints) {
            joints.push_back(j.x());
            joints.push_back(j.y());
            joints.push_back(j.z());
        }
        fingers.push_back(std::move(joints));
        widths.push_back(f.width);
    }
    const Quat& q = h.palm.rotation;
    return json{{"id", h.trackerId},
                {"palm", json::array({h.palm.position.x(), h.palm.position.y(), h.palm.position.z(),
                                      q.w(), q.x(), q.y(), q.z()})},
                {"wrist", vec(h.wrist)},
                {"fingers", std::move(fingers)},
                {"widths", std::move(widths)},
                {"metacarpals_tracked", h.metacarpalsTracked},
                {"grab", h.grabStrength},
                {"pinch", h.pinchStrength},
                {"confidence", h.confidence}};
}

TrackedHand handFromJson(const json& j, Side side, const std::string& where,
                         const std::string& field) {
    if (!j.is_object()) fail(where, field, "expected an object");
    TrackedHand h;
    h.side = side;
    const json& id = member(j, "id", where, field);
    if (!id.is_number_integer()) fail(where, field + ".id", "expected an integer");
    h.trackerId = id.get<int>();
    const auto palm = numbers(member(j, "palm", where, field), 7, where, field + ".palm");
    h.palm.position = Vec3(palm[0], palm[1], palm[2]);
    h.palm.rotation = Quat(palm[3], palm[4], palm[5], palm[6]);
    if (std::abs(h.palm.rotation.norm() - 1.0) > 1e-6) {
        fail(where, field + ".palm", "rotation is not a unit quaternion");
    }
    h.wrist = vec3(member(j, "wrist", where, field), where, field + ".wrist");
    const json& fingers = member(j, "fingers", where, field);
    if (!fingers.is_array() || fingers.size() != kFingerCount) {
        fail(where, field + ".fingers", "expected 5 fingers");
    }
    const auto widths =
        numbers(member(j, "widths", where, field), kFingerCount, where, field + ".widths");
    for (int f = 0; f < kFingerCount; ++f) {
        const std::string ff = field + ".fingers[" + std::to_string(f) + "]";
        const auto joints =
            numbers(fingers[static_cast<std::size_t>(f)], 3 * kJointCount, where, ff);
        for (int k = 0; k < kJointCount; ++k) {
            h.joint(f, k) = Vec3(joints[static_cast<std::size_t>(3 * k)],
                                 joints[static_cast<std::size_t>(3 * k + 1)],
                                 joints[static_cast<std::size_t>(3 * k + 2)]);
        }
        h.fingers[static_cast<std::size_t>(f)].width = widths[static_cast<std::size_t>(f)];
    }
    const json& mc = member(j, "metacarpals_tracked", where, field);
    if (!mc.is_boolean()) fail(where, field + ".metacarpals_tracked", "expected true or false");
    h.metacarpalsTracked = mc.get<bool>();
    h.grabStrength = number(member(j, "grab", where, field), where, field + ".grab");
    h.pinchStrength = number(member(j, "pinch", where, field), where, field + ".pinch");
    h.confidence = number(member(j, "confidence", where, field), where, field + ".confidence");
    return h;
}

json transformToJson(const MountTransform& m) {
    json rows = json::array();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c)
            rows.push_back(m.trackerToWorld.matrix()(r, c));
    }
    return json{{"tracker_to_world", std::move(rows)}, {"unit_to_metres", m.unitToMetres}};
}

RecordingHeader headerFromJson(const json& j, const std::string& where) {
    RecordingHeader h;
    const json& version = member(j, "version", where, "");
    if (!version.is_number_integer()) fail(where, "version", "expected an integer");
    h.version = version.get<int>();
    if (h.version < 1 || h.version > kRecordingFormatVersion) {
        fail(where, "version",
             "format version " + std::to_string(h.version) +
                 " is not one this HandsOn reads (1 to " + std::to_string(kRecordingFormatVersion) +
                 ")");
    }
    auto text = [&](const char* key) {
        const auto it = j.find(key);
        if (it == j.end()) return std::string();
        if (!it->is_string()) fail(where, key, "expected a string");
        return it->get<std::string>();
    };
    h.source = text("source");
    h.device = text("device");
    h.mount = text("mount");
    h.created = text("created");
    if (const auto it = j.find("frame_rate"); it != j.end()) {
        h.frameRate = number(*it, where, "frame_rate");
    }
    if (const auto it = j.find("mount_transform"); it != j.end()) {
        const auto m = numbers(member(*it, "tracker_to_world", where, "mount_transform"), 12, where,
                               "mount_transform.tracker_to_world");
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 4; ++c)
                h.mountTransform.trackerToWorld.matrix()(r, c) =
                    m[static_cast<std::size_t>(4 * r + c)];
        }
        h.mountTransform.unitToMetres =
            number(member(*it, "unit_to_metres", where, "mount_transform"), where,
                   "mount_transform.unit_to_metres");
    }
    return h;
}

// A HandsOn recording's header line (or nothing when the line is something else).
std::optional<json> headerLine(const std::string& line) {
    try {
        json j = json::parse(line);
        if (j.is_object() && j.contains("format") && j["format"] == kRecordingFormatName) return j;
    } catch (const json::exception&) {
    }
    return std::nullopt;
}

}  // namespace

std::string handFrameToJson(const HandFrame& frame) {
    json j{{"t", frame.timestamp}};
    if (frame.left) j["left"] = handToJson(*frame.left);
    if (frame.right) j["right"] = handToJson(*frame.right);
    return j.dump();
}

HandFrame handFrameFromJson(const std::string& line, const std::string& where) {
    json j;
    try {
        j = json::parse(line);
    } catch (const json::parse_error& e) {
        throw RecordingError(where + ": not JSON: " + e.what());
    }
    if (!j.is_object()) throw RecordingError(where + ": expected a frame object");
    HandFrame frame;
    frame.timestamp = number(member(j, "t", where, ""), where, "t");
    for (Side s : kSides) {
        const std::string name(sideName(s));
        if (const auto it = j.find(name); it != j.end()) {
            frame.hand(s) = handFromJson(*it, s, where, name);
        }
    }
    return frame;
}

RecordingWriter::RecordingWriter(const std::string& path, const RecordingHeader& header)
    : path_(path) {
    out_.open(path, std::ios::binary | std::ios::trunc);
    if (!out_) throw RecordingError(path + ": cannot create: " + std::strerror(errno));
    json h{{"format", kRecordingFormatName},
           {"version", header.version},
           {"source", header.source},
           {"device", header.device},
           {"frame_rate", header.frameRate},
           {"mount", header.mount},
           {"mount_transform", transformToJson(header.mountTransform)},
           {"created", header.created}};
    out_ << h.dump() << '\n';
    out_.flush();
    if (!out_) throw RecordingError(path + ": cannot write: " + std::strerror(errno));
}

void RecordingWriter::write(const HandFrame& frame) {
    out_ << handFrameToJson(frame) << '\n';
    out_.flush();
    if (!out_) throw RecordingError(path_ + ": cannot write: " + std::strerror(errno));
    ++frames_;
}

void RecordingWriter::close() {
    if (!out_.is_open()) return;
    out_.close();
    if (out_.fail()) throw RecordingError(path_ + ": cannot close: " + std::strerror(errno));
}

HandsOnRecording::HandsOnRecording(const std::string& path) : path_(path) {
    in_.open(path, std::ios::binary);
    if (!in_) throw RecordingError(path + ": cannot open: " + std::strerror(errno));
    std::string line;
    line_ = 0;
    bool found = false;
    while (std::getline(in_, line)) {
        ++line_;
        if (!blank(line)) {
            found = true;
            break;
        }
    }
    if (!found) throw RecordingError(path + ": empty file, not a recording");
    const std::string where = path + ":" + std::to_string(line_);
    const auto header = headerLine(line);
    if (!header) throw RecordingError(where + ": not a HandsOn recording header");
    header_ = headerFromJson(*header, where);
}

std::string HandsOnRecording::description() const {
    return "HandsOn recording " + path_ +
           (header_.source.empty() ? "" : " (" + header_.source + ")");
}

std::optional<SourceItem> HandsOnRecording::next() {
    std::string line;
    while (std::getline(in_, line)) {
        ++line_;
        if (blank(line)) continue;
        SourceItem item;
        item.line = line_;
        try {
            item.frame = handFrameFromJson(line, path_ + ":" + std::to_string(line_));
        } catch (const RecordingError& e) {
            item.isFrame = false;
            item.rejections.push_back(RejectReason::MalformedJson);
            item.detail = e.what();
        }
        if (item.isFrame && item.frame.handCount() == 0) {
            item.rejections.push_back(RejectReason::NoHands);
        }
        return item;
    }
    return std::nullopt;
}

std::unique_ptr<FrameSource> openRecording(const std::string& path,
                                           const MountTransform& leapMount) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw RecordingError(path + ": no such file");
    if (std::filesystem::is_directory(path, ec)) {
        throw RecordingError(path + ": is a directory, not a recording");
    }
    if (endsWith(path, ".lz")) return std::make_unique<LeapPlaybackRecording>(path, leapMount);
    // a recorded grasp (hand and object): its hand, on the bench as its scene has it
    if (isHandObjectRecording(path)) {
        const HandObjectRecording rec = readHandObjectRecording(path);
        return std::make_unique<GeneratedFrames>(
            benchFrames(rec), "recorded grasp of " + rec.objectName + " (" + rec.dataset + " " +
                                  rec.subject + ", " + std::string(sideName(rec.side)) + " hand)");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RecordingError(path + ": cannot open: " + std::strerror(errno));
    std::string first;
    while (std::getline(in, first) && blank(first)) {
    }
    if (headerLine(first)) return std::make_unique<HandsOnRecording>(path);
    return std::make_unique<LeapJsonlRecording>(path, leapMount);
}

std::vector<HandFrame> readAllFrames(FrameSource& source, long* skipped) {
    std::vector<HandFrame> read;
    long bad = 0;
    while (auto item = source.next()) {
        if (item->isFrame) {
            read.push_back(std::move(item->frame));
        } else {
            ++bad;
        }
    }
    // a time out of order or one that jumps would stall playback and seeking: skipped too (with
    // the next frame's time at hand, a pause is kept and a garbage time dropped)
    std::vector<HandFrame> frames;
    frames.reserve(read.size());
    TimestampGuard time;
    for (std::size_t i = 0; i < read.size(); ++i) {
        std::optional<double> next;
        if (i + 1 < read.size()) next = read[i + 1].timestamp;
        const TimeVerdict verdict = time.check(read[i].timestamp, std::nullopt, next);
        if (verdict != TimeVerdict::Accepted && verdict != TimeVerdict::AfterGap) {
            ++bad;
            continue;
        }
        frames.push_back(std::move(read[i]));
    }
    if (skipped) *skipped = bad;
    return frames;
}

}  // namespace handson
