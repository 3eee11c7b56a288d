#pragma once
// A minimal JSON writer for the trace and result files: hand-written, deterministic output, strings escaped
// so that the file is valid UTF-8 JSON whatever bytes the input holds.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tbots::sim_server {

/// `s` as a JSON string literal with its quotes: ", \ and control characters escaped (\n, \t, ... or
/// \u00XX); bytes >= 0x7F are read as Latin-1 (the wire's encoding) and written as \u00XX.
std::string json_quote(std::string_view s);

/// Shortest text that reads back as exactly `v` (std::to_chars); non-finite values are written as null.
std::string json_number(double v);

/// Builds one JSON value; commas are placed automatically. Misuse (a value without a key inside an object)
/// is a bug and asserts.
class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  /// The next value's key (only inside an object).
  JsonWriter& key(std::string_view name);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
  JsonWriter& value(bool b);
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(long v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(long long v);
  JsonWriter& value(unsigned long long v);
  JsonWriter& value(unsigned long v) { return value(static_cast<unsigned long long>(v)); }
  JsonWriter& value(double v);
  JsonWriter& null();
  /// An optional: null when empty.
  template <typename T>
  JsonWriter& value(const std::optional<T>& v) {
    return v ? value(*v) : null();
  }
  /// The text written so far.
  [[nodiscard]] const std::string& str() const { return out_; }
  /// Takes the text and resets the writer.
  std::string take();

 private:
  void before_value();

  std::string out_;
  std::vector<bool> first_;  ///< per open container: no element written yet
  std::vector<bool> is_object_;
  bool after_key_ = false;
};

}  // namespace tbots::sim_server
