#include <handson/core/DropoutHold.h>

namespace handson {

HandFrame DropoutHold::apply(const HandFrame& frame) {
    HandFrame out = frame;
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (frame.hand(s)) {
            lastHand_[i] = frame.hand(s);
            lastSeen_[i] = frame.timestamp;
        } else if (lastHand_[i] && withinDropoutHold(frame.timestamp - lastSeen_[i], hold_)) {
            out.hand(s) = lastHand_[i];
        } else {
            lastHand_[i].reset();
        }
    }
    last_ = out;
    return out;
}

std::optional<HandFrame> DropoutHold::at(double now) const {
    if (!last_) return std::nullopt;
    HandFrame out = *last_;
    for (Side s : kSides) {
        if (out.hand(s) && !withinDropoutHold(now - lastSeen_[sideIndex(s)], hold_))
            out.hand(s).reset();
    }
    return out;
}

void DropoutHold::reset() {
    last_.reset();
    lastHand_ = {};
    lastSeen_ = {};
}

}  // namespace handson
