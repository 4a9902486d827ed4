#pragma once
// Text for the report's files, private to the report library: markup-escaped (HTML and SVG)
// and fixed-point numbers.

#include <cstdio>
#include <string>

namespace handson::report {

/// `text` with &, <, > and " escaped, for HTML and SVG text and attributes.
inline std::string html(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

/// `v` with `digits` decimals.
inline std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

}  // namespace handson::report
