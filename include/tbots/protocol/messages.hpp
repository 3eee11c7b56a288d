#pragma once
// Plain structs of the CiberMouse UDP/XML messages (PROTOCOL.md 1-3, 7). std::optional = "not present
// in this datagram" (a sensor not sent this cycle), never a zero.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/sim_parameters.hpp"
#include "tbots/core/tick.hpp"

namespace tbots::protocol {

inline constexpr int NumIrSensors = 4;
inline constexpr std::size_t MaxSayLength = 100;

/// Root element of a datagram sent to the registration port.
enum class ClientKind { Robot, RobotBeacon, View, Panel };

struct IrAngle {
  int id = 0;              ///< 0..3
  double angle_deg = 0.0;  ///< relative to the robot's front, CCW positive
};

/// <Robot Name Id>[<IRSensor Id Angle/>...]</Robot>, <RobotBeacon ... Height>, <View/> or <Panel/>.
struct Registration {
  ClientKind kind = ClientKind::Robot;
  std::string name;
  int id = 0;                       ///< grid slot, 0 = first free
  std::vector<IrAngle> ir_angles;   ///< overrides of the default 0, 60, -60, 180
  std::optional<double> beacon_height;  ///< RobotBeacon only
};

enum class ReplyStatus { Ok, Refused };

struct Reply {
  ReplyStatus status = ReplyStatus::Refused;
  std::optional<SimParameters> parameters;  ///< present iff Ok
};

struct BeaconReading {
  int id = 0;
  std::optional<double> value_deg;  ///< relative to heading, CCW positive; nullopt = NotVisible
  bool operator==(const BeaconReading&) const = default;
};

struct Gps {
  double x = 0.0;
  double y = 0.0;
  std::optional<double> dir_deg;
  bool operator==(const Gps&) const = default;
};

struct HeardMessage {
  int from = 0;  ///< speaker's grid slot, 1-based
  std::string text;
  bool operator==(const HeardMessage&) const = default;
};

struct ScoreReport {
  long score = 0;
  long arrival_time = 0;
  long returning_time = 0;
  long collisions = 0;
  bool collision = false;
  std::string visited_mask;  ///< one '0'/'1' per target, target 0 first
  bool operator==(const ScoreReport&) const = default;
};

struct Leds {
  bool end = false;
  bool returning = false;
  bool visiting = false;
  bool operator==(const Leds&) const = default;
};

struct Buttons {
  bool start = false;
  bool stop = false;
  bool operator==(const Buttons&) const = default;
};

struct Measures {
  Tick time = 0;
  std::optional<bool> collision;
  std::optional<double> compass_deg;
  std::optional<int> ground;  ///< target index or -1
  std::array<std::optional<double>, NumIrSensors> ir{};  ///< 1/distance, by sensor id
  std::vector<BeaconReading> beacons;
  std::optional<Gps> gps;
  std::vector<HeardMessage> messages;
  std::optional<ScoreReport> score;
  Leds leds;
  Buttons buttons;
  bool operator==(const Measures&) const = default;
};

/// One requestable sensor name as the wire spells it ("IRSensor0", "Beacon0", "Compass", ...).
using SensorName = std::string;

struct Actions {
  std::optional<double> left_motor;   ///< power, the simulator clamps to [-0.15, 0.15]
  std::optional<double> right_motor;
  std::optional<bool> end_led;
  std::optional<bool> returning_led;
  std::optional<bool> visiting_led;
  std::vector<SensorName> sensor_requests;
  std::optional<std::string> say;
  bool operator==(const Actions&) const = default;
};

}  // namespace tbots::protocol
