#include <handson/devices/Replay.h>

namespace handson {

ReplayReport replay(FrameSource& source, HandSimulator& simulator,
                    const std::function<void(const HandSimulator&)>& afterFrame) {
    ReplayReport report;
    report.source = source.description();
    FrameGate gate(simulator.settings());
    std::optional<double> firstUsed;
    double lastUsed = 0.0;
    auto noteFirst = [&](const SourceItem& item, RejectReason reason, const std::string& detail) {
        if (!report.firstRejection.empty()) return;
        report.firstRejection = "line " + std::to_string(item.line) + ": " +
                                std::string(reasonName(reason)) +
                                (detail.empty() ? "" : " (" + detail + ")");
    };

    // one item read ahead: the next frame's time tells a pause from a garbage timestamp
    std::optional<SourceItem> ahead = source.next();
    while (std::optional<SourceItem> item = std::move(ahead)) {
        ahead = source.next();
        std::optional<double> nextTime;
        if (ahead && ahead->isFrame) nextTime = ahead->frame.timestamp;
        ++report.framesRead;
        std::vector<RejectReason> reasons = item->rejections;
        if (item->isFrame) {
            const std::vector<RejectReason> gated = gate.admit(item->frame, nextTime);
            reasons.insert(reasons.end(), gated.begin(), gated.end());
        }
        for (RejectReason r : reasons)
            report.handRejections.add(r);
        if (!item->isFrame || item->frame.handCount() == 0) {
            const RejectReason why = reasons.empty() ? RejectReason::NoHands : reasons.front();
            ++report.framesRejected;
            report.frameRejections.add(why);
            if (report.rejectedFrames.size() < ReplayReport::kMaxListedRejections)
                report.rejectedFrames.push_back({item->line, why});
            noteFirst(*item, why, item->detail);
            continue;
        }
        if (!reasons.empty()) noteFirst(*item, reasons.front(), item->detail);
        ++report.framesUsed;
        for (Side s : kSides) {
            if (item->frame.hand(s)) report.handsSeen[sideIndex(s)] = true;
        }
        if (!firstUsed) firstUsed = item->frame.timestamp;
        lastUsed = item->frame.timestamp;
        simulator.push(item->frame);
        if (afterFrame) afterFrame(simulator);
    }
    const SimulationStats& stats = simulator.stats();
    report.durationSeconds = firstUsed ? lastUsed - *firstUsed : 0.0;
    report.substeps = stats.substeps;
    report.gaps = stats.gaps;
    report.maxParticleOffset = stats.maxParticleOffset;
    report.meanFrameMicros = report.framesUsed > 0 ? 1e6 * stats.skinAndParticleSeconds /
                                                         static_cast<double>(report.framesUsed)
                                                   : 0.0;
    return report;
}

}  // namespace handson
