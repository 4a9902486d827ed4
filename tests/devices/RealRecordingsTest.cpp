// Every frame of every real Leap Motion recording through the whole hand model.

#include <handson/devices/LeapRecording.h>
#include <handson/devices/Replay.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>

#include "../support/Hash.h"
#include "../support/Recordings.h"

namespace handson {
namespace {

bool finite(const std::vector<Vec3>& v) {
    return std::all_of(v.begin(), v.end(), [](const Vec3& p) { return allFinite(p); });
}

nlohmann::json metaOf(const std::filesystem::path& jsonl) {
    std::filesystem::path meta = jsonl;
    meta.replace_extension(".meta.json");
    std::ifstream in(meta);
    if (!in) return nlohmann::json::object();
    return nlohmann::json::parse(in);
}

TEST(RealRecordings, EveryFrameDrivesASaneHand) {
    const auto files = test::recordingFiles();
    ASSERT_GE(files.size(), 6u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        LeapJsonlRecording recording(path.string());
        HandSimulator sim;
        long checked = 0;
        const ReplayReport report = replay(recording, sim, [&](const HandSimulator& s) {
            for (Side side : kSides) {
                const HandState& h = s.hand(side);
                if (!h.active) continue;
                ++checked;
                for (int b = 0; b < kBoneCount; ++b) {
                    const Pose& bone = h.pose.bones[b];
                    ASSERT_TRUE(allFinite(bone.position)) << "bone " << b;
                    ASSERT_NEAR(bone.rotation.norm(), 1.0, 1e-9) << "bone " << b;
                }
                for (int b = 1; b < kBoneCount; ++b) {
                    const int f = boneFinger(b);
                    const int j = boneStartJoint(b);
                    const double length =
                        (h.tracked.joint(f, j + 1) - h.tracked.joint(f, j)).norm();
                    // real phalanges (and the thumb's metacarpal) are 8 to 70 mm
                    ASSERT_GT(length, 0.008) << fingerName(f) << " bone " << b;
                    ASSERT_LT(length, 0.07) << fingerName(f) << " bone " << b;
                }
                ASSERT_TRUE(finite(s.skin(side)));
                ASSERT_TRUE(finite(h.particles.position));
                ASSERT_TRUE(finite(h.particles.velocity));
                ASSERT_GE(h.stiffness, 0.5);
                ASSERT_LE(h.stiffness, 1.0);
            }
        });
        const nlohmann::json meta = metaOf(path);
        if (meta.contains("stats")) {
            EXPECT_EQ(report.framesRead, meta["stats"]["frames"].get<long>());
            EXPECT_EQ(
                report.handsSeen[sideIndex(Side::Left)] + report.handsSeen[sideIndex(Side::Right)],
                static_cast<int>(meta["stats"]["hand_types"].size()));
        }
        EXPECT_EQ(report.framesUsed, report.framesRead) << report.firstRejection;
        EXPECT_GT(checked, 0);
        EXPECT_GT(report.substeps, 0);
        // particles trail their vertices by millimetres, never centimetres
        EXPECT_LT(report.maxParticleOffset, 0.01);
    }
}

std::uint64_t replayHash(const std::filesystem::path& path) {
    LeapJsonlRecording recording(path.string());
    HandSimulator sim;
    std::uint64_t h = test::kFnvOffset;
    replay(recording, sim, [&](const HandSimulator& s) {
        for (Side side : kSides) {
            const auto& p = s.hand(side).particles;
            h = test::fnv1a(p.position.data(), p.position.size() * sizeof(Vec3), h);
            h = test::fnv1a(p.velocity.data(), p.velocity.size() * sizeof(Vec3), h);
        }
    });
    return h;
}

TEST(RealRecordings, ReplayingTwiceGivesBitIdenticalParticleStates) {
    for (const auto& path : test::recordingFiles()) {
        SCOPED_TRACE(path.filename().string());
        EXPECT_EQ(replayHash(path), replayHash(path));
    }
}

}  // namespace
}  // namespace handson
