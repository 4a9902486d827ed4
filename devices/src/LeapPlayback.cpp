#include <handson/devices/LeapPlayback.h>
#include <handson/devices/LeapRecording.h>
#include <handson/devices/LzString.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace handson {
namespace {

using nlohmann::json;

// One packed value back into its object form, following `structure`: a key name takes the
// value as it is; {"key": [[...]]} a list of objects of that structure; {"key": [...]} one
// object of that structure.
void unpackInto(const json& structure, const json& packed, json& object, const std::string& at);

json unpackObject(const json& structure, const json& packed, const std::string& at) {
    if (!packed.is_array() || packed.size() != structure.size()) {
        throw RecordingError(at + ": packed frame has " +
                             std::to_string(packed.is_array() ? packed.size() : 0) +
                             " values, its structure " + std::to_string(structure.size()));
    }
    json object = json::object();
    for (std::size_t i = 0; i < structure.size(); ++i) {
        unpackInto(structure[i], packed[i], object, at + "[" + std::to_string(i) + "]");
    }
    return object;
}

void unpackInto(const json& structure, const json& packed, json& object, const std::string& at) {
    if (structure.is_string()) {
        object[structure.get<std::string>()] = packed;
        return;
    }
    if (!structure.is_object() || structure.size() != 1) {
        throw RecordingError(at + ": the packing structure holds neither a key nor {key: [...]}");
    }
    const std::string key = structure.begin().key();
    const json& inner = structure.begin().value();
    if (!inner.is_array()) throw RecordingError(at + ": structure of '" + key + "' is no list");
    if (inner.size() == 1 && inner[0].is_array()) {
        json list = json::array();
        if (!packed.is_array()) throw RecordingError(at + ": '" + key + "' is not a list");
        for (std::size_t i = 0; i < packed.size(); ++i) {
            list.push_back(unpackObject(inner[0], packed[i], at + "." + key));
        }
        object[key] = std::move(list);
    } else {
        object[key] = unpackObject(inner, packed, at + "." + key);
    }
}

}  // namespace

LeapPlaybackDocument readLeapPlayback(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RecordingError(path + ": cannot open");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::optional<std::string> text = lzStringDecompressFromBase64(buffer.str());
    if (!text || text->empty()) {
        throw RecordingError(path + ": not a leapjs-playback file: not LZString base64 data");
    }
    json document;
    try {
        document = json::parse(*text);
    } catch (const json::parse_error& e) {
        throw RecordingError(path + ": decompressed, but not JSON: " + e.what());
    }
    if (!document.is_object() || !document.contains("frames") || !document["frames"].is_array()) {
        throw RecordingError(path + ": not a leapjs-playback recording: no \"frames\" list");
    }
    LeapPlaybackDocument out;
    const json metadata = document.value("metadata", json::object());
    out.metadata = metadata.dump();
    if (metadata.contains("formatVersion") && metadata["formatVersion"].is_number()) {
        out.formatVersion = metadata["formatVersion"].get<double>();
    }
    const json& frames = document["frames"];
    const bool packed = out.formatVersion >= 2.0;
    if (packed) {
        if (frames.empty() || !frames[0].is_array()) {
            throw RecordingError(path + ": packed recording without its key structure (frames[0])");
        }
        for (std::size_t i = 1; i < frames.size(); ++i) {
            out.frames.push_back(
                unpackObject(frames[0], frames[i], path + ": frames[" + std::to_string(i) + "]")
                    .dump());
        }
    } else {
        for (const json& f : frames) {
            // some recorders stored each frame as a JSON string
            out.frames.push_back(f.is_string() ? f.get<std::string>() : f.dump());
        }
    }
    if (out.frames.empty()) throw RecordingError(path + ": recording without frames");
    return out;
}

LeapPlaybackRecording::LeapPlaybackRecording(const std::string& path, const MountTransform& mount)
    : path_(path), mount_(mount), document_(readLeapPlayback(path)) {}

std::string LeapPlaybackRecording::description() const {
    return "leapjs-playback recording " + path_;
}

std::optional<SourceItem> LeapPlaybackRecording::next() {
    if (index_ >= document_.frames.size()) return std::nullopt;
    ++index_;  // items are numbered from 1, like lines
    SourceItem item = leapSourceItem(document_.frames[index_ - 1], mount_, firstTimestampUs_,
                                     static_cast<long>(index_));
    if (!item.isFrame) item.detail = "frame " + std::to_string(index_) + ": " + item.detail;
    return item;
}

}  // namespace handson
