#pragma once
// The agent brain: Measures in, Actions out. Pure: no sockets, no clocks (time is Measures::time).
#include <array>

#include "tbots/protocol/messages.hpp"

namespace tbots::agent {

/// IR sensor mounting, sensors 0..3: degrees from the robot's front, counter-clockwise positive.
using IrMountingDeg = std::array<double, 4>;
/// The official simulator's mounting when a registration names none (PROTOCOL.md 1.2).
inline constexpr IrMountingDeg OfficialIrMountingDeg{0.0, 60.0, -60.0, 180.0};

class Brain {
 public:
  virtual ~Brain() = default;
  /// Called once with the simulator's Parameters after registration.
  virtual void start(const SimParameters& parameters) = 0;
  /// One cycle: the newest Measures in, the Actions to send out.
  virtual protocol::Actions step(const protocol::Measures& measures) = 0;
  /// Work that can wait until this cycle's Actions are sent (the agent loop calls it then): what it finds
  /// counts from the next step() on, and step() does it first itself if nobody called this. Pure, so that a
  /// brain wrapping another one cannot forget to pass it on (the work would fall back into step()).
  virtual void between_cycles() = 0;
  /// Where the brain's IR sensors are mounted: the agent registers them so (the registration's IRSensor
  /// elements) and the brain reads the values as coming from there. Pure for the same reason as above.
  [[nodiscard]] virtual IrMountingDeg ir_mounting_deg() const = 0;
};

}  // namespace tbots::agent
