#pragma once
// Small value types shared by the navigation pieces. Frame: the GPS frame (robot diameters, radians CCW
// from +x); it differs from the lab frame by an unknown constant offset shared by all robots.
#include <algorithm>
#include <array>
#include <optional>

#include "tbots/core/angles.hpp"
#include "tbots/core/vec2.hpp"

namespace tbots::navigation {

/// Motor input limit of the simulator (PROTOCOL.md 5.2), power units.
inline constexpr double MaxMotorPower = 0.15;
/// Robot body radius and wheel half-base (PROTOCOL.md 5.1), units.
inline constexpr double RobotRadius = 0.5;
/// Number of IR obstacle sensors.
inline constexpr int NumIr = 4;
/// Default IR sensor angles relative to the heading (PROTOCOL.md 6.1): 0, +60, -60, 180 degrees.
inline constexpr std::array<double, NumIr> DefaultIrAnglesRad = {0.0, Pi / 3.0, -Pi / 3.0, Pi};

/// One cycle's IR values by sensor id (1/distance units); nullopt = not received this cycle.
using IrReadings = std::array<std::optional<double>, NumIr>;

/// Planar pose in the GPS frame.
struct Pose2 {
  Vec2 position;
  double heading_rad = 0.0;
};

/// Wheel input powers, each in [-MaxMotorPower, MaxMotorPower] once clamped.
struct MotorCommand {
  double left = 0.0;
  double right = 0.0;
  constexpr bool operator==(const MotorCommand&) const = default;
};

/// The command with both powers clamped to [-MaxMotorPower, MaxMotorPower], as the simulator does.
constexpr MotorCommand clamped(MotorCommand c) {
  return {std::clamp(c.left, -MaxMotorPower, MaxMotorPower),
          std::clamp(c.right, -MaxMotorPower, MaxMotorPower)};
}

}  // namespace tbots::navigation
