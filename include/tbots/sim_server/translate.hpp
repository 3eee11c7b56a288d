#pragma once
// Translation between the wire structs (protocol) and the simulator core (sim). The simulator core never sees
// protocol types; the server is the only place where both meet (DESIGN.md).
#include <string>

#include "tbots/core/lab.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/protocol/messages.hpp"
#include "tbots/protocol/viewer.hpp"
#include "tbots/sim/world.hpp"

namespace tbots::sim_server {

/// A motor value made safe for the world: NaN -> 0, +-inf -> +-MaxMotorPower, finite values unchanged (the
/// world clamps them to +-0.15).
double sanitize_motor(double power);

/// Actions -> RobotCommand (absent attributes stay absent; motors sanitized; the Say copied as is: the
/// server decides beforehand whether to keep it).
sim::RobotCommand to_robot_command(const protocol::Actions& actions);

/// SensorFrame -> Measures, element for element (a sensor absent from the frame is absent from the message).
protocol::Measures to_measures(const sim::SensorFrame& frame);

/// The robot status line for viewers (PROTOCOL.md 8.5); `state` is passed separately because the official
/// line shows the state before the cycle's state update.
protocol::RobotStatus to_viewer_status(const sim::RobotStatus& status, Tick time, sim::RobotState state);

/// Whole body inside target `index`: |c - t| <= R - 0.5 (PROTOCOL.md 9.3). False if there is no such target.
bool inside_target(const Lab& lab, std::size_t index, Vec2 centre);

/// The ground value of a true position: the highest index of a target containing the whole body, else -1
/// (the official ground sensor loop).
int true_ground(const Lab& lab, Vec2 centre);

}  // namespace tbots::sim_server
