#pragma once
// The CiberMouse simulator core (PROTOCOL.md 4-7, 9): one World, advanced only by step(). Pure: no sockets,
// files or clocks; every random number comes from per-purpose streams derived from the run seed.
//
// How a server drives it, once per cycle (PROTOCOL.md 4):
//   set_command(slot, ...) for every Actions datagram read (in arrival order),
//   register_robot(...) / register_viewer() / start() / stop() / remove() for registrations and viewer
//   commands, then step(); afterwards frame(slot) is the Measures of that cycle, events() what happened.
//   A server may pass step() a FrameSink to get each robot's frame as soon as it is built, so that the first
//   agents compute while the step still works on the others' sensors.
//
// Deliberate choices (documented deviations from the official code):
//  * Cooperative team conditions use the INTENDED rule: ALL-ON-TARGET means every registered robot is inside
//    target 0 (whole body), and ALL-VISITED means every registered robot has visited target 0 or is inside
//    target 0 with VisitingLed On. The official helper overwrites its target argument so that any target
//    counts (PROTOCOL.md 9.4, 13.3); we do not reproduce that defect.
//  * Scores are signed (the official accumulator is unsigned and would wrap below 0; unreachable normally).
//  * Path distances of the score terms use LabGeometry::path_distance, a simplified visibility graph.
//  * RobotBeacon registrations (a robot that is the beacon) are not supported.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/angles.hpp"
#include "tbots/core/lab.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/rng.hpp"
#include "tbots/core/sim_parameters.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/core/vec2.hpp"
#include "tbots/sim/lab_geometry.hpp"

