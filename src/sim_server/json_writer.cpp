#include "tbots/sim_server/json_writer.hpp"

#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <utility>

namespace tbots::sim_server {

std::string json_quote(std::string_view s) {
  static constexpr char Hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size() + 2);
  out.push_back('"');
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (c < 0x20 || c >= 0x7F) {
          out += "\\u00";
          out.push_back(Hex[c >> 4U]);
          out.push_back(Hex[c & 0x0FU]);
        } else {
          out.push_back(ch);
        }
    }
  }
  out.push_back('"');
  return out;
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  assert(ec == std::errc{});
  return std::string(buf.data(), end);
}

void JsonWriter::before_value() {
  if (first_.empty()) return;  // top-level value
  if (is_object_.back()) {
    assert(after_key_ && "JsonWriter: value inside an object without a key");
    after_key_ = false;
    return;
  }
  if (!first_.back()) out_.push_back(',');
  first_.back() = false;
}

JsonWriter& JsonWriter::begin_object() {
  before_value();
  out_.push_back('{');
  first_.push_back(true);
  is_object_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  assert(!is_object_.empty() && is_object_.back() && !after_key_);
  out_.push_back('}');
  first_.pop_back();
  is_object_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  before_value();
  out_.push_back('[');
  first_.push_back(true);
  is_object_.push_back(false);
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  assert(!is_object_.empty() && !is_object_.back());
  out_.push_back(']');
  first_.pop_back();
  is_object_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  assert(!is_object_.empty() && is_object_.back() && !after_key_ && "JsonWriter: key outside an object");
  if (!first_.back()) out_.push_back(',');
  first_.back() = false;
  out_ += json_quote(name);
  out_.push_back(':');
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view s) {
  before_value();
  out_ += json_quote(s);
  return *this;
}

JsonWriter& JsonWriter::value(bool b) {
  before_value();
  out_ += b ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(long long v) {
  before_value();
  out_ += std::to_string(v);
  return *this;
}

JsonWriter& JsonWriter::value(unsigned long long v) {
  before_value();
  out_ += std::to_string(v);
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  before_value();
  out_ += json_number(v);
  return *this;
}

JsonWriter& JsonWriter::null() {
  before_value();
  out_ += "null";
  return *this;
}

std::string JsonWriter::take() {
  std::string s = std::move(out_);
  out_.clear();
  first_.clear();
  is_object_.clear();
  after_key_ = false;
  return s;
}

}  // namespace tbots::sim_server
