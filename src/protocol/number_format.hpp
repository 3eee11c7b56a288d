#pragma once
// Number text as the official simulator writes it (printf %g / %f in the C locale) and strict parsing of
// number attributes. The program never calls setlocale, so printf runs in the "C" locale.
#include <optional>
#include <string>
#include <string_view>

namespace tbots::protocol::detail {

/// printf("%g", v): 6 significant digits, no trailing zeros.
std::string format_g(double v);
/// printf("%f", v): 6 decimals (only BeaconAperture uses it).
std::string format_f(double v);
/// Appends format_g(v) to out.
void append_g(std::string& out, double v);

/// A finite decimal number ("-0.1", "1e+02", "+3"); nullopt for anything else (blanks, "abc", "0x1", "inf",
/// "1,5", trailing characters).
std::optional<double> parse_number(std::string_view text);
/// A decimal integer ("-1", "+7"); nullopt for anything else (including "1.0").
std::optional<long long> parse_integer(std::string_view text);

}  // namespace tbots::protocol::detail
