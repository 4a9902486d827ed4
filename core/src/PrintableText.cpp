#include <handson/core/PrintableText.h>

#include <cstdio>

namespace handson {

std::string printable(std::string_view text, std::size_t maxBytes) {
    std::string out;
    const std::size_t n = std::min(text.size(), maxBytes);
    out.reserve(n + 8);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        switch (c) {
            case '\n':
                out += "\\n";
                continue;
            case '\t':
                out += "\\t";
                continue;
            case '\r':
                out += "\\r";
                continue;
            case '\\':
                out += "\\\\";
                continue;
            case '"':
                out += "\\\"";
                continue;
            default:
                break;
        }
        if (c < 0x20 || c >= 0x7f) {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            out += hex;
        } else {
            out += static_cast<char>(c);
        }
    }
    if (text.size() > n) out += "...";
    return out;
}

std::string quotedPrintable(std::string_view text, std::size_t maxBytes) {
    return "\"" + printable(text, maxBytes) + "\"";
}

}  // namespace handson
