#include <handson/core/TimestampGuard.h>

#include <algorithm>
#include <cmath>

namespace handson {

double TimestampGuard::jumpLimit() const {
    if (intervalCount_ == 0) return settings_.maxFrameGap;
    const std::size_t n = std::min(intervalCount_, intervals_.size());
    std::array<double, 8> sorted = intervals_;
    std::sort(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n));
    const double median = sorted[n / 2];
    return std::max(settings_.maxFrameGap, settings_.cadenceFactor * median);
}

void TimestampGuard::accept(double out, std::optional<double> wall) {
    if (last_ && out > *last_) {
        intervals_[intervalCount_ % intervals_.size()] = out - *last_;
        ++intervalCount_;
    }
    last_ = out;
    lastWall_ = wall;
    candidateRaw_.reset();
    candidateFrames_ = 0;
    jumpExpected_ = false;
}

TimeVerdict TimestampGuard::check(double& time, std::optional<double> wall,
                                  std::optional<double> next) {
    const double raw = time;
    if (!std::isfinite(raw)) return TimeVerdict::NonFinite;
    if (std::abs(raw) > settings_.maxMagnitude) return TimeVerdict::Jump;
    if (!last_) {
        accept(raw, wall);
        return TimeVerdict::Accepted;
    }
    const double out = raw + offset_;
    const double step = out - *last_;
    const double limit = jumpLimit();
    if (step > 0.0 && step <= limit) {
        accept(out, wall);
        time = out;
        return step > settings_.maxFrameGap ? TimeVerdict::AfterGap : TimeVerdict::Accepted;
    }
    if (step <= 0.0 && step > -limit) return TimeVerdict::OutOfOrder;

    // a jump: a real pause when it was announced, or the wall clock agrees, ...
    if (step > 0.0 &&
        (jumpExpected_ ||
         (wall && lastWall_ && std::abs(step - (*wall - *lastWall_)) <= settings_.wallTolerance))) {
        accept(out, wall);
        time = out;
        return TimeVerdict::AfterGap;
    }
    if (candidateRaw_ && raw > *candidateRaw_ && raw - *candidateRaw_ <= limit) {
        ++candidateFrames_;
    } else {
        candidateFrames_ = 1;
    }
    candidateRaw_ = raw;
    // ... or once the next frame (read ahead) or a few later ones go on from it
    const bool nextGoesOn = next && *next > raw && *next - raw <= limit;
    if (!nextGoesOn && candidateFrames_ <= settings_.reanchorFrames) return TimeVerdict::Jump;

    // re-anchor: a clock ahead keeps its real times; one behind continues after a marked gap
    double anchored = out;
    if (!(step > 0.0)) {
        offset_ = *last_ + 2.0 * settings_.maxFrameGap - raw;
        anchored = raw + offset_;
    }
    intervalCount_ = 0;
    accept(anchored, wall);
    time = anchored;
    return TimeVerdict::AfterGap;
}

void TimestampGuard::reset() {
    *this = TimestampGuard(settings_);
}

}  // namespace handson
