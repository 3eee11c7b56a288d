#pragma once
// Runs a program as a child process with stdout+stderr captured, bounded by a kill-after deadline
// (a safety net for a hung child, not a measured figure). Built on SpawnedProcess, which also serves the
// tests whose children run alongside them.
#include <signal.h>

#include <chrono>
#include <string>
#include <vector>

#include "integration/spawned_process.hpp"

namespace tbots::testing {

struct ChildResult {
  bool started = false;
  bool killed = false;  ///< the kill-after deadline was reached
  int exit_code = -1;   ///< valid if exited normally
  bool exited = false;
  std::string output;  ///< stdout and stderr, interleaved
};

inline ChildResult run_child(const std::vector<std::string>& argv, std::chrono::milliseconds kill_after) {
  ChildResult result;
  const auto start = std::chrono::steady_clock::now();
  SpawnedProcess child(argv);
  if (!child.started()) return result;
  result.started = true;
  result.output = child.drain_output(kill_after);  // until EOF: the child closed its output (it exited)
  if (std::chrono::steady_clock::now() - start >= kill_after) {
    child.kill(SIGKILL);
    result.killed = true;
  }
  // The output is closed, so the child is exiting or killed; the bound is only a safety net.
  child.wait(std::chrono::seconds(30));
  if (const auto code = child.exit_code()) {
    result.exited = true;
    result.exit_code = *code;
  }
  return result;
}

}  // namespace tbots::testing
