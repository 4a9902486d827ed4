#pragma once
// A small JSON reader that remembers where every value is (line and column), so that a scene or
// task file with a mistake can be refused with a message that points at it. Strict JSON
// (RFC 8259): no comments, no trailing commas, no NaN; duplicate keys are an error.
// Hand-written on purpose: Debian 12's nlohmann-json (3.11) parses into values that do not keep
// where they came from, and its SAX interface gives byte offsets of tokens but not of the values
// a scene's fields are read from, so it cannot say "scene.json:12:9: parts[3].mass: ...".

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace handson {

/// A file that cannot be used, and exactly where and why: "FILE:LINE:COLUMN: FIELD: WHAT".
class SceneError : public std::runtime_error {
  public:
    SceneError(std::string file, int line, int column, std::string field, std::string what);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }
    const std::string& field() const { return field_; }
    const std::string& reason() const { return reason_; }

  private:
    std::string file_;
    int line_;
    int column_;
    std::string field_;
    std::string reason_;
};

struct JsonValue {
    enum class Type { Null, Bool, Number, String, Array, Object };
    Type type = Type::Null;
    bool boolean = false;
    double number = 0.0;
    std::string string;
    std::vector<JsonValue> array;
    std::vector<std::pair<std::string, JsonValue>> object;  ///< in file order
    int line = 1;
    int column = 1;

    bool isNumber() const { return type == Type::Number; }
    bool isString() const { return type == Type::String; }
    bool isArray() const { return type == Type::Array; }
    bool isObject() const { return type == Type::Object; }
    bool isBool() const { return type == Type::Bool; }
    /// The member `key` of an object, or nullptr.
    const JsonValue* find(std::string_view key) const;
    /// "a number", "an object", ... for messages.
    std::string typeName() const;
};

/// Parses `text`; errors name `file` and the line and column. Throws SceneError.
JsonValue parseJson(std::string_view text, const std::string& file);

/// Reads and parses a file. Throws SceneError (a missing file has line 0).
JsonValue readJsonFile(const std::string& path);

}  // namespace handson
