#include "protocol/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace tbots::protocol::detail {
namespace {

std::string format_with(const char* format, double v) {
  char buffer[512];
  const int n = std::snprintf(buffer, sizeof buffer, format, v);
  return std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0U);
}

// from_chars rejects a leading '+', which Qt's toDouble (and printf readers) accept; a sign must be
// followed by a digit or a point so that "+-1" stays invalid.
std::string_view without_plus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

}  // namespace

std::string format_g(double v) {
  return format_with("%g", v);
}

std::string format_f(double v) {
  return format_with("%f", v);
}

void append_g(std::string& out, double v) {
  out += format_g(v);
}

std::optional<double> parse_number(std::string_view text) {
  text = without_plus(text);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> parse_integer(std::string_view text) {
  text = without_plus(text);
  if (text.empty()) return std::nullopt;
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace tbots::protocol::detail
