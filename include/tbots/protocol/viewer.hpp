#pragma once
// The viewer side of the simulator (PROTOCOL.md 1.7, 8.5): commands a viewer sends to its own port, the
// per-robot status datagram, and the Lab / Grid answers. Registration (<View/>) is decode_registration.
// Encoders return the official text without the trailing NUL (the link adds it).
#include <string>
#include <string_view>

#include "tbots/core/lab.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"

namespace tbots::protocol {

enum class ViewerCommandKind { Start, Stop, LabRequest, GridRequest, RemoveRobot };

/// <Start/>, <Stop/>, <LabReq/>, <GridReq/> or <Robot Id="n" Removed="Yes"/>.
struct ViewerCommand {
  ViewerCommandKind kind = ViewerCommandKind::Start;
  int robot_id = 0;  ///< RemoveRobot only: the robot's grid slot
};

/// A datagram at a viewer's port; cut at 63 bytes like the official 64-byte buffer. Anything else -> Error.
Result<ViewerCommand> decode_viewer_command(std::string_view datagram);
/// The command's text (what a viewer sends, without the NUL).
std::string encode_viewer_command(const ViewerCommand& command);

/// One robot's state as the simulator shows it to viewers each cycle (ground truth).
struct RobotStatus {
  std::string name;
  int id = 0;     ///< grid slot, 1-based
  Tick time = 0;  ///< simulator cycle
  long score = 0;
  long arrival_time = 0;
  long returning_time = 0;
  long collisions = 0;       ///< rising edges of the collision flag
  bool collision = false;    ///< colliding in this cycle
  std::string visited_mask;  ///< one '0'/'1' per target, target 0 first
  std::string state;         ///< Stopped, Running, Waiting, Returning, Finished or Removed
  double x = 0.0;            ///< true position, lab units
  double y = 0.0;
  double dir_deg = 0.0;  ///< true heading, degrees CCW from +x
};

/// <Robot Name Id Time Score ... State>\n\t<Position X Y Dir/>\n</Robot>\n, byte for byte (%g numbers).
std::string encode_robot_status(const RobotStatus& status);
/// The inverse of encode_robot_status (strict), for viewers and tests.
Result<RobotStatus> decode_robot_status(std::string_view datagram);

/// The answer to LabReq: Name/Height/Width, beacons, targets, then every wall of lab.walls (the border is
/// not in lab.walls and is not written; Row walls were expanded into walls when the file was loaded).
std::string encode_lab(const Lab& lab);
/// The answer to GridReq.
std::string encode_grid(const Grid& grid);

}  // namespace tbots::protocol
