#include "tbots/core/command_line.hpp"

#include <charconv>
#include <string>

namespace tbots {

Result<OptionArgument> split_option(std::string_view arg) {
  OptionArgument out;
  if (arg.starts_with("--")) {
    out.name = arg.substr(2);
    out.double_dash = true;
  } else if (arg.starts_with("-") && arg.size() > 1) {
    out.name = arg.substr(1);
  } else {
    return Error{std::string(arg), "unexpected argument"};
  }
  if (const auto eq = out.name.find('='); eq != std::string_view::npos) {
    out.inline_value = out.name.substr(eq + 1);
    out.name = out.name.substr(0, eq);
  }
  return out;
}

std::optional<long long> parse_int(std::string_view text, long long lo, long long hi) {
  long long value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc{} || ptr != last || value < lo || value > hi) return std::nullopt;
  return value;
}

std::optional<double> parse_double(std::string_view text, double lo, double hi) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  // from_chars is locale-independent; "inf" and "nan" parse but fail the range test (NaN compares false).
  const auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (text.empty() || ec != std::errc{} || ptr != last || !(value >= lo && value <= hi)) return std::nullopt;
  return value;
}

}  // namespace tbots
