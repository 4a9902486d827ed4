#pragma once
// Hand-object recordings: a person's hand (21 joints) and the object it grasps (its mesh, mass
// and pose), frame by frame, in one world frame with the table top at y = 0. The format of
// ../shared/real-grasps/ (DexYCB sequences; docs/real-grasps.md): JSON, "format":
// "hand-object-recording", version 1. The reader checks every field and refuses the file with
// its path, line and field when one is wrong; the hand is mapped onto a TrackedHand as a
// tracker's joints are (core JointHand.h).

#include <handson/core/HandFrame.h>
#include <handson/core/JointHand.h>
#include <handson/devices/LeapRecording.h>

#include <string>
#include <vector>

namespace handson {

constexpr const char* kHandObjectFormatName = "hand-object-recording";
constexpr int kHandObjectFormatVersion = 1;

struct HandObjectFrame {
    double time = 0.0;  ///< s from the first frame
    Joints21 joints{};  ///< world frame, metres
    Pose object;        ///< of the mesh's own frame (its origin and axes) in the world
};

struct HandObjectRecording {
    std::string path;
    std::string dataset, subject, sequence;  ///< source.*
    double rateHz = 0.0;
    Side side = Side::Right;
    double tableCentreX = 0.0, tableCentreZ = 0.0;  ///< m, world x and z
    double tableSizeX = 1.6, tableSizeZ = 1.6;      ///< m, full lengths along x and z
    std::string objectName;
    std::string meshPath;  ///< resolved against the recording's folder
    double massKg = 0.0;
    std::vector<HandObjectFrame> frames;

    /// The hand of frame `k` as a HandFrame (its timestamp the frame's time), or the reason it
    /// cannot be one.
    JointHandResult hand(std::size_t k) const { return mapJointHand(side, frames[k].joints); }
};

/// Reads one recording. Throws RecordingError naming the file, the line and the field when the
/// file is missing, is not JSON, is another format or version, or holds a value that is missing,
/// of the wrong type, not finite or out of range (a mass that is not positive, a quaternion
/// far from unit length, times that do not increase, a joint count other than 21).
HandObjectRecording readHandObjectRecording(const std::string& path);

/// m: what puts the recording's table centre on the bench's (the world's origin; the table top
/// stays at y = 0). A recording is played, scored and shown in this frame.
Vec3 benchShift(const HandObjectRecording& recording);

/// The person's hand as a tracker would give it, frame by frame, in the bench's frame
/// (benchShift), timestamps the recording's times: a frame whose joints cannot make a hand has no
/// hand (lost for that frame, as a tracker loses one).
std::vector<HandFrame> benchFrames(const HandObjectRecording& recording);

/// Whether `path` looks like a hand-object recording (its start names the format), without
/// reading it whole.
bool isHandObjectRecording(const std::string& path);

}  // namespace handson
