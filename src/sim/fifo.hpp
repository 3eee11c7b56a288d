#pragma once
// Latency queue of a sensor (PROTOCOL.md 6.7): L+1 slots, initially empty; every update replaces the oldest
// slot, and the value reported is the oldest one, i.e. L updates old. Empty slots read as nullopt (the
// caller supplies the sensor's default).
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace tbots::sim {

template <typename T>
class Fifo {
 public:
  /// latency >= 0 cycles.
  explicit Fifo(int latency) : slots_(static_cast<std::size_t>(latency) + 1) {}

  /// Drops the oldest measurement and appends value.
  void push(T value) {
    slots_[head_] = std::move(value);
    head_ = (head_ + 1) % slots_.size();
  }
  /// The oldest measurement (latency updates old), or nullopt while the queue has not filled up.
  [[nodiscard]] const std::optional<T>& front() const { return slots_[head_]; }

 private:
  std::vector<std::optional<T>> slots_;
  std::size_t head_ = 0;
};

}  // namespace tbots::sim
