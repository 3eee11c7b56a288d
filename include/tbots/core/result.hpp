#pragma once
// Result<T>: the value-or-error channel for untrusted input and expected outcomes (DESIGN.md).
#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace tbots {

/// What was wrong with an input: `where` names the place (file:line, element, attribute), `what` the reason.
struct Error {
  std::string where;
  std::string what;
  /// "where: what", or just "what" when there is no place.
  [[nodiscard]] std::string message() const { return where.empty() ? what : where + ": " + what; }
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}      // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  /// Precondition: ok().
  [[nodiscard]] T& value() & { assert(ok() && "Result::value() on an error"); return std::get<0>(v_); }
  [[nodiscard]] const T& value() const& { assert(ok() && "Result::value() on an error"); return std::get<0>(v_); }
  [[nodiscard]] T&& value() && { assert(ok() && "Result::value() on an error"); return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  /// Precondition: !ok().
  [[nodiscard]] const Error& error() const { assert(!ok() && "Result::error() on a value"); return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

/// Result of an operation with no value.
struct Done {};
using Status = Result<Done>;
inline Status ok_status() { return Done{}; }

}  // namespace tbots
