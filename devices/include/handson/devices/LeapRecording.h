#pragma once
// Leap Motion v6 recordings as JSON Lines: one v6 frame object a line (the format of the
// decompressed leapjs-playback files in shared/leap-recordings/).

#include <handson/core/MountTransform.h>
#include <handson/devices/FrameSource.h>

#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace handson {

/// A file that cannot be read as a recording; what() names the file and says why.
class RecordingError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// One Leap v6 message (a line of a file, a WebSocket message) as a source item: parsed, mapped
/// through `mount`, timed from the first frame's timestamp (set from this frame when empty).
SourceItem leapSourceItem(std::string_view message, const MountTransform& mount,
                          std::optional<std::int64_t>& firstTimestampUs, long line);

class LeapJsonlRecording : public FrameSource {
  public:
    /// Opens `path` and checks that it is a Leap v6 recording (one of its first non-empty lines
    /// must be a v6 frame). Throws RecordingError if it is missing, unreadable, empty or not a
    /// recording. Frame times are seconds since the first frame's timestamp.
    explicit LeapJsonlRecording(const std::string& path,
                                const MountTransform& mount = MountTransform::leapOnDesk());

    std::optional<SourceItem> next() override;
    std::string description() const override;

  private:
    std::string path_;
    MountTransform mount_;
    std::ifstream in_;
    long line_ = 0;
    std::optional<std::int64_t> firstTimestampUs_;
};

}  // namespace handson
