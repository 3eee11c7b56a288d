#pragma once
// The agent's I/O loop (DESIGN.md "I/O shells"): register -> Reply -> brain.start -> per cycle: newest
// Measures -> decode -> brain.step -> encode Actions -> send. Never throws per cycle: bad datagrams are
// counted and skipped; the loop ends with a status that names why.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "tbots/agent/brain.hpp"
#include "tbots/agent_loop/log.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/sim_parameters.hpp"
#include "tbots/net/link.hpp"
#include "tbots/protocol/messages.hpp"

namespace tbots::agent_loop {

struct AgentLoopConfig {
  net::ServerAddress server;                ///< the simulator's registration address
  protocol::Registration registration;      ///< what to register as (its IR angles: the brain's mounting)
  std::chrono::milliseconds timeout{5000};  ///< registration total wait and longest simulator silence
  std::chrono::milliseconds retry{1000};    ///< registration retry after this long without a reply
  int ended_cycles = 20;                    ///< consecutive "run ended" Measures before a clean exit
  std::optional<std::int64_t> max_cycles;   ///< stop after this many stepped cycles (tests)
  LogSink log;                              ///< where one-line messages go

  /// timeout > 0, 0 < retry <= timeout, ended_cycles > 0, max_cycles >= 0.
  [[nodiscard]] Status validate() const;
};

/// Why the loop ended.
enum class LoopStatus {
  RunEnded,          ///< the simulator has finished the run (exit 0)
  CycleBudgetSpent,  ///< max_cycles reached (exit 0)
  Refused,           ///< the registration was refused (exit 1)
  NoReply,           ///< no reply to the registration within the timeout (exit 1)
  BadReply,          ///< an Ok reply without usable Parameters (exit 1)
  SimulatorSilent,   ///< no Measures for the timeout (exit 1)
  InvalidConfig,     ///< the config or the registration cannot be used (exit 2)
};

struct LoopCounters {
  std::uint64_t cycles = 0;              ///< Measures decoded and handed to the brain
  std::uint64_t datagrams_received = 0;  ///< peer datagrams the link delivered or dropped as stale
  std::uint64_t malformed = 0;           ///< peer datagrams that did not decode as Measures
  std::uint64_t stale_dropped = 0;       ///< older Measures skipped for a newer one
  std::uint64_t foreign_ignored = 0;     ///< datagrams from other addresses (incl. late refusals)
  std::uint64_t say_dropped = 0;         ///< Actions whose Say did not encode: sent without it
  std::uint64_t actions_not_sent = 0;    ///< Actions that did not encode even without the Say
  std::uint64_t send_errors = 0;         ///< sends the link refused
};

struct LoopOutcome {
  LoopStatus status = LoopStatus::InvalidConfig;
  std::string message;  ///< one line: why it ended
  LoopCounters counters;
  std::optional<SimParameters> parameters;  ///< from the Ok reply
  /// 0 for RunEnded/CycleBudgetSpent, 2 for InvalidConfig, 1 otherwise.
  [[nodiscard]] int exit_code() const;
};

/// "Run ended for good" (PROTOCOL.md 2.2, 4): both Buttons Off, which the simulator shows only once it is
/// Finished (at SimTime; tbots-sim also when every robot has finished).
[[nodiscard]] bool run_has_ended(const protocol::Measures& measures, const SimParameters& parameters);

/// Runs registration and the cycle loop until one of the LoopStatus reasons. `link` must be fresh.
/// Throws only what the link throws at registration for an unresolvable host (a start-up failure).
LoopOutcome run_agent(net::Link& link, agent::Brain& brain, const AgentLoopConfig& config);

}  // namespace tbots::agent_loop
