#pragma once
// The agent brain: Measures in, Actions out. Pure: no sockets, no clocks (time is Measures::time).
#include "tbots/protocol/messages.hpp"

namespace tbots::agent {

class Brain {
 public:
  virtual ~Brain() = default;
  /// Called once with the simulator's Parameters after registration.
  virtual void start(const SimParameters& parameters) = 0;
  /// One cycle: the newest Measures in, the Actions to send out.
  virtual protocol::Actions step(const protocol::Measures& measures) = 0;
};

}  // namespace tbots::agent
