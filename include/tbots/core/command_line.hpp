#pragma once
// Splitting one command-line argument into an option name and an inline value, shared by the executables'
// option parsers (both accept the official single-dash spellings and "--opt=value").
#include <initializer_list>
#include <optional>
#include <string_view>
#include <utility>

#include "tbots/core/result.hpp"

namespace tbots {

struct OptionArgument {
  std::string_view name;                       ///< without the dashes and without "=value"
  bool double_dash = false;                    ///< "--name" (else "-name")
  std::optional<std::string_view> inline_value;  ///< the part after '=', if any
};

/// "--name", "-name", "--name=value" or "-name=value"; an Error (naming the argument) for anything else.
Result<OptionArgument> split_option(std::string_view arg);

/// The whole text as a decimal integer in [lo, hi]; nullopt if it is empty, not a number or out of range.
std::optional<long long> parse_int(std::string_view text, long long lo, long long hi);

/// The whole text as a decimal number (C format, no inf/nan) in [lo, hi]; nullopt otherwise.
std::optional<double> parse_double(std::string_view text, double lo, double hi);

/// The value whose name is the whole text, e.g. parse_choice(text, {{"on", true}, {"off", false}}); nullopt if
/// no name is.
template <class T>
std::optional<T> parse_choice(std::string_view text, std::initializer_list<std::pair<std::string_view, T>> choices) {
  for (const auto& [name, value] : choices) {
    if (text == name) return value;
  }
  return std::nullopt;
}

}  // namespace tbots
