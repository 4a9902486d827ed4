// handson-cli replay: a recording (or the built-in demo motion) through the virtual hands.

#include <handson/devices/DemoMotion.h>
#include <handson/devices/Recording.h>
#include <handson/devices/Replay.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "Commands.h"

namespace handson::cli {
namespace {

constexpr const char* kReplayUsage =
    "usage: handson-cli replay [--input FILE] [--json] [--literal-particles]\n"
    "\n"
    "Drives the left and right virtual hands (skeleton, skin, particles) through every frame of a\n"
    "recording at its recorded timestamps, in fixed 1/240 s substeps, and reports: frames read,\n"
    "used and rejected (with a count per reason), the hands seen, the largest particle offset\n"
    "from its skin vertex, and the mean time per frame of skinning plus particle update.\n"
    "\n"
    "  --input FILE          a recording: HandsOn's own (.jsonl with a header, from 'record'),\n"
    "                        Leap Motion v6 frames one a line (.jsonl), or leapjs-playback\n"
    "                        (.json.lz); without it, the built-in demo motion: reach, open,\n"
    "                        fist, pinch, wrist turn\n"
    "  --json                print exactly one JSON object instead of the text report\n"
    "  --literal-particles   the paper's undamped particle update (eq. 2 as printed)\n"
    "  --help                this text\n"
    "\n"
    "exit status: 0 done, 1 the input is missing or not a recording, 2 bad options\n";

std::string handsSeen(const ReplayReport& r) {
    std::string s;
    for (Side side : kSides) {
        if (!r.handsSeen[sideIndex(side)]) continue;
        if (!s.empty()) s += ", ";
        s += sideName(side);
    }
    return s.empty() ? "none" : s;
}

void printText(const ReplayReport& r) {
    std::printf("replay of %s\n", r.source.c_str());
    std::printf("  frames read          %ld\n", r.framesRead);
    std::printf("  frames used          %ld\n", r.framesUsed);
    std::printf("  frames rejected      %ld\n", r.framesRejected);
    for (int i = 0; i < kRejectReasonCount; ++i) {
        const auto reason = static_cast<RejectReason>(i);
        if (r.frameRejections[reason] > 0) {
            std::printf("    %-24s %ld\n", std::string(reasonName(reason)).c_str(),
                        r.frameRejections[reason]);
        }
    }
    const long handsDropped = r.handRejections.total();
    if (handsDropped > 0) {
        std::printf("  hands left out       %ld (", handsDropped);
        bool first = true;
        for (int i = 0; i < kRejectReasonCount; ++i) {
            const auto reason = static_cast<RejectReason>(i);
            if (r.handRejections[reason] == 0) continue;
            std::printf("%s%s %ld", first ? "" : ", ", std::string(reasonName(reason)).c_str(),
                        r.handRejections[reason]);
            first = false;
        }
        std::printf(")\n");
    }
    if (!r.firstRejection.empty())
        std::printf("  first problem        %s\n", r.firstRejection.c_str());
    std::printf("  hands seen           %s\n", handsSeen(r).c_str());
    std::printf("  duration             %.3f s, %ld substeps of 1/240 s\n", r.durationSeconds,
                r.substeps);
    if (r.gaps > 0)
        std::printf("  pauses               %ld (not simulated: the hands restarted after each)\n",
                    r.gaps);
    std::printf("  max particle offset  %.3f mm\n", r.maxParticleOffset * 1e3);
    std::printf("  mean frame time      %.1f us (skinning + particle update)\n", r.meanFrameMicros);
}

void printJson(const ReplayReport& r) {
    nlohmann::json byReason = nlohmann::json::object();
    nlohmann::json handsByReason = nlohmann::json::object();
    for (int i = 0; i < kRejectReasonCount; ++i) {
        const auto reason = static_cast<RejectReason>(i);
        if (r.frameRejections[reason] > 0)
            byReason[std::string(reasonName(reason))] = r.frameRejections[reason];
        if (r.handRejections[reason] > 0)
            handsByReason[std::string(reasonName(reason))] = r.handRejections[reason];
    }
    nlohmann::json hands = nlohmann::json::array();
    for (Side side : kSides) {
        if (r.handsSeen[sideIndex(side)]) hands.push_back(std::string(sideName(side)));
    }
    nlohmann::json rejectedFrames = nlohmann::json::array();
    for (const RejectedFrame& f : r.rejectedFrames)
        rejectedFrames.push_back({{"line", f.line}, {"reason", std::string(reasonName(f.reason))}});
    nlohmann::json out = {
        {"source", r.source},
        {"frames_read", r.framesRead},
        {"frames_used", r.framesUsed},
        {"frames_rejected", r.framesRejected},
        {"rejected_by_reason", byReason},
        {"hands_rejected_by_reason", handsByReason},
        {"rejected_frames", rejectedFrames},
        {"rejected_frames_listed_all",
         r.rejectedFrames.size() == static_cast<std::size_t>(r.framesRejected)},
        {"first_problem", r.firstRejection},
        {"pauses", r.gaps},
        {"hands_seen", hands},
        {"duration_s", r.durationSeconds},
        {"substeps", r.substeps},
        {"max_particle_offset_mm", r.maxParticleOffset * 1e3},
        {"mean_frame_us", r.meanFrameMicros},
    };
    std::cout << out.dump(2) << std::endl;
}

}  // namespace

int replayCommand(const std::vector<std::string>& args) {
    std::string input;
    bool json = false;
    HandSettings settings;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kReplayUsage, stdout);
            return kExitOk;
        } else if (a == "--json") {
            json = true;
        } else if (a == "--literal-particles") {
            settings.particleUpdate = ParticleUpdate::PaperLiteral;
        } else if (a == "--input" || a == "-i") {
            if (i + 1 >= args.size()) {
                std::fprintf(stderr, "handson-cli replay: --input needs a FILE\n");
                return kExitUsage;
            }
            input = args[++i];
        } else if (a.rfind("--input=", 0) == 0) {
            input = a.substr(8);
        } else {
            std::fprintf(stderr, "handson-cli replay: unknown option '%s'\n\n%s", a.c_str(),
                         kReplayUsage);
            return kExitUsage;
        }
    }

    std::unique_ptr<FrameSource> source;
    if (input.empty()) {
        source = std::make_unique<GeneratedFrames>(
            demoMotion(),
            "the built-in demo motion (both hands: reach, open, fist, pinch, "
            "wrist turn)");
    } else {
        try {
            source = openRecording(input);
        } catch (const RecordingError& e) {
            std::fprintf(stderr, "handson-cli replay: %s\n", e.what());
            return kExitInputError;
        }
    }
    HandSimulator simulator(settings);
    const ReplayReport report = replay(*source, simulator);
    if (json) {
        printJson(report);
    } else {
        printText(report);
    }
    if (report.framesUsed == 0) {
        std::fprintf(stderr, "handson-cli replay: %s: no usable frame\n", report.source.c_str());
        return kExitInputError;
    }
    return kExitOk;
}

}  // namespace handson::cli
