#pragma once
// Spinning before a blocking wait (tbot and tbots-sim --spin-us). In a lock-step match on few CPUs each
// datagram that wakes a sleeping process costs the sender a wake-up and often the receiver's CPU a return
// from idle, in a virtual machine an exit to the hypervisor each: with five agents and the simulator on two
// CPUs that was a third of the match's wall time. A process that looks for its datagram without blocking
// for a short while instead, yielding the CPU between looks (poll_spinning: any runnable process goes
// first), gets it with neither. That pays only when the datagram comes within the window, so a wait spins
// only if the last one ended within it: in lock-step the next datagram comes within a few hundred
// microseconds, while against a simulator that paces its cycles (the official one: 50 ms) no wait after the
// first spins.
#include <chrono>

namespace tbots::net {

/// The default window of tbot and tbots-sim (--spin-us).
inline constexpr std::chrono::microseconds DefaultSpinWindow{1000};

class SpinWindow {
 public:
  /// window <= 0: never spin.
  explicit SpinWindow(std::chrono::microseconds window = std::chrono::microseconds{0}) : window_(window) {}

  [[nodiscard]] std::chrono::microseconds window() const { return window_; }
  /// Spin before the next wait: a window is set and the last wait (before the first: none) ended within it.
  [[nodiscard]] bool due() const { return window_.count() > 0 && last_wait_ <= window_; }
  /// How long a wait took, from its start to the datagram (or to its end without one).
  void record(std::chrono::nanoseconds waited) { last_wait_ = waited; }

 private:
  std::chrono::microseconds window_;
  std::chrono::nanoseconds last_wait_{0};
};

}  // namespace tbots::net
