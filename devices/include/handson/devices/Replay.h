#pragma once
// Drives a HandSimulator through every frame of a source, through a FrameGate, and reports
// what happened: the engine of `handson-cli replay` and of the replay tests.

#include <handson/core/FrameGate.h>
#include <handson/core/HandSimulator.h>
#include <handson/devices/FrameSource.h>

#include <functional>

namespace handson {

/// One rejected frame: where it was and why.
struct RejectedFrame {
    long line = 0;  ///< line in the file (message number for a stream)
    RejectReason reason = RejectReason::NoHands;
};

struct ReplayReport {
    std::string source;
    long framesRead = 0;              ///< items read (non-empty lines of a file)
    long framesUsed = 0;              ///< frames with at least one hand that drove the simulation
    long framesRejected = 0;          ///< frames with no usable hand
    RejectionCounts frameRejections;  ///< one reason per rejected frame
    RejectionCounts handRejections;   ///< every hand left out, including from used frames
    std::array<bool, 2> handsSeen{};  ///< left, right
    double durationSeconds = 0.0;     ///< first to last used frame
    long substeps = 0;
    double maxParticleOffset = 0.0;  ///< m
    double meanFrameMicros = 0.0;    ///< skinning + particle update per used frame
    std::string firstRejection;      ///< the first problem met, with its line
    /// the rejected frames, oldest first; the first kMaxListedRejections only (framesRejected
    /// counts them all)
    std::vector<RejectedFrame> rejectedFrames;
    static constexpr std::size_t kMaxListedRejections = 10000;
    long gaps = 0;  ///< pauses not simulated (hands restarted), see TimestampSettings
};

/// Replays `source` into `simulator`. `afterFrame`, when given, is called after each used frame.
ReplayReport replay(FrameSource& source, HandSimulator& simulator,
                    const std::function<void(const HandSimulator&)>& afterFrame = {});

}  // namespace handson
