#include "protocol/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace tbots::protocol::detail {
namespace {

// Longer than any printf("%g") or to_chars(general, 6) text of a double ("-1.23457e-308" is 13).
constexpr std::size_t GBufferBytes = 32;

// from_chars rejects a leading '+', which Qt's toDouble (and printf readers) accept; a sign must be
// followed by a digit or a point so that "+-1" stays invalid.
std::string_view without_plus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

}  // namespace

std::string format_g(double v) {
  std::string out;
  append_g(out, v);
  return out;
}

std::string format_f(double v) {
  // %f of a large double has up to 309 integer digits.
  char buffer[512];
  const int n = std::snprintf(buffer, sizeof buffer, "%f", v);
  return std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0U);
}

void append_g(std::string& out, double v) {
  // Most numbers of a Measures are whole tenths (IR values, GPS coordinates, integer degrees). For the
  // double nearest to k / 10 with |k / 10| < 10000, %g writes k / 10 itself (at most six significant
  // digits, no exponent, trailing zeros dropped), so those are written directly. (-0 is left to to_chars.)
  if (std::abs(v) < 10000.0) {
    const double tenths = std::round(v * 10.0);
    if (tenths / 10.0 == v && (tenths != 0.0 || !std::signbit(v))) {
      auto k = static_cast<long long>(tenths);
      if (k < 0) {
        out += '-';
        k = -k;
      }
      char digits[8];
      const auto whole = std::to_chars(digits, digits + sizeof digits, k / 10);
      out.append(digits, whole.ptr);
      if (k % 10 != 0) {
        out += '.';
        out += static_cast<char>('0' + k % 10);
      }
      return;
    }
  }
  // to_chars(general, precision) is specified as printf("%.*g") in the C locale (tests/protocol compares
  // the two over many values), without printf's format parsing and stream machinery.
  char buffer[GBufferBytes];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 6);
  out.append(buffer, result.ptr);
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
