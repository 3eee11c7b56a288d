#pragma once
// Network faults that tbots-sim injects between its sockets and the world (ours, not official; all off by
// default). Given as Parameters attributes (MeasuresLoss, ...) or tbots-sim options (--measures-loss, ...).
#include "tbots/core/result.hpp"

namespace tbots {

struct NetworkFaults {
  static constexpr int MaxActionsDelay = 100;  ///< cycles

  double measures_loss = 0.0;       ///< probability that one Measures datagram to one robot is not sent
  double measures_duplicate = 0.0;  ///< probability that one Measures datagram (not lost) is sent twice
  double actions_loss = 0.0;        ///< probability that one received Actions datagram is discarded
  double actions_duplicate = 0.0;   ///< probability that one received Actions datagram is applied twice
  int actions_delay = 0;            ///< cycles every received Actions datagram is held back

  /// True if any fault is switched on.
  [[nodiscard]] bool any() const;
  /// Probabilities in [0, 1], delay in [0, MaxActionsDelay]; an Error names the Parameters attribute.
  [[nodiscard]] Status validate() const;
};

}  // namespace tbots
