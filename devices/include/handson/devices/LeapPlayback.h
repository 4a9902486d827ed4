#pragma once
// leapjs-playback recordings (.json.lz): LZString base64 of {"metadata": {...}, "frames": [...]},
// the frames either v6 frame objects or, from formatVersion 2 on, "packed": frames[0] is the key
// structure and every later frame a positional array in that structure's order.

#include <handson/core/MountTransform.h>
#include <handson/devices/FrameSource.h>

#include <string>
#include <vector>

namespace handson {

struct LeapPlaybackDocument {
    std::string metadata;             ///< the metadata object, as compact JSON
    double formatVersion = 0.0;       ///< metadata.formatVersion (2: packed)
    std::vector<std::string> frames;  ///< every frame as a v6 frame object, compact JSON
};

/// Reads, decompresses and unpacks a .json.lz file. Throws RecordingError naming the file and
/// what is wrong (not LZString base64, not JSON, no frames, a packed frame that does not fit
/// its structure, with its index).
LeapPlaybackDocument readLeapPlayback(const std::string& path);

/// A .json.lz file as a source of HandFrames (times from the first frame, as for .jsonl).
class LeapPlaybackRecording : public FrameSource {
  public:
    explicit LeapPlaybackRecording(const std::string& path,
                                   const MountTransform& mount = MountTransform::leapOnDesk());
    std::optional<SourceItem> next() override;
    std::string description() const override;

  private:
    std::string path_;
    MountTransform mount_;
    LeapPlaybackDocument document_;
    std::size_t index_ = 0;
    std::optional<std::int64_t> firstTimestampUs_;
};

}  // namespace handson
