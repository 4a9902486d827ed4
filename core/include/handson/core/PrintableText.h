#pragma once
// Text that came from outside (a server's greeting or close reason, a line of a file) made safe
// to print: control characters, invalid UTF-8 and non-ASCII bytes escaped as \xNN (\n, \t, \r,
// \\ and \" by name), and cut to a length with "..." so a hostile peer cannot flood or drive
// the terminal.

#include <string>
#include <string_view>

namespace handson {

/// `text` escaped for a terminal, at most `maxBytes` of the input shown (then "...").
std::string printable(std::string_view text, std::size_t maxBytes = 80);

/// printable(text) in double quotes.
std::string quotedPrintable(std::string_view text, std::size_t maxBytes = 80);

}  // namespace handson
