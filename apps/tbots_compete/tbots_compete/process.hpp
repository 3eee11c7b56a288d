#pragma once
// Child processes of a competition: posix_spawn with the output in a file, polled waits, kill by PID.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/result.hpp"

namespace tbots::compete {

/// A child started by spawn(); reaps it (SIGKILL if still running) when destroyed, so none is left behind.
class Child {
 public:
  Child() = default;
  explicit Child(pid_t pid) : pid_(pid) {}
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  Child(Child&& other) noexcept;
  Child& operator=(Child&& other) noexcept;

  [[nodiscard]] pid_t pid() const { return pid_; }
  /// Still running (not yet reaped by poll()/kill_and_reap()).
  [[nodiscard]] bool running() const { return pid_ > 0 && !status_; }
  /// Reaps the child if it exited (no blocking); true if it has ended.
  bool poll();
  /// SIGTERM, up to `grace` for it to end, then SIGKILL; reaps it.
  void kill_and_reap(std::chrono::milliseconds grace);
  /// Exit code if it exited normally; 128 + signal number if a signal ended it; nullopt while running.
  [[nodiscard]] std::optional<int> exit_code() const { return status_; }

 private:
  void set_status(int wait_status);
  pid_t pid_ = -1;
  std::optional<int> status_;
};

/// Starts argv[0] (a path) with stdin from /dev/null and stdout + stderr written to output_path (truncated).
/// Error with the spawn failure (missing executable, cannot create the file).
Result<Child> spawn(const std::vector<std::string>& argv, const std::string& output_path);

}  // namespace tbots::compete
