#pragma once
// A number that tells one object's state history from every other's: each construction, copy and
// assignment draws a fresh one. A cache keyed by (stamp, version) then never mistakes a copy, a
// reassigned object or another object for the one it was filled from. Stamps never reach any output.
#include <atomic>
#include <cstdint>

namespace tbots {

class InstanceStamp {
 public:
  InstanceStamp() : value_(next()) {}
  InstanceStamp(const InstanceStamp& /*other*/) : value_(next()) {}
  InstanceStamp& operator=(const InstanceStamp& /*other*/) {
    value_ = next();
    return *this;
  }
  ~InstanceStamp() = default;
  /// A fresh value for this object (its history starts over).
  void renew() { value_ = next(); }
  [[nodiscard]] std::uint64_t value() const { return value_; }

 private:
  static std::uint64_t next() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
  }
  std::uint64_t value_;
};

}  // namespace tbots
