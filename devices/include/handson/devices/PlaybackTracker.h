#pragma once
// A recording played as a live source, at its recorded speed: pause, seek, speed, loop. Frames
// keep the recording's timestamps; after a seek backwards the timeline restarts (seekCount()
// tells the consumer to reset its simulation). For the fastest replay (headless runs and tests)
// read the recording as a FrameSource instead.

#include <handson/devices/Tracker.h>

namespace handson {

class PlaybackTracker : public TrackerBase {
  public:
    PlaybackTracker(std::vector<HandFrame> frames, RecordingHeader header,
                    Clock clock = TrackerBase::steadySeconds);
    /// Opens any recording format (see openRecording). Throws RecordingError.
    static std::unique_ptr<PlaybackTracker> open(const std::string& path,
                                                 Clock clock = TrackerBase::steadySeconds);

    std::string kind() const override { return "playback"; }
    void start() override;  ///< plays (from where it is)
    void stop() override;   ///< stops and rewinds
    RecordingHeader recordingHeader() const override { return header_; }
    std::vector<HandFrame> takeFrames() override;

    void pause();
    void resume();
    bool paused() const;
    /// Jumps to `seconds` from the start of the recording (clamped).
    void seek(double seconds);
    /// Playback speed, > 0 (1: as recorded).
    void setSpeed(double speed);
    void setLoop(bool loop);
    double position() const;  ///< s from the start
    double duration() const { return duration_; }
    bool finished() const;
    int seekCount() const;
    /// Delivers the frames that are due by now.
    void update();

  private:
    double positionLocked() const;
    mutable std::mutex playMutex_;
    std::vector<HandFrame> frames_;
    RecordingHeader header_;
    double start_ = 0.0;     ///< timestamp of the first frame
    double duration_ = 0.0;  ///< last minus first timestamp
    std::size_t next_ = 0;   ///< next frame to deliver
    bool playing_ = false;
    bool loop_ = false;
    double speed_ = 1.0;
    double anchorPosition_ = 0.0;  ///< position at anchorWall_
    double anchorWall_ = 0.0;
    int seeks_ = 0;
};

}  // namespace handson
