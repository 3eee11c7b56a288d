#pragma once
// The agent's OS scheduling policy (tbot --sched). In a lock-step match on few CPUs the simulator sends five
// Measures one after the other; each send wakes an agent, and a normal agent preempts the simulator at once,
// so the robots after it get their Measures only when that agent's cycle is done. A SCHED_BATCH agent does not
// preempt on wake-up: it waits until the running process sleeps or its slice ends (at most a few
// milliseconds, nothing against a 50 ms cycle). Its share of the CPU is the same. No privilege is needed.
#include "tbots/agent_loop/tbot_options.hpp"
#include "tbots/core/result.hpp"

namespace tbots::agent_loop {

/// Applies `scheduling` to the calling thread (tbot is single-threaded: the process). Normal changes nothing.
/// Error: the OS refused (its message).
Status apply_scheduling(Scheduling scheduling);

/// "normal" or "batch".
const char* to_string(Scheduling scheduling);

}  // namespace tbots::agent_loop
