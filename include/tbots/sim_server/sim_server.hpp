#pragma once
// The simulator server (PROTOCOL.md 1, 4, 8.4, 8.5): owns the UDP sockets and drives one sim::World in the
// official cycle order. Single-threaded: run() waits with poll() on the calling thread and returns when the
// match is over.
//
// Per cycle: (1) every robot's queued Actions, (2) a log entry, (3) registrations then viewer commands,
// (4) World::step(), (5) Measures to every robot with a frame (each sent as soon as the step has built it),
// (6) one status datagram per robot to every viewer. Deviations from the official simulator are listed in
// docs/simulator.md.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "tbots/core/lab.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/net/spin_window.hpp"
#include "tbots/sim/world.hpp"

namespace tbots::sim_server {

/// How cycles are paced.
enum class Pacing {
  Realtime,  ///< a timer every CycleTime ms, whatever the agents do (the official behaviour)
  Sync,      ///< lock-step: the next cycle starts when every robot answered its last Measures (or a timeout)
};

/// How the server is run (the command line of tbots-sim fills it).
struct SimServerConfig {
  std::string bind_address = "0.0.0.0";  ///< IPv4 literal
  std::uint16_t port = 6000;             ///< registration port; 0 = OS-chosen (see SimServer::port())
  Pacing pacing = Pacing::Realtime;
  std::chrono::milliseconds sync_timeout{1000};  ///< Sync: longest wait for the robots' answers
  /// Sync: before sleeping on the robots' answers look for them without blocking for up to this long, while
  /// they come that fast (net/spin_window.hpp; 0 = never)
  std::chrono::microseconds answer_spin = net::DefaultSpinWindow;
  int sync_patience = 3;  ///< Sync: a robot silent for this many timeouts in a row is not waited for until it
                          ///< sends again (0 = always wait for everybody)
  int autostart = 0;      ///< start once this many robots are registered; 0 = wait for a viewer <Start/>.
                          ///< Sync: no cycle at all runs before they are (docs/simulator.md, Pacing)
  int linger = 20;        ///< cycles of end-of-run Measures after the end (Sync: sent back to back)
  std::chrono::milliseconds idle_timeout{0};   ///< end when no datagram arrived for this long; 0 = never
  std::chrono::milliseconds max_wall_time{0};  ///< end after this long in any case; 0 = never
  std::string log_path;     ///< official --log format; empty = none
  std::string trace_path;   ///< JSON lines, one per cycle; empty = none
  std::string result_path;  ///< JSON result; empty = none
  std::uint64_t seed = 1;   ///< the run seed: written into the result and seeds the network-fault streams
                            ///< (the World has its own copy; tbots-sim gives both the --seed)

  /// sync_timeout > 0, 0 <= answer_spin <= 100 ms, sync_patience >= 0, autostart >= 0, linger >= 0,
  /// guards >= 0.
  [[nodiscard]] Status validate() const;
};

/// Why run() returned.
enum class EndReason { SimTime, AllFinished, IdleTimeout, MaxWallTime };

/// "sim_time", "all_finished", "idle_timeout", "max_wall_time".
const char* to_string(EndReason reason);

/// Running totals; never reset.
struct ServerCounters {
  std::uint64_t cycles = 0;                 ///< cycles run, linger included
  std::uint64_t actions_applied = 0;        ///< Actions datagrams given to the world
  std::uint64_t malformed_actions = 0;      ///< robot datagrams that did not decode (skipped)
  std::uint64_t foreign_datagrams = 0;      ///< datagrams at a client's port from another endpoint (ignored)
  std::uint64_t dropped_says = 0;           ///< Say texts dropped (> 100 chars, non-ASCII, "]]>", control chars)
  std::uint64_t bad_registrations = 0;      ///< registration datagrams that did not decode (no reply)
  std::uint64_t refused_registrations = 0;  ///< Refused replies sent
  std::uint64_t robots_registered = 0;
  std::uint64_t viewers_registered = 0;
  std::uint64_t bad_viewer_commands = 0;
  std::uint64_t measures_sent = 0;
  std::uint64_t viewer_datagrams_sent = 0;
  std::uint64_t send_errors = 0;
  std::uint64_t receive_errors = 0;
  std::uint64_t sync_timeouts = 0;          ///< Sync cycles started by the timeout, not by the answers
                                            ///< (linger cycles do not wait in Sync)
  // Injected network faults (Parameters network_faults; docs/simulator.md).
  std::uint64_t dropped_measures = 0;       ///< Measures datagrams not sent (MeasuresLoss)
  std::uint64_t duplicated_measures = 0;    ///< Measures datagrams sent twice (MeasuresDuplicate)
  std::uint64_t dropped_actions = 0;        ///< robot datagrams discarded before decoding (ActionsLoss)
  std::uint64_t delayed_actions = 0;        ///< robot datagrams held back ActionsDelay cycles
  std::uint64_t duplicated_actions = 0;     ///< robot datagrams applied twice (ActionsDuplicate)
};

/// Time spent per part of the cycle (steady clock), for the benchmark's breakdown.
struct PhaseTimes {
  std::chrono::nanoseconds actions{0};        ///< (1) drain + decode + set_command
  std::chrono::nanoseconds log{0};            ///< (2)
  std::chrono::nanoseconds registrations{0};  ///< (3) registrations + viewer commands
  std::chrono::nanoseconds step{0};           ///< (4) World::step, without the (5) done during it
  std::chrono::nanoseconds measures{0};       ///< (5) drain + encode + send
  std::chrono::nanoseconds viewers{0};        ///< (6)
  std::chrono::nanoseconds outputs{0};        ///< trace line + result bookkeeping
  std::chrono::nanoseconds waiting{0};        ///< between cycles (pacing)
};

/// What run() reports.
struct RunSummary {
  EndReason reason = EndReason::SimTime;
  Tick final_cycle = 0;               ///< simulation time at the end
  std::optional<Tick> all_in_cycle;   ///< first time the whole team was inside target 0
  std::uint64_t cycles = 0;           ///< cycles run, linger included
};

class SimServer {
 public:
  /// Binds the registration socket and opens the output files. `grid` is the world's grid (for GridReq and
  /// the log). Throws std::runtime_error when the address is bad, the port cannot be bound or a file cannot
  /// be opened (start-up failures, caught in main).
  /// Precondition: config.validate() is ok.
  SimServer(sim::World world, Grid grid, SimServerConfig config);
  ~SimServer();
  SimServer(const SimServer&) = delete;
  SimServer& operator=(const SimServer&) = delete;

  /// The bound registration port (the OS-chosen one if config.port was 0).
  [[nodiscard]] std::uint16_t port() const;

  /// Runs cycles until the run has ended and lingered (or a guard fired); writes the result file; returns.
  /// Never throws for anything a client sends.
  RunSummary run();

  [[nodiscard]] const ServerCounters& counters() const;
  [[nodiscard]] const PhaseTimes& phase_times() const;
  /// The world as it is now (after run(): as it ended).
  [[nodiscard]] const sim::World& world() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tbots::sim_server
