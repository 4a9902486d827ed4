#pragma once
// VTK draws only with an X server on this platform, even offscreen (Debian's VTK has neither
// OSMesa nor EGL: DESIGN.md §5). Programs that render without a window (the report's charts,
// handson-cli render, the benchmarks) call ensureDisplay() first.

#include <string>

namespace handson {

/// $DISPLAY when set; otherwise an Xvfb started for this process (a free display picked with
/// -displayfd, 24-bit, stopped when the process ends) and $DISPLAY set to it. False, with the
/// reason, when there is neither.
bool ensureDisplay(std::string* why = nullptr);

}  // namespace handson
