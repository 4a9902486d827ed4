#pragma once
// HandsOn's own recordings (DESIGN.md §3): JSON Lines, the first line a header (format version,
// source, device, frame rate, mount), then one HandFrame a line. Numbers are written so that
// they read back to the same doubles: recording then playing back gives identical HandFrames.
// openRecording() opens any recording HandsOn reads: its own, Leap v6 .jsonl, leapjs-playback
// .json.lz.

#include <handson/core/MountTransform.h>
#include <handson/devices/FrameSource.h>
#include <handson/devices/LeapRecording.h>

#include <fstream>
#include <memory>
#include <string>

namespace handson {

constexpr int kRecordingFormatVersion = 1;
constexpr const char* kRecordingFormatName = "handson-recording";

struct RecordingHeader {
    int version = kRecordingFormatVersion;
    std::string source;      ///< "leap", "openxr", "desktop", "script", ...
    std::string device;      ///< what produced it, e.g. "Leap Motion service 2.0.0+15368"
    double frameRate = 0.0;  ///< Hz, nominal (measured while recording, when known)
    std::string mount;       ///< "leap-on-desk", "leap-on-headset", "openxr", ...
    MountTransform mountTransform;
    std::string created;  ///< ISO 8601 UTC
};

/// One HandFrame as one line of JSON (no newline), and back. The parser throws RecordingError
/// with `where` (file:line) and the field that is wrong.
std::string handFrameToJson(const HandFrame& frame);
HandFrame handFrameFromJson(const std::string& line, const std::string& where);

/// Writes a recording line by line; each frame is flushed, so a crash loses at most the frame
/// being written. Throws RecordingError when the file cannot be created or written.
class RecordingWriter {
  public:
    RecordingWriter(const std::string& path, const RecordingHeader& header);
    void write(const HandFrame& frame);
    void close();
    long framesWritten() const { return frames_; }
    const std::string& path() const { return path_; }

  private:
    std::string path_;
    std::ofstream out_;
    long frames_ = 0;
};

/// Reads a HandsOn recording. Throws RecordingError (file, line, field) for a bad header; a bad
/// frame line is returned as an item that is not a frame, with its line and what is wrong.
class HandsOnRecording : public FrameSource {
  public:
    explicit HandsOnRecording(const std::string& path);
    std::optional<SourceItem> next() override;
    std::string description() const override;
    const RecordingHeader& header() const { return header_; }

  private:
    std::string path_;
    std::ifstream in_;
    RecordingHeader header_;
    long line_ = 1;
};

/// Opens a recording in any format HandsOn reads, by its content (and the .lz suffix): a
/// HandsOn recording, a Leap v6 .jsonl, a leapjs-playback .json.lz, or a hand-object recording
/// (HandObjectRecording.h: its hand in the bench's frame, benchFrames(); the object is the
/// scene's). Leap data is mapped to the world through `leapMount`. Throws RecordingError naming the
/// file and why.
std::unique_ptr<FrameSource> openRecording(
    const std::string& path, const MountTransform& leapMount = MountTransform::leapOnDesk());

/// Every frame of a recording, in memory (for playback with seek), on a sane timeline (see
/// TimestampGuard): items that are not frames, frames out of order and frames whose time jumps
/// are skipped; `skipped`, when given, counts them.
std::vector<HandFrame> readAllFrames(FrameSource& source, long* skipped = nullptr);

}  // namespace handson
