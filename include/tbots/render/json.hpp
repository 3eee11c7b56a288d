#pragma once
// A small JSON reader (recursive descent, RFC 8259) for the simulator's trace and result files, plus the
// two helpers the tools need to write JSON. Malformed text is an Error naming the byte offset, never a throw.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "tbots/core/result.hpp"

namespace tbots::render {

/// One JSON value. Objects keep their members in file order (duplicate keys: find() returns the first).
class JsonValue {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };
  using Array = std::vector<JsonValue>;
  using Member = std::pair<std::string, JsonValue>;
  using Object = std::vector<Member>;

  JsonValue() = default;
  /// A value of the given alternative (the constructors the parser uses).
  explicit JsonValue(bool b) : v_(b) {}
  explicit JsonValue(double d) : v_(d) {}
  explicit JsonValue(std::string s) : v_(std::move(s)) {}
  explicit JsonValue(Array a) : v_(std::move(a)) {}
  explicit JsonValue(Object o) : v_(std::move(o)) {}

  [[nodiscard]] Kind kind() const { return static_cast<Kind>(v_.index()); }
  [[nodiscard]] bool is_null() const { return kind() == Kind::Null; }
  /// The value if it is of that kind, else nullopt / nullptr.
  [[nodiscard]] std::optional<bool> as_bool() const;
  [[nodiscard]] std::optional<double> as_number() const;
  [[nodiscard]] const std::string* as_string() const;
  [[nodiscard]] const Array* as_array() const;
  [[nodiscard]] const Object* as_object() const;
  /// The member `key` of an object; nullptr if this is not an object or the key is absent.
  [[nodiscard]] const JsonValue* find(std::string_view key) const;

 private:
  std::variant<std::monostate, bool, double, std::string, Array, Object> v_;
};

/// Parses one JSON text (surrounding whitespace allowed). \uXXXX escapes become UTF-8 (surrogate pairs
/// joined); nesting deeper than 64 levels is an Error (the files we read are 4 levels deep).
Result<JsonValue> parse_json(std::string_view text);

/// `s` as a JSON string literal with quotes; ", \ and control characters escaped, '<' written as \u003c
/// so the text can sit inside an HTML <script> element. Other bytes are copied (callers pass UTF-8).
std::string json_quote(std::string_view s);

/// The shortest text that reads back as `v` (std::to_chars); "null" for NaN and infinities.
std::string json_number(double v);

}  // namespace tbots::render
