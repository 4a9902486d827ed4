#include <handson/core/LeapFrame.h>
#include <handson/devices/LeapJson.h>
#include <handson/devices/LeapRecording.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace handson {
namespace {

bool blank(const std::string& line) {
    return line.find_first_not_of(" \t\r\n") == std::string::npos;
}

}  // namespace

LeapJsonlRecording::LeapJsonlRecording(const std::string& path, const MountTransform& mount)
    : path_(path), mount_(mount) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw RecordingError(path + ": no such file");
    if (std::filesystem::is_directory(path, ec)) {
        throw RecordingError(path + ": is a directory, not a recording");
    }
    in_.open(path, std::ios::binary);
    if (!in_) throw RecordingError(path + ": cannot open: " + std::strerror(errno));

    // a recording is a file with at least one frame in it: garbage lines before it (or anywhere)
    // are skipped and counted when read, never a reason to lose the frames after them
    std::string line;
    long lineNumber = 0;
    long nonEmpty = 0;
    std::string firstProblem;
    while (std::getline(in_, line)) {
        ++lineNumber;
        if (blank(line)) continue;
        ++nonEmpty;
        const LeapParseResult r = parseLeapFrame(line);
        if (r.frame) {
            in_.clear();
            in_.seekg(0);
            return;
        }
        if (firstProblem.empty()) {
            firstProblem = "line " + std::to_string(lineNumber) + ": " +
                           std::string(reasonName(r.reason)) + " (" + r.detail + ")";
        }
    }
    if (nonEmpty == 0) throw RecordingError(path + ": empty file, not a recording");
    throw RecordingError(path + ": not a Leap Motion v6 recording: none of its " +
                         std::to_string(nonEmpty) + " lines is a frame; " + firstProblem);
}

std::string LeapJsonlRecording::description() const {
    return "Leap v6 recording " + path_;
}

SourceItem leapSourceItem(std::string_view message, const MountTransform& mount,
                          std::optional<std::int64_t>& firstTimestampUs, long line) {
    SourceItem item;
    item.line = line;
    const LeapParseResult parsed = parseLeapFrame(message);
    if (!parsed.frame) {
        item.isFrame = false;
        item.rejections.push_back(parsed.reason);
        item.detail = parsed.detail;
        return item;
    }
    if (!firstTimestampUs) firstTimestampUs = parsed.frame->timestampUs;
    const double t = static_cast<double>(parsed.frame->timestampUs - *firstTimestampUs) * 1e-6;
    MappedFrame mapped = mapLeapFrame(*parsed.frame, mount, t);
    item.frame = std::move(mapped.frame);
    for (const HandRejection& r : mapped.rejectedHands) {
        item.rejections.push_back(r.reason);
        if (item.detail.empty()) {
            item.detail = "hand " + std::to_string(r.handId) + ", field " + r.field;
        }
    }
    if (parsed.frame->hands.empty()) item.rejections.push_back(RejectReason::NoHands);
    return item;
}

std::optional<SourceItem> LeapJsonlRecording::next() {
    std::string line;
    while (std::getline(in_, line)) {
        ++line_;
        if (blank(line)) continue;
        return leapSourceItem(line, mount_, firstTimestampUs_, line_);
    }
    return std::nullopt;
}

}  // namespace handson