namespace tbots::sim {

inline constexpr double RobotRadius = 0.5;          ///< lab units (the unit is the robot diameter)
inline constexpr double MaxMotorPower = 0.15;       ///< motor input clamp
inline constexpr double IrHalfAperture = Pi / 6.0;  ///< IR cone half-angle, radians
inline constexpr double MessageRange = 8.0;         ///< Say delivered to centres closer than this (strict)
inline constexpr std::size_t MaxSayLength = 100;    ///< longer Say texts are ignored, not truncated
inline constexpr int NumIrSensors = 4;
/// Default IR mounting angles, degrees CCW from the robot's front.
inline constexpr std::array<double, NumIrSensors> DefaultIrAnglesDeg{0.0, 60.0, -60.0, 180.0};
/// The official GPS offset: glibc's first two rand() values (default seed) scaled to [0, 1000), drawn before
/// the simulator seeds its generator; printed as (840.19, 394.38) in the recordings' README.
inline constexpr Vec2 OfficialGpsOffset{1000.0 * 1804289383.0 / 2147483648.0,
                                        1000.0 * 846930886.0 / 2147483648.0};

/// Simulator states (strings "Ready", "Stopped", "Running", "Finished").
enum class SimState { Ready, Stopped, Running, Finished };
/// Robot states (strings as the official viewer protocol).
enum class RobotState { Stopped, Running, Waiting, Returning, Finished, Removed };

/// "Ready", "Stopped", "Running", "Finished".
const char* to_string(SimState state);
/// "Stopped", "Running", "Waiting", "Returning", "Finished", "Removed".
const char* to_string(RobotState state);

/// Options that are not simulator parameters.
struct WorldOptions {
  std::optional<Vec2> gps_offset;  ///< nullopt: drawn from the seed, U[0,1000) per axis; else fixed
  bool robot_collisions = true;    ///< false = AV15 behaviour (robots neither collide nor see each other)
  bool registrations_open = true;  ///< the official GUI toggle (closed: refused while Running)
  bool gps_forced_on = true;       ///< V22 forces GPS on at every registration; false = follow parameters.gps
};

/// What one Actions datagram asks for. nullopt = attribute absent (previous value kept).
struct RobotCommand {
  std::optional<double> left;  ///< motor input power, clamped to +-0.15
  std::optional<double> right;
  std::optional<bool> end_led;
  std::optional<bool> returning_led;
  std::optional<bool> visiting_led;
  std::vector<std::string>
      sensor_requests;             ///< wire names: "IRSensor0".."IRSensor3", "Beacon0".., "Compass",
                                   ///< "Ground", "Collision", "GPS"; unknown names ignored
  std::optional<std::string> say;  ///< > 100 characters: ignored
};

struct BeaconFrame {
  int id = 0;
  std::optional<int> value_deg;  ///< integer degrees relative to heading, CCW positive; nullopt = NotVisible
  bool operator==(const BeaconFrame&) const = default;
};

struct HeardMessage {
  int from = 0;  ///< speaker's slot, 1-based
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
  bool start = false;  ///< On iff the simulator's next state is Running
  bool stop = false;   ///< On iff the simulator's next state is Stopped
  bool operator==(const Buttons&) const = default;
};

/// The content of one Measures message. nullopt = element/attribute not sent this cycle.
struct SensorFrame {
  Tick time = 0;
  std::optional<bool> collision;
  std::optional<int> compass_deg;                        ///< integer degrees, [-180, 180]
  std::optional<int> ground;                             ///< target index or -1
  std::array<std::optional<double>, NumIrSensors> ir{};  ///< multiples of 0.1
  std::vector<BeaconFrame> beacons;                      ///< only the beacons sent this cycle
  std::optional<Vec2> gps;                               ///< rounded to 0.1, offset included
  std::vector<HeardMessage> messages;                    ///< ordered by speaker slot
  std::optional<ScoreReport> score;                      ///< iff ScoreSensor On
  Leds leds;
  Buttons buttons;
  bool operator==(const SensorFrame&) const = default;
};

struct Pose {
  Vec2 position;
  double heading_rad = 0.0;  ///< CCW from +x; kept in [-pi, pi] by one +-2pi correction per step
};

/// Ground truth of one robot (what the official viewer receives).
struct RobotStatus {
  std::string name;
  int slot = 0;
  Pose pose;
  RobotState state = RobotState::Stopped;
  Leds leds;
  ScoreReport score;  ///< the official bookkeeping (sent in Measures only if ScoreSensor is On)
};

enum class EventKind {
  CollisionStarted,  ///< rising edge of the collision flag (wall and/or robot)
  StateChanged,      ///< robot state change (end of cycle)
  SimStateChanged,   ///< simulator state change (end of cycle); slot 0
  Said,              ///< an accepted Say, text in `text`
  RequestRefused,    ///< a sensor request over NRequestsPerCycle; name in `text`
  UnknownSensor,     ///< a request for an unknown sensor name (not counted); name in `text`
};

struct Event {
  Tick time = 0;
  EventKind kind = EventKind::CollisionStarted;
  int slot = 0;
  bool wall = false;                      ///< CollisionStarted: a wall is involved
  bool robot = false;                     ///< CollisionStarted: a robot is involved
  RobotState from = RobotState::Stopped;  ///< StateChanged
  RobotState to = RobotState::Stopped;
  SimState sim_from = SimState::Ready;  ///< SimStateChanged
  SimState sim_to = SimState::Ready;
  std::string text;
};

class World {
 public:
  /// Precondition: parameters.validate() is ok. The grid's size is the number of slots.
  World(Lab lab, Grid grid, SimParameters parameters, std::uint64_t seed, WorldOptions options = {});
  ~World();
  World(const World& other);
  World& operator=(const World& other);
  World(World&& other) noexcept;
  World& operator=(World&& other) noexcept;

  /// Registration (PROTOCOL.md 1.3): slot 0 = first free. Refused (Error) when there is no grid, when running
  /// with registrations closed, slot > grid size, slot taken, or no free slot. Returns the slot (1-based).
  /// The first attempt that gets past the first checks moves Ready -> Stopped at the end of the next step.
  Result<int> register_robot(const std::string& name, int requested_slot = 0,
                             const std::array<double, NumIrSensors>& ir_angles_deg = DefaultIrAnglesDeg);
  /// A viewer registered: like a robot registration, it moves Ready -> Stopped at the end of the next step.
  void register_viewer();
  /// Queue one Actions datagram for the next step. Returns false (and drops it) if the slot is not
  /// registered.
  bool set_command(int slot, RobotCommand command);
  /// Viewer Start: effective only when Stopped (state changes at the end of the next step).
  void start();
  /// Viewer Stop: effective only when Running.
  void stop();
  /// Viewer remove: the robot becomes Removed at the end of the next step.
  void remove(int slot);
  /// Places a robot (tests, scenario set-up). Does not advance time; sensors see it from the next step.
  void teleport(int slot, Pose pose);

