#include <handson/devices/LzString.h>

#include <array>
#include <cstdint>
#include <vector>

namespace handson {
namespace {

constexpr std::string_view kAlphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=";

// Reads the stream's bits: each base64 character carries 6, most significant first; a value of
// n bits is assembled least significant first (LZString's readBits).
class BitReader {
  public:
    explicit BitReader(std::vector<std::uint8_t> values) : values_(std::move(values)) {
        value_ = values_.empty() ? 0 : values_[0];
    }
    bool exhausted() const { return index_ > values_.size(); }
    std::uint32_t read(int bits) {
        std::uint32_t result = 0;
        for (int i = 0; i < bits; ++i) {
            const bool bit = (value_ & position_) != 0;
            position_ >>= 1;
            if (position_ == 0) {
                position_ = 32;
                value_ = index_ < values_.size() ? values_[index_] : 0;
                ++index_;
            }
            if (bit) result |= 1u << i;
        }
        return result;
    }

  private:
    std::vector<std::uint8_t> values_;
    std::uint32_t value_ = 0;
    std::uint32_t position_ = 32;
    std::size_t index_ = 1;
};

void appendUtf8(std::string& out, char32_t c) {
    if (c < 0x80) {
        out += static_cast<char>(c);
    } else if (c < 0x800) {
        out += static_cast<char>(0xC0 | (c >> 6));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += static_cast<char>(0xE0 | (c >> 12));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (c >> 18));
        out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    }
}

// UTF-16 code units (what JavaScript strings hold) to UTF-8; lone surrogates become U+FFFD.
std::string utf16ToUtf8(const std::u16string& units) {
    std::string out;
    out.reserve(units.size());
    for (std::size_t i = 0; i < units.size(); ++i) {
        const char32_t u = units[i];
        if (u >= 0xD800 && u <= 0xDBFF && i + 1 < units.size() && units[i + 1] >= 0xDC00 &&
            units[i + 1] <= 0xDFFF) {
            appendUtf8(out, 0x10000 + ((u - 0xD800) << 10) + (units[i + 1] - 0xDC00));
            ++i;
        } else if (u >= 0xD800 && u <= 0xDFFF) {
            appendUtf8(out, 0xFFFD);
        } else {
            appendUtf8(out, u);
        }
    }
    return out;
}

}  // namespace

std::optional<std::string> lzStringDecompressFromBase64(std::string_view base64) {
    std::vector<std::uint8_t> values;
    values.reserve(base64.size());
    for (char c : base64) {
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
        const std::size_t v = kAlphabet.find(c);
        if (v == std::string_view::npos) return std::nullopt;
        values.push_back(static_cast<std::uint8_t>(v));
    }
    if (values.empty()) return std::string();

    BitReader bits(std::move(values));
    // Every dictionary entry is a stretch of the output so far: (start, length) in `out`.
    struct Entry {
        std::size_t start;
        std::size_t length;
    };
    std::vector<Entry> dictionary(3, Entry{0, 0});  // codes 0, 1, 2 are commands
    std::u16string out;

    auto literal = [&](int width) {
        out.push_back(static_cast<char16_t>(bits.read(width)));
        return Entry{out.size() - 1, 1};
    };

    const std::uint32_t first = bits.read(2);
    if (first == 2) return std::string();
    if (first > 2) return std::nullopt;
    Entry w = literal(first == 0 ? 8 : 16);
    dictionary.push_back(w);
    std::uint32_t enlargeIn = 4;
    int numBits = 3;

    while (true) {
        if (bits.exhausted()) return std::nullopt;  // no end marker
        std::uint32_t code = bits.read(numBits);
        if (code == 2) return utf16ToUtf8(out);
        bool isLiteral = false;
        Entry entry{0, 0};
        if (code == 0 || code == 1) {
            entry = literal(code == 0 ? 8 : 16);
            dictionary.push_back(entry);
            code = static_cast<std::uint32_t>(dictionary.size() - 1);
            isLiteral = true;
            if (--enlargeIn == 0) {
                enlargeIn = 1u << numBits;
                ++numBits;
            }
        }
        if (!isLiteral) {
            if (code < dictionary.size()) {
                const Entry known = dictionary[code];
                entry = Entry{out.size(), known.length};
                // copy element by element: `out` may reallocate while growing
                for (std::size_t i = 0; i < known.length; ++i) {
                    out.push_back(out[known.start + i]);
                }
            } else if (code == dictionary.size()) {
                // w + w[0]
                entry = Entry{out.size(), w.length + 1};
                for (std::size_t i = 0; i < w.length; ++i)
                    out.push_back(out[w.start + i]);
                out.push_back(out[w.start]);
            } else {
                return std::nullopt;
            }
        }
        // w + entry[0]: w sits in the output just before entry, so it is one stretch
        dictionary.push_back(Entry{entry.start - w.length, w.length + 1});
        if (--enlargeIn == 0) {
            enlargeIn = 1u << numBits;
            ++numBits;
        }
        w = entry;
    }
}

}  // namespace handson
