#include <handson/core/PrintableText.h>
#include <handson/scenes/Json.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_set>

namespace handson {
namespace {

std::string location(const std::string& file, int line, int column) {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

class Parser {
  public:
    Parser(std::string_view text, const std::string& file) : text_(text), file_(file) {}

    JsonValue document() {
        // editors write a UTF-8 byte-order mark: it is no part of the JSON
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
        skipSpace();
        JsonValue v = value(0);
        skipSpace();
        if (pos_ < text_.size()) fail("unexpected text after the end of the document");
        return v;
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw SceneError(file_, line_, column_, "", what);
    }

    char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
    /// The character at the cursor, for a message (escaped when it is not printable ASCII).
    std::string shown() const { return printable(text_.substr(pos_, 1)); }
    bool atEnd() const { return pos_ >= text_.size(); }
    void advance() {
        if (text_[pos_] == '\n') {
            ++line_;
            column_ = 1;
        } else {
            ++column_;
        }
        ++pos_;
    }
    void skipSpace() {
        while (!atEnd()) {
            const char c = peek();
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                advance();
            } else if (c == '/' && pos_ + 1 < text_.size() &&
                       (text_[pos_ + 1] == '/' || text_[pos_ + 1] == '*')) {
                fail("comments are not allowed in JSON");
            } else {
                break;
            }
        }
    }
    void expect(char c, const char* what) {
        if (peek() != c) {
            if (atEnd()) fail(std::string("the file ends early: expected ") + what);
            fail(std::string("expected ") + what + ", found '" + shown() + "'");
        }
        advance();
    }

    JsonValue value(int depth) {
        if (depth > 200) fail("nested too deeply");
        JsonValue v;
        v.line = line_;
        v.column = column_;
        if (atEnd()) fail("the file ends early: expected a value");
        const char c = peek();
        if (c == '{') {
            v.type = JsonValue::Type::Object;
            std::unordered_set<std::string> keys;
            advance();
            skipSpace();
            if (peek() == '}') {
                advance();
                return v;
            }
            while (true) {
                skipSpace();
                if (peek() != '"') {
                    if (peek() == '}') fail("a trailing comma before '}' is not allowed");
                    fail(atEnd() ? "the file ends early: expected a key in quotes"
                                 : "expected a key in quotes");
                }
                const int keyLine = line_, keyColumn = column_;
                std::string key = stringBody();
                // a hash set: objects with millions of keys are checked in linear time
                if (!keys.insert(key).second) {
                    throw SceneError(file_, keyLine, keyColumn, key,
                                     "the key appears twice in this object");
                }
                skipSpace();
                expect(':', "':' after the key");
                skipSpace();
                JsonValue member = value(depth + 1);
                v.object.emplace_back(std::move(key), std::move(member));
                skipSpace();
                if (peek() == ',') {
                    advance();
                    continue;
                }
                expect('}', "',' or '}'");
                return v;
            }
        }
        if (c == '[') {
            v.type = JsonValue::Type::Array;
            advance();
            skipSpace();
            if (peek() == ']') {
                advance();
                return v;
            }
            while (true) {
                skipSpace();
                if (peek() == ']') fail("a trailing comma before ']' is not allowed");
                v.array.push_back(value(depth + 1));
                skipSpace();
                if (peek() == ',') {
                    advance();
                    continue;
                }
                expect(']', "',' or ']'");
                return v;
            }
        }
        if (c == '"') {
            v.type = JsonValue::Type::String;
            v.string = stringBody();
            return v;
        }
        if (c == '-' || (c >= '0' && c <= '9')) {
            v.type = JsonValue::Type::Number;
            v.number = numberBody();
            return v;
        }
        struct Literal {
            const char* word;
            JsonValue::Type type;
            bool value;
        };
        static const Literal literals[] = {{"true", JsonValue::Type::Bool, true},
                                           {"false", JsonValue::Type::Bool, false},
                                           {"null", JsonValue::Type::Null, false}};
        for (const Literal& l : literals) {
            const std::size_t n = std::strlen(l.word);
            if (text_.substr(pos_, n) == l.word) {
                for (std::size_t i = 0; i < n; ++i)
                    advance();
                v.type = l.type;
                v.boolean = l.value;
                return v;
            }
        }
        for (const char* word : {"NaN", "Infinity", "-Infinity", "nan", "inf"}) {
            if (text_.substr(pos_, std::strlen(word)) == word) {
                fail(std::string(word) + " is not a number JSON allows: give a finite number");
            }
        }
        if (text_.substr(pos_, 3) == "\xEF\xBB\xBF") {
            fail("a UTF-8 byte-order mark inside the document (only its very start may have one)");
        }
        fail("expected a value, found '" + shown() + "'");
    }

    double numberBody() {
        const std::size_t start = pos_;
        if (peek() == '-') advance();
        if (peek() == '0') {
            advance();
        } else if (peek() >= '1' && peek() <= '9') {
            while (peek() >= '0' && peek() <= '9')
                advance();
        } else {
            fail("a '-' must be followed by digits");
        }
        if (peek() == '.') {
            advance();
            if (!(peek() >= '0' && peek() <= '9')) fail("digits must follow the decimal point");
            while (peek() >= '0' && peek() <= '9')
                advance();
        }
        if (peek() == 'e' || peek() == 'E') {
            advance();
            if (peek() == '+' || peek() == '-') advance();
            if (!(peek() >= '0' && peek() <= '9')) fail("digits must follow the exponent");
            while (peek() >= '0' && peek() <= '9')
                advance();
        }
        const std::string digits(text_.substr(start, pos_ - start));
        const double d = std::strtod(digits.c_str(), nullptr);
        if (!std::isfinite(d)) fail("the number " + digits + " is too large");
        return d;
    }

    void appendUtf8(std::string& out, unsigned cp) {
        if (cp < 0x80) {
            out += static_cast<char>(cp);
        } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (cp >> 18));
            out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    unsigned hex4() {
        unsigned v = 0;
        for (int i = 0; i < 4; ++i) {
            const char c = peek();
            v <<= 4;
            if (c >= '0' && c <= '9') {
                v |= static_cast<unsigned>(c - '0');
            } else if (c >= 'a' && c <= 'f') {
                v |= static_cast<unsigned>(c - 'a' + 10);
            } else if (c >= 'A' && c <= 'F') {
                v |= static_cast<unsigned>(c - 'A' + 10);
            } else {
                fail("\\u must be followed by four hexadecimal digits");
            }
            advance();
        }
        return v;
    }

    // one UTF-8 encoded character (a lead byte and its continuation bytes), checked: no
    // overlong forms, no surrogates, nothing past U+10FFFF
    void utf8Sequence(std::string& out) {
        const auto lead = static_cast<unsigned char>(peek());
        int length = 0;
        unsigned cp = 0;
        if (lead >= 0xC2 && lead <= 0xDF) {
            length = 2;
            cp = lead & 0x1Fu;
        } else if (lead >= 0xE0 && lead <= 0xEF) {
            length = 3;
            cp = lead & 0x0Fu;
        } else if (lead >= 0xF0 && lead <= 0xF4) {
            length = 4;
            cp = lead & 0x07u;
        } else {
            fail("invalid UTF-8 in a string (byte " + shown() + ")");
        }
        if (pos_ + static_cast<std::size_t>(length) > text_.size()) {
            fail("invalid UTF-8 in a string: the file ends inside a character");
        }
        for (int i = 1; i < length; ++i) {
            const auto b = static_cast<unsigned char>(text_[pos_ + static_cast<std::size_t>(i)]);
            if ((b & 0xC0u) != 0x80u) fail("invalid UTF-8 in a string (a character cut short)");
            cp = (cp << 6) | (b & 0x3Fu);
        }
        if ((length == 3 && cp < 0x800) || (length == 4 && cp < 0x10000) || cp > 0x10FFFF ||
            (cp >= 0xD800 && cp <= 0xDFFF)) {
            fail("invalid UTF-8 in a string (an overlong form or a surrogate)");
        }
        out.append(text_.substr(pos_, static_cast<std::size_t>(length)));
        // one column per character
        pos_ += static_cast<std::size_t>(length);
        ++column_;
    }

    std::string stringBody() {
        expect('"', "'\"'");
        std::string out;
        while (true) {
            if (atEnd()) fail("the file ends inside a string");
            const char c = peek();
            if (c == '"') {
                advance();
                return out;
            }
            if (static_cast<unsigned char>(c) < 0x20) fail("a control character inside a string");
            if (static_cast<unsigned char>(c) >= 0x80) {
                utf8Sequence(out);
                continue;
            }
            if (c != '\\') {
                out += c;
                advance();
                continue;
            }
            advance();
            if (atEnd()) fail("the file ends inside a string, after a backslash");
            const char e = peek();
            advance();
            switch (e) {
                case '"':
                    out += '"';
                    break;
                case '\\':
                    out += '\\';
                    break;
                case '/':
                    out += '/';
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'n':
                    out += '\n';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'u': {
                    unsigned cp = hex4();
                    if (cp >= 0xDC00 && cp <= 0xDFFF) {
                        fail("a \\u escape of a lone low surrogate is not a character");
                    }
                    if (cp >= 0xD800 && cp <= 0xDBFF) {
                        if (peek() != '\\')
                            fail("a high surrogate \\u escape without its low half");
                        advance();
                        expect('u', "the low surrogate of a \\u escape pair");
                        const unsigned low = hex4();
                        if (low < 0xDC00 || low > 0xDFFF) {
                            fail("a high surrogate \\u escape followed by no low surrogate");
                        }
                        cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                    }
                    appendUtf8(out, cp);
                    break;
                }
                default:
                    fail(std::string("unknown escape '\\") + e + "' in a string");
            }
        }
    }

    std::string_view text_;
    const std::string& file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
};

}  // namespace

SceneError::SceneError(std::string file, int line, int column, std::string field, std::string what)
    : std::runtime_error(location(file, line, column) + ": " + (field.empty() ? "" : field + ": ") +
                         what),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      reason_(std::move(what)) {}

const JsonValue* JsonValue::find(std::string_view key) const {
    for (const auto& [k, v] : object)
        if (k == key) return &v;
    return nullptr;
}

std::string JsonValue::typeName() const {
    switch (type) {
        case Type::Null:
            return "null";
        case Type::Bool:
            return "true or false";
        case Type::Number:
            return "a number";
        case Type::String:
            return "a string";
        case Type::Array:
            return "a list";
        case Type::Object:
            return "an object";
    }
    return "?";
}

JsonValue parseJson(std::string_view text, const std::string& file) {
    return Parser(text, file).document();
}

JsonValue readJsonFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path, 0, 0, "", std::string("cannot open: ") + std::strerror(errno));
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
        throw SceneError(path, 0, 0, "", "the file is empty");
    }
    return parseJson(text, path);
}

}  // namespace handson