  /// Gets each robot's frame during a step, as soon as it is built (slot order, before the state update).
  using FrameSink = std::function<void(int slot, const SensorFrame& frame)>;

  /// Computes now what scoring would otherwise compute when it is first needed: under the cooperative rules,
  /// the path length from grid slot 1 to the beacon (PROTOCOL.md 9.4), a search of the lab's free space that
  /// takes ~10 ms on the largest official maze. A server calls it before the run, so that no cycle waits for
  /// it. Changes no result.
  void prepare_scoring();

  /// One cycle in the order of PROTOCOL.md 4. The only function that advances time. Each robot's sensors,
  /// score and frame are done robot by robot (none of them reads another robot's), and `on_frame` (if set)
  /// gets the frame right then; the results are those of any other order.
  void step(const FrameSink& on_frame = {});

  /// The Measures produced by the last step for this slot; nullptr if it got none (unregistered, Removed).
  [[nodiscard]] const SensorFrame* frame(int slot) const;
  /// What happened during the last step (cleared when the next step starts).
  [[nodiscard]] const std::vector<Event>& events() const { return events_; }

  [[nodiscard]] Tick time() const { return time_; }
  [[nodiscard]] SimState state() const { return state_; }
  [[nodiscard]] SimState next_state() const { return next_state_; }
  /// Number of grid slots (maximum number of robots).
  [[nodiscard]] int slot_count() const;
  [[nodiscard]] bool registered(int slot) const;
  /// Precondition: registered(slot).
  [[nodiscard]] RobotStatus status(int slot) const;
  /// Number of collision episodes of the robot so far. Precondition: registered(slot).
  [[nodiscard]] int collisions(int slot) const;
  [[nodiscard]] Vec2 gps_offset() const { return gps_offset_; }
  [[nodiscard]] const Lab& lab() const { return lab_; }
  [[nodiscard]] const LabGeometry& geometry() const { return geometry_; }
  [[nodiscard]] const SimParameters& parameters() const { return params_; }
  /// Running FNV-1a hash of every step's time, states, true poses, scores and frames (determinism tests).
  [[nodiscard]] std::uint64_t trace_hash() const { return hash_; }

 private:
  struct Robot;
  struct PendingMessage {
    Tick deliver_at = 0;  ///< step counter value at which it is delivered
    int from = 0;
    std::string text;
  };
  Robot& robot(int slot);
  const Robot& robot(int slot) const;

  void read_actions();
  void move_robots();
  void check_collisions();
  void update_sensors(Robot& r);
  void count_collision_episode(Robot& r);
  void update_score_cooperative(Robot& r);
  void update_score_competitive(Robot& r);
  /// The Say texts delivered in this step, by speaker slot.
  [[nodiscard]] std::vector<const PendingMessage*> due_messages() const;
  void build_frame(Robot& r, const std::vector<const PendingMessage*>& due);
  void update_states();
  void update_state_cooperative(Robot& r);
  void update_state_competitive(Robot& r);
  void hash_step();

  [[nodiscard]] int lowest_target_at(Vec2 p) const;
  [[nodiscard]] bool inside_target(Vec2 p, std::size_t target) const;
  [[nodiscard]] bool team_on_target0() const;
  [[nodiscard]] bool team_visited_target0() const;
  [[nodiscard]] double path_from_start(const Robot& r, Vec2 to) const;
  double& home_to_target_distance();

  Lab lab_;
  Grid grid_;
  SimParameters params_;
  WorldOptions options_;
  std::uint64_t seed_;
  LabGeometry geometry_;
  Vec2 gps_offset_;
  std::vector<Robot> robots_;  ///< one per grid slot; index = slot - 1
  Tick time_ = 0;
  SimState state_ = SimState::Ready;
  SimState next_state_ = SimState::Ready;
  std::vector<Event> events_;
  std::optional<double> home_to_target_;  ///< lazily computed path length, grid slot 1 -> beacon 0
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
  std::vector<PendingMessage> in_flight_;  ///< message_latency extension
  Tick step_count_ = 0;                    ///< steps executed (advances also when not running)
};

}  // namespace tbots::sim
