#pragma once
// The network-fault decisions of tbots-sim (NetworkFaults): pure and seeded, so the server's socket code only
// asks "how many copies of this Measures?" and "what happens to this Actions?". One random stream per robot
// and direction, derived from the run seed: one robot's traffic never changes another robot's faults, and
// the world's own streams are untouched.
#include <cstdint>
#include <map>
#include <string_view>

#include "tbots/core/network_faults.hpp"
#include "tbots/core/rng.hpp"

namespace tbots::sim_server::detail {

/// What happens to one Actions datagram received from a robot's own endpoint.
struct ActionsFate {
  bool dropped = false;     ///< discarded (the other fields are then meaningless)
  bool duplicated = false;  ///< applied as if it had been received twice in a row
  int delay_cycles = 0;     ///< applied this many cycles later than it would have been
};

class FaultInjector {
 public:
  /// Precondition: faults.validate() is ok.
  FaultInjector(const NetworkFaults& faults, std::uint64_t run_seed);

  /// Copies of one Measures datagram to `slot` to send: 0 (lost), 1, or 2 (duplicated). Draws from the
  /// slot's Measures stream only for the faults that are on.
  int measures_copies(int slot);

  /// The fate of one Actions datagram from `slot`. Draws from the slot's Actions stream only for the faults
  /// that are on; the delay is the same for every datagram.
  ActionsFate actions_fate(int slot);

 private:
  Rng& stream(std::map<int, Rng>& streams, std::string_view purpose, int slot);

  NetworkFaults faults_;
  std::uint64_t run_seed_;
  std::map<int, Rng> measures_streams_;
  std::map<int, Rng> actions_streams_;
};

}  // namespace tbots::sim_server::detail
