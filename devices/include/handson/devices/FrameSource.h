#pragma once
// Anything that yields HandFrames one after the other: a recording file, a generated motion.
// Live trackers (Tracker.h) hand over the same HandFrames through takeFrames().

#include <handson/core/FrameRejection.h>
#include <handson/core/HandFrame.h>

#include <optional>
#include <string>
#include <vector>

namespace handson {

struct SourceItem {
    HandFrame frame;                       ///< the hands that could be mapped (may be none)
    bool isFrame = true;                   ///< false: nothing usable could be read from it
    std::vector<RejectReason> rejections;  ///< why hands (or the whole item) were left out
    std::string detail;                    ///< the first problem in words, for messages
    long line = 0;                         ///< where it came from (line number), when a file
};

class FrameSource {
  public:
    virtual ~FrameSource() = default;
    /// The next item, or nothing at the end.
    virtual std::optional<SourceItem> next() = 0;
    /// What this source is, in a few words, for reports.
    virtual std::string description() const = 0;
};

/// Frames generated in memory (the demo motion, scripted hands, tests).
class GeneratedFrames : public FrameSource {
  public:
    GeneratedFrames(std::vector<HandFrame> frames, std::string description)
        : frames_(std::move(frames)), description_(std::move(description)) {}
    std::optional<SourceItem> next() override;
    std::string description() const override { return description_; }

  private:
    std::vector<HandFrame> frames_;
    std::size_t index_ = 0;
    std::string description_;
};

}  // namespace handson
