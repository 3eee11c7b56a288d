#include "tbots/sim/world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <utility>

#include "sim/fifo.hpp"
#include "tbots/sim/trace_hasher.hpp"

namespace tbots::sim {
namespace {

double clamp_power(double p) {
  return std::clamp(p, -MaxMotorPower, MaxMotorPower);
}

// Rounding of the official sensors: floor(x + 0.5).
int round_deg(double rad) {
  return static_cast<int>(std::floor(rad * 180.0 / Pi + 0.5));
}
double round_tenth(double x) {
  return std::floor(10.0 * x + 0.5) / 10.0;
}

bool blocked(RobotState s) {
  return s == RobotState::Stopped || s == RobotState::Finished || s == RobotState::Removed;
}

}  // namespace

const char* to_string(SimState state) {
  switch (state) {
    case SimState::Ready:
      return "Ready";
    case SimState::Stopped:
      return "Stopped";
    case SimState::Running:
      return "Running";
    case SimState::Finished:
      return "Finished";
  }
  return "?";
}

const char* to_string(RobotState state) {
  switch (state) {
    case RobotState::Stopped:
      return "Stopped";
    case RobotState::Running:
      return "Running";
    case RobotState::Waiting:
      return "Waiting";
    case RobotState::Returning:
      return "Returning";
    case RobotState::Finished:
      return "Finished";
    case RobotState::Removed:
      return "Removed";
  }
  return "?";
}

struct World::Robot {
  bool present = false;
  std::string name;
  int slot = 0;
  Pose pose;
  Pose next;
  double vel = 0.0;  ///< linear speed of the last motion step (blame rule)
  double left_in = 0.0, right_in = 0.0, left_out = 0.0, right_out = 0.0;
  std::array<double, NumIrSensors> ir_angle_rad{};

  Leds leds;
  bool received_returning_led = false;
  bool remove_requested = false;
  RobotState state = RobotState::Stopped;
  RobotState unstopped = RobotState::Running;

  bool collision_wall = false;
  bool collision_robot = false;
  bool collision_prev = false;
  int collision_count = 0;
  long penalties = 0;
  long score = 0;
  long arrival_time = 0;
  long start_returning = 0;
  long returning_time = 0;
  double dist_at_arrival = 0.0;  ///< competitive rules
  std::vector<bool> visited;

  std::string say;
  int n_requests = 0;
  bool req_collision = false, req_ground = false, req_compass = false;
  std::array<bool, NumIrSensors> req_ir{};
  std::vector<bool> req_beacon;

  Fifo<bool> f_collision{0};
  Fifo<int> f_ground{0};
  Fifo<int> f_compass{0};
  std::array<Fifo<double>, NumIrSensors> f_ir{Fifo<double>{0}, Fifo<double>{0}, Fifo<double>{0},
                                              Fifo<double>{0}};
  std::vector<Fifo<std::optional<int>>> f_beacon;
  Vec2 gps{};

  Rng motor_rng{0}, ir_rng{0}, beacon_rng{0}, compass_rng{0}, gps_rng{0}, radio_rng{0};

  std::vector<RobotCommand> pending;
  SensorFrame frame;
  bool has_frame = false;

  [[nodiscard]] bool collided() const { return collision_wall || collision_robot; }
  [[nodiscard]] int n_visited() const {
    return static_cast<int>(std::count(visited.begin(), visited.end(), true));
  }
};

World::World(Lab lab, Grid grid, SimParameters parameters, std::uint64_t seed, WorldOptions options)
    : lab_(std::move(lab)),
      grid_(std::move(grid)),
      params_(std::move(parameters)),
      options_(options),
      seed_(seed),
      geometry_(lab_),
      robots_(grid_.positions.size()) {
  assert(params_.validate().ok() && "World: invalid SimParameters");
  if (options_.gps_offset) {
    gps_offset_ = *options_.gps_offset;
  } else {
    Rng offset_rng = Rng::derive(seed_, "gps", 0);
    gps_offset_.x = offset_rng.uniform(0.0, 1000.0);
    gps_offset_.y = offset_rng.uniform(0.0, 1000.0);
  }
}

World::~World() = default;
World::World(const World& other) = default;
World& World::operator=(const World& other) = default;
World::World(World&& other) noexcept = default;
World& World::operator=(World&& other) noexcept = default;

World::Robot& World::robot(int slot) {
  assert(slot >= 1 && slot <= slot_count());
  return robots_[static_cast<std::size_t>(slot - 1)];
}
const World::Robot& World::robot(int slot) const {
  assert(slot >= 1 && slot <= slot_count());
  return robots_[static_cast<std::size_t>(slot - 1)];
}

int World::slot_count() const {
  return static_cast<int>(robots_.size());
}

bool World::registered(int slot) const {
  return slot >= 1 && slot <= slot_count() && robot(slot).present;
}

Result<int> World::register_robot(const std::string& name, int requested_slot,
                                  const std::array<double, NumIrSensors>& ir_angles_deg) {
  if (grid_.positions.empty()) return Error{"registration", "no grid"};
  if (state_ == SimState::Running && !options_.registrations_open) {
    return Error{"registration", "registrations closed while running"};
  }
  if (state_ == SimState::Ready) next_state_ = SimState::Stopped;
  int slot = requested_slot;
  if (slot < 0 || slot > slot_count()) return Error{"registration", "slot out of range"};
  if (slot == 0) {
    for (int s = 1; s <= slot_count() && slot == 0; ++s) {
      if (!robot(s).present) slot = s;
    }
    if (slot == 0) return Error{"registration", "no free slot"};
  } else if (robot(slot).present) {
    return Error{"registration", "slot " + std::to_string(slot) + " taken"};
  }

  Robot& r = robot(slot);
  r = Robot{};
  r.present = true;
  r.name = name;
  r.slot = slot;
  const GridPosition& start = grid_.positions[static_cast<std::size_t>(slot - 1)];
  r.pose = Pose{start.position, start.dir_deg * Pi / 180.0};
  r.next = r.pose;
  for (std::size_t i = 0; i < ir_angles_deg.size(); ++i) r.ir_angle_rad[i] = ir_angles_deg[i] * Pi / 180.0;
  const std::size_t n_targets = lab_.targets.size();
  r.visited.assign(n_targets, false);
  if (params_.rules == Rules::Cooperative) {
    r.penalties =
        static_cast<long>(params_.target_reward) * (static_cast<long>(n_targets) - 1) + params_.home_reward;
  } else {
    r.penalties = 100 + 100 * static_cast<long>(n_targets);
  }
  r.f_collision = Fifo<bool>(params_.collision_latency);
  r.f_ground = Fifo<int>(params_.ground_latency);
  r.f_compass = Fifo<int>(params_.compass_latency);
  for (auto& f : r.f_ir) f = Fifo<double>(params_.obstacle_latency);
  r.f_beacon.assign(lab_.beacons.size(), Fifo<std::optional<int>>(params_.beacon_latency));
  r.req_beacon.assign(lab_.beacons.size(), false);
  const auto index = static_cast<std::uint64_t>(slot);
  r.motor_rng = Rng::derive(seed_, "motor", index);
  r.ir_rng = Rng::derive(seed_, "ir", index);
  r.beacon_rng = Rng::derive(seed_, "beacon", index);
  r.compass_rng = Rng::derive(seed_, "compass", index);
  r.gps_rng = Rng::derive(seed_, "gps", index);
  r.radio_rng = Rng::derive(seed_, "radio", index);
  return slot;
}

void World::register_viewer() {
  if (state_ == SimState::Ready) next_state_ = SimState::Stopped;
}

bool World::set_command(int slot, RobotCommand command) {
  if (!registered(slot)) return false;
  robot(slot).pending.push_back(std::move(command));
  return true;
}

void World::start() {
  if (state_ == SimState::Stopped) next_state_ = SimState::Running;
}

void World::stop() {
  if (state_ == SimState::Running) next_state_ = SimState::Stopped;
}

void World::remove(int slot) {
  if (registered(slot)) robot(slot).remove_requested = true;
}

void World::teleport(int slot, Pose pose) {
  assert(registered(slot));
  robot(slot).pose = pose;
  robot(slot).next = pose;
}

const SensorFrame* World::frame(int slot) const {
  if (!registered(slot) || !robot(slot).has_frame) return nullptr;
  return &robot(slot).frame;
}

RobotStatus World::status(int slot) const {
  assert(registered(slot));
  const Robot& r = robot(slot);
  RobotStatus s;
  s.name = r.name;
  s.slot = r.slot;
  s.pose = r.pose;
  s.state = r.state;
  s.leds = r.leds;
  s.score.score = r.score;
  s.score.arrival_time = r.arrival_time;
  s.score.returning_time = r.returning_time;
  s.score.collisions = r.collision_count;
  s.score.collision = r.collided();
  for (const bool v : r.visited) s.score.visited_mask.push_back(v ? '1' : '0');
  return s;
}

int World::collisions(int slot) const {
  return robot(slot).collision_count;
}

// ---- step ------------------------------------------------------------------------------------------------

void World::step(const FrameSink& on_frame) {
  events_.clear();
  ++step_count_;
  read_actions();
  const bool running = state_ == SimState::Running;
  if (running) {
    ++time_;
    move_robots();
  }
  const std::vector<const PendingMessage*> due = due_messages();
  for (Robot& r : robots_) {
    if (r.present && r.state != RobotState::Removed) update_sensors(r);
    if (running && r.present) {
      if (params_.rules == Rules::Cooperative) {
        update_score_cooperative(r);
      } else {
        update_score_competitive(r);
      }
    }
    build_frame(r, due);
    if (on_frame && r.has_frame) on_frame(r.slot, r.frame);
  }
  std::erase_if(in_flight_, [this](const PendingMessage& m) { return m.deliver_at <= step_count_; });
  update_states();
  hash_step();
}

void World::read_actions() {
  const int limit = params_.n_requests_per_cycle;
  for (Robot& r : robots_) {
    if (!r.present) continue;
    r.received_returning_led = false;
    r.say.clear();
    r.n_requests = 0;
    r.req_collision = r.req_ground = r.req_compass = false;
    r.req_ir.fill(false);
    std::fill(r.req_beacon.begin(), r.req_beacon.end(), false);
    for (RobotCommand& c : r.pending) {
      if (c.left) r.left_in = clamp_power(*c.left);
      if (c.right) r.right_in = clamp_power(*c.right);
      if (c.end_led) r.leds.end = *c.end_led;
      if (c.returning_led) {
        r.leds.returning = *c.returning_led;
        r.received_returning_led = true;
      }
      if (c.visiting_led) r.leds.visiting = *c.visiting_led;
      for (const std::string& name : c.sensor_requests) {
        // The limit is checked before the name is looked up (so even unknown names are "refused" then).
        if (r.n_requests >= limit) {
          events_.push_back(Event{time_, EventKind::RequestRefused, r.slot, false, false, r.state, r.state,
                                  state_, state_, name});
          continue;
        }
        bool known = true;
        if (name == "Collision") {
          r.req_collision = true;
        } else if (name == "Ground") {
          r.req_ground = true;
        } else if (name == "Compass") {
          r.req_compass = true;
        } else if (name == "GPS") {
          // known, never requestable: counts against the limit
        } else if (name.size() == 9 && name.compare(0, 8, "IRSensor") == 0 && name[8] >= '0' &&
                   name[8] < '0' + NumIrSensors) {
          r.req_ir[static_cast<std::size_t>(name[8] - '0')] = true;
        } else if (name.size() > 6 && name.compare(0, 6, "Beacon") == 0) {
          known = false;
          for (std::size_t b = 0; b < r.req_beacon.size(); ++b) {
            if (name.compare(6, std::string::npos, std::to_string(b)) == 0) {
              r.req_beacon[b] = true;
              known = true;
            }
          }
        } else {
          known = false;
        }
        if (known) {
          ++r.n_requests;
        } else {
          events_.push_back(Event{time_, EventKind::UnknownSensor, r.slot, false, false, r.state, r.state,
                                  state_, state_, name});
        }
      }
      if (c.say && c.say->size() <= MaxSayLength) r.say = *c.say;
    }
    r.pending.clear();
    if (!r.say.empty()) {
      events_.push_back(
          Event{time_, EventKind::Said, r.slot, false, false, r.state, r.state, state_, state_, r.say});
      const bool over_budget = params_.message_bytes_per_cycle > 0 &&
                               r.say.size() > static_cast<std::size_t>(params_.message_bytes_per_cycle);
      if (!over_budget)
        in_flight_.push_back(PendingMessage{step_count_ + params_.message_latency, r.slot, r.say});
    }
  }
}

void World::move_robots() {
  const double sigma = params_.motors_noise;
  for (Robot& r : robots_) {
    if (!r.present || r.state == RobotState::Removed) continue;
    // Left wheel draws its noise first (the official order is compiler-dependent; PROTOCOL.md 13.5).
    r.left_out = (0.5 * r.left_in + 0.5 * r.left_out) * (r.motor_rng.normal(100.0, sigma) / 100.0);
    r.right_out = (0.5 * r.right_in + 0.5 * r.right_out) * (r.motor_rng.normal(100.0, sigma) / 100.0);
    r.vel = (r.right_out + r.left_out) / 2.0;
    const double rot = (r.right_out - r.left_out) / (2.0 * RobotRadius);
    const double theta = r.pose.heading_rad;
    r.next.position = {r.pose.position.x + r.vel * std::cos(theta),
                       r.pose.position.y + r.vel * std::sin(theta)};
    r.next.heading_rad = wrap_once(theta + rot);
  }
  check_collisions();
  for (Robot& r : robots_) {
    if (!r.present || blocked(r.state)) continue;
    if (r.collided()) {
      r.pose.heading_rad = r.next.heading_rad;
    } else {
      r.pose = r.next;
    }
  }
}

namespace {

// The blame rule: moving towards p, with the deviation taken without wrapping (official isMovingTowards).
bool moving_towards(Vec2 c, double heading, double vel, Vec2 p) {
  if (c == p) return false;
  const double alpha = std::fabs(std::atan2(p.y - c.y, p.x - c.x) - heading);
  if (vel > 0.0) return alpha < Pi / 2.0 || alpha > 3.0 * Pi / 2.0;
  if (vel < 0.0) return alpha > Pi / 2.0 && alpha < 3.0 * Pi / 2.0;
  return false;
}

}  // namespace

void World::check_collisions() {
  for (Robot& r : robots_) {
    if (!r.present || r.state == RobotState::Removed) continue;
    r.collision_wall = geometry_.edge_distance(r.next.position) < RobotRadius;
    r.collision_robot = false;
  }
  if (!options_.robot_collisions) return;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& a = robots_[i];
    if (!a.present || a.state == RobotState::Removed) continue;
    for (std::size_t j = i + 1; j < robots_.size(); ++j) {
      Robot& b = robots_[j];
      if (!b.present || b.state == RobotState::Removed) continue;
      if (point_distance(a.next.position, b.next.position) >= 2.0 * RobotRadius) continue;
      if (moving_towards(a.pose.position, a.pose.heading_rad, a.vel, b.pose.position))
        a.collision_robot = true;
      if (moving_towards(b.pose.position, b.pose.heading_rad, b.vel, a.pose.position))
        b.collision_robot = true;
    }
  }
}

void World::update_sensors(Robot& r) {
  const Vec2 c = r.pose.position;
  const double heading = r.pose.heading_rad;

  r.f_collision.push(r.collided());

  int ground = -1;
  for (std::size_t t = 0; t < lab_.targets.size(); ++t) {
    if (inside_target(c, t)) ground = static_cast<int>(t);  // highest index wins (official sensor loop)
  }
  r.f_ground.push(ground);

  r.f_compass.push(
      round_deg(wrap_once(heading + r.compass_rng.normal(0.0, deg_to_rad(params_.compass_noise)))));

  for (std::size_t i = 0; i < NumIrSensors; ++i) {
    const double mount = r.ir_angle_rad[i];
    const Vec2 p{c.x + RobotRadius * std::cos(mount + heading),
                 c.y + RobotRadius * std::sin(mount + heading)};
    const double theta = wrap_once(heading + mount);
    std::optional<double> best = geometry_.cone_distance(p, theta, IrHalfAperture);
    const auto consider = [&best](std::optional<double> d) {
      if (d && (!best || *d < *best)) best = d;
    };
    if (options_.robot_collisions) {
      for (const Robot& o : robots_) {
        if (!o.present || o.state == RobotState::Removed || &o == &r) continue;
        const Vec2 oc = o.pose.position;
        double delta = std::fabs(theta - direction_to(p, oc));
        if (delta > Pi) delta = 2.0 * Pi - delta;
        const double dist = point_distance(p, oc);
        const double margin = std::asin(RobotRadius / dist);
        if (delta > IrHalfAperture + margin) continue;  // not seen (false for NaN, as the official code)
        if (delta <= IrHalfAperture) {
          consider(dist - RobotRadius);
        } else {
          const double psi = delta - IrHalfAperture;
          const double side = dist * std::sin(psi);
          consider(dist * std::cos(psi) - std::sqrt(RobotRadius * RobotRadius - side * side));
        }
      }
    }
    const double ideal = (best && *best > 0.01) ? 1.0 / *best : 100.0;
    r.f_ir[i].push(round_tenth(ideal + r.ir_rng.normal(0.0, params_.obstacle_noise)));
  }

  r.gps = {round_tenth((c.x + r.gps_rng.normal(0.0, params_.gps_lin_noise)) + gps_offset_.x),
           round_tenth((c.y + r.gps_rng.normal(0.0, params_.gps_lin_noise)) + gps_offset_.y)};

  for (std::size_t b = 0; b < lab_.beacons.size(); ++b) {
    const Beacon& beacon = lab_.beacons[b];
    const double direction = direction_to(c, beacon.position);
    const double delta = wrap_once(direction - heading);
    const double dist = point_distance(c, beacon.position);
    std::optional<int> value;
    if (dist <= params_.beacon_range) {
      const auto shadow = geometry_.ray_distance(c, direction, beacon.height);
      if (!(shadow && *shadow < dist)) {
        const double noisy = wrap_once(delta + r.beacon_rng.normal(0.0, deg_to_rad(params_.beacon_noise)));
        if (std::fabs(noisy) <= params_.beacon_aperture) value = round_deg(noisy);
      }
    }
    r.f_beacon[b].push(value);
  }
}

bool World::inside_target(Vec2 p, std::size_t target) const {
  if (target >= lab_.targets.size()) return false;
  const Target& t = lab_.targets[target];
  return point_distance(p, t.position) <= t.radius - RobotRadius;
}

int World::lowest_target_at(Vec2 p) const {
  for (std::size_t t = 0; t < lab_.targets.size(); ++t) {
    if (inside_target(p, t)) return static_cast<int>(t);
  }
  return -1;
}

bool World::team_on_target0() const {
  for (const Robot& r : robots_) {
    if (r.present && !inside_target(r.pose.position, 0)) return false;
  }
  return true;
}

bool World::team_visited_target0() const {
  for (const Robot& r : robots_) {
    if (!r.present) continue;
    const bool visited = !r.visited.empty() && r.visited[0];
    if (!(visited || (inside_target(r.pose.position, 0) && r.leds.visiting))) return false;
  }
  return true;
}

void World::prepare_scoring() {
  if (params_.rules == Rules::Cooperative) home_to_target_distance();
}

double& World::home_to_target_distance() {
  if (!home_to_target_) {
    home_to_target_ = 0.0;
    if (!grid_.positions.empty() && !lab_.beacons.empty()) {
      home_to_target_ =
          geometry_.path_distance(grid_.positions.front().position, lab_.beacons.front().position)
              .value_or(0.0);
    }
  }
  return *home_to_target_;
}

double World::path_from_start(const Robot& r, Vec2 to) const {
  const Vec2 from = grid_.positions[static_cast<std::size_t>(r.slot - 1)].position;
  return geometry_.path_distance(from, to).value_or(0.0);
}

void World::count_collision_episode(Robot& r) {
  // An episode is counted (and penalised) on the rising edge of the flag only (PROTOCOL.md 5.4).
  if (r.collided() && !r.collision_prev) {
    r.penalties += params_.collision_wall_penalty * (r.collision_wall ? 1 : 0) +
                   params_.collision_robot_penalty * (r.collision_robot ? 1 : 0);
    ++r.collision_count;
    events_.push_back(Event{time_,
                            EventKind::CollisionStarted,
                            r.slot,
                            r.collision_wall,
                            r.collision_robot,
                            r.state,
                            r.state,
                            state_,
                            state_,
                            {}});
  }
  r.collision_prev = r.collided();
}

void World::update_score_cooperative(Robot& r) {
  if (r.state == RobotState::Removed || r.state == RobotState::Finished) return;
  count_collision_episode(r);

  const long t = time_;
  switch (r.state) {
    case RobotState::Running:
    case RobotState::Waiting: {
      r.score = r.penalties;  // the arrival-time term is hard-wired to 0 (PROTOCOL.md 9.4)
      if (r.leds.visiting && lowest_target_at(r.pose.position) == 0 && r.state == RobotState::Running) {
        r.visited[0] = true;
        const long tr = params_.target_reward;
        const long sim_time = params_.sim_time;
        const long key_time = params_.key_time;
        if (t < key_time || key_time >= sim_time) {
          r.penalties -= tr;
        } else {
          r.penalties -= tr / 2 + tr / 2 * (sim_time - t) / (sim_time - key_time);
        }
        r.arrival_time = t;
        r.score = r.penalties;
      }
      if (r.n_visited() == 0 && r.state == RobotState::Running) r.arrival_time = t;
      if (r.n_visited() == 1) r.start_returning = t;
      break;
    }
    case RobotState::Returning: {
      r.returning_time = t - r.start_returning;
      if (r.leds.end && lowest_target_at(r.pose.position) == 1) {
        r.visited[1] = true;
        r.penalties -= params_.home_reward;
      }
      const double d = home_to_target_distance();
      long term = 0;
      if (static_cast<double>(r.returning_time) >= d / MaxMotorPower) {
        term = (r.returning_time - static_cast<long>(d / MaxMotorPower)) / params_.return_time_penalty;
      }
      r.score = r.penalties + term;
      break;
    }
    case RobotState::Stopped:
    case RobotState::Finished:
    case RobotState::Removed:
      break;
  }
}

void World::update_score_competitive(Robot& r) {
  if (r.state == RobotState::Removed || r.state == RobotState::Finished) return;
  count_collision_episode(r);

  const long t = time_;
  const auto all_visited = [&r] {
    return std::all_of(r.visited.begin(), r.visited.end(), [](bool v) { return v; });
  };
  const auto distance_term = [&] {
    if (r.dist_at_arrival <= 0.0) return 0L;
    return static_cast<long>(100.0 * path_from_start(r, r.pose.position) / r.dist_at_arrival);
  };
  const auto return_term = [&] {
    if (static_cast<double>(r.returning_time) < r.dist_at_arrival / MaxMotorPower) return 0L;
    return (r.returning_time - static_cast<long>(r.dist_at_arrival / MaxMotorPower)) /
           params_.return_time_penalty;
  };
  const auto visit = [&] {
    const int target = lowest_target_at(r.pose.position);
    if (target >= 0) {
      if (!r.visited[static_cast<std::size_t>(target)]) {
        r.visited[static_cast<std::size_t>(target)] = true;
        r.penalties -= 100;
      }
    } else {
      r.penalties += 5;
    }
  };
  const auto begin_return = [&] {
    r.dist_at_arrival = path_from_start(r, r.pose.position);
    r.start_returning = t;
    r.returning_time = 0;
  };
  const bool on_target = lowest_target_at(r.pose.position) >= 0;
  switch (r.state) {
    case RobotState::Running:
      r.score = r.penalties;
      if (r.leds.end && on_target && all_visited()) {
        begin_return();
        r.arrival_time = t;
        r.score = r.penalties + distance_term() + return_term();
      } else if (r.leds.returning && on_target && all_visited()) {
        begin_return();
        r.penalties -= 100;
        r.score = r.penalties + distance_term() + return_term();
      } else if (r.leds.visiting) {
        visit();
        r.score = 100 + r.penalties;
      }
      if (r.n_visited() == 0) r.arrival_time = t;
      break;
    case RobotState::Returning:
      if (t == params_.sim_time && !r.leds.end) r.penalties += 15;
      r.returning_time = t - r.start_returning;
      r.score = r.penalties + distance_term() + return_term();
      if (r.leds.returning && r.received_returning_led && on_target && all_visited()) {
        begin_return();
        r.score = r.penalties + distance_term() + return_term();
      } else if (r.leds.visiting) {
        visit();
        r.score = r.penalties + distance_term() + return_term();
      }
      break;
    case RobotState::Stopped:
    case RobotState::Waiting:
    case RobotState::Finished:
    case RobotState::Removed:
      break;
  }
}

std::vector<const World::PendingMessage*> World::due_messages() const {
  std::vector<const PendingMessage*> due;
  for (const PendingMessage& m : in_flight_) {
    if (m.deliver_at == step_count_ && registered(m.from)) due.push_back(&m);
  }
  std::stable_sort(due.begin(), due.end(),
                   [](const PendingMessage* a, const PendingMessage* b) { return a->from < b->from; });
  return due;
}

void World::build_frame(Robot& r, const std::vector<const PendingMessage*>& due) {
  r.has_frame = r.present && r.state != RobotState::Removed;
  if (!r.has_frame) return;
  const bool compass_on = params_.compass_sensor.value_or(true);
  const bool beacon_on = params_.beacon_sensor.value_or(true);
  const bool gps_on = options_.gps_forced_on || params_.gps;
  SensorFrame& f = r.frame;
  f = SensorFrame{};
  f.time = time_;
  if (!params_.collision_requestable || r.req_collision) f.collision = r.f_collision.front().value_or(false);
  if (compass_on && (!params_.compass_requestable || r.req_compass))
    f.compass_deg = r.f_compass.front().value_or(0);
  if (!params_.ground_requestable || r.req_ground) f.ground = r.f_ground.front().value_or(-1);
  for (std::size_t i = 0; i < NumIrSensors; ++i) {
    if (!params_.obstacle_requestable || r.req_ir[i]) f.ir[i] = r.f_ir[i].front().value_or(0.0);
  }
  if (beacon_on) {
    for (std::size_t b = 0; b < r.f_beacon.size(); ++b) {
      if (params_.beacon_requestable && !r.req_beacon[b]) continue;
      const auto& slot_value = r.f_beacon[b].front();
      f.beacons.push_back(BeaconFrame{static_cast<int>(b), slot_value ? *slot_value : std::nullopt});
    }
  }
  if (gps_on) f.gps = r.gps;
  for (const PendingMessage* m : due) {
    // The speaker's radio stream is drawn listener by listener, in slot order.
    Robot& speaker = robot(m->from);
    if (point_distance(speaker.pose.position, r.pose.position) >= MessageRange) continue;
    if (params_.message_loss > 0.0 && speaker.radio_rng.bernoulli(params_.message_loss)) continue;
    f.messages.push_back(HeardMessage{m->from, m->text});
  }
  if (params_.score_sensor) f.score = status(r.slot).score;
  f.leds = r.leds;
  f.buttons = Buttons{next_state_ == SimState::Running, next_state_ == SimState::Stopped};
}

void World::update_states() {
  if (params_.sim_time > 0 && time_ >= params_.sim_time) next_state_ = SimState::Finished;
  if (next_state_ != state_) {
    Event e{time_,
            EventKind::SimStateChanged,
            0,
            false,
            false,
            RobotState::Stopped,
            RobotState::Stopped,
            state_,
            next_state_,
            {}};
    events_.push_back(std::move(e));
    state_ = next_state_;
  }
  for (Robot& r : robots_) {
    if (!r.present) continue;
    const RobotState before = r.state;
    if (params_.rules == Rules::Cooperative) {
      update_state_cooperative(r);
    } else {
      update_state_competitive(r);
    }
    if (r.state != before) {
      events_.push_back(
          Event{time_, EventKind::StateChanged, r.slot, false, false, before, r.state, state_, state_, {}});
    }
  }
}

void World::update_state_cooperative(Robot& r) {
  const auto team_ready = [this] { return team_visited_target0() && team_on_target0(); };
  const auto go_returning = [&r] {
    r.leds.returning = true;
    r.received_returning_led = true;
    r.state = RobotState::Returning;
  };
  switch (r.state) {
    case RobotState::Running:
      if (r.remove_requested) {
        r.state = RobotState::Removed;
      } else if (state_ == SimState::Stopped) {
        r.unstopped = r.state;
        r.state = RobotState::Stopped;
      } else if (r.leds.visiting) {
        if (lowest_target_at(r.pose.position) == 0) {
          if (team_ready()) {
            go_returning();
          } else {
            r.state = RobotState::Waiting;
          }
        } else {
          r.state = RobotState::Finished;
        }
      } else if (r.leds.end) {
        r.state = RobotState::Finished;
      }
      break;
    case RobotState::Waiting:
      if (r.remove_requested) {
        r.state = RobotState::Removed;
      } else if (state_ == SimState::Stopped) {
        r.unstopped = r.state;
        r.state = RobotState::Stopped;
      } else if (team_ready()) {
        go_returning();
      } else if (r.leds.end) {
        r.state = RobotState::Finished;
      }
      break;
    case RobotState::Returning:
      if (r.remove_requested) {
        r.state = RobotState::Removed;
      } else if (state_ == SimState::Stopped) {
        r.unstopped = r.state;
        r.state = RobotState::Stopped;
      } else if (r.leds.end) {
        r.state = RobotState::Finished;
      }
      break;
    case RobotState::Stopped:
      if (r.remove_requested) {
        r.state = RobotState::Removed;
      } else if (state_ != SimState::Stopped) {
        r.state = r.unstopped;
      }
      break;
    case RobotState::Finished:
      if (r.remove_requested) r.state = RobotState::Removed;
      break;
    case RobotState::Removed:
      break;
  }
}

void World::update_state_competitive(Robot& r) {
  const auto all_visited = [&r] {
    return std::all_of(r.visited.begin(), r.visited.end(), [](bool v) { return v; });
  };
  switch (r.state) {
    case RobotState::Running:
      if (r.remove_requested) {
        r.state = RobotState::Removed;
      } else if (state_ == SimState::Stopped) {
        r.unstopped = r.state;
        r.state = RobotState::Stopped;
      } else if (r.leds.end) {
        r.state = RobotState::Finished;
      } else if (r.leds.returning) {
        r.state = (lowest_target_at(r.pose.position) != -1 && all_visited()) ? RobotState::Returning
                                                                             : RobotState::Finished;
      }
      break;
    case RobotState::Returning:
      if (r.remove_requested) {
        r.state = RobotState::Removed;
      } else if (state_ == SimState::Stopped) {
        r.unstopped = r.state;
        r.state = RobotState::Stopped;
      } else if (r.leds.end) {
        r.state = RobotState::Finished;
      }
      break;
    case RobotState::Stopped:
      if (r.remove_requested) {
        r.state = RobotState::Removed;
      } else if (state_ != SimState::Stopped) {
        r.state = r.unstopped;
      }
      break;
    case RobotState::Waiting:  // not used by the competitive rules
    case RobotState::Finished:
      if (r.remove_requested) r.state = RobotState::Removed;
      break;
    case RobotState::Removed:
      break;
  }
}

void World::hash_step() {
  TraceHasher h(hash_);
  h.add(time_);
  h.add(static_cast<int>(state_));
  for (const Robot& r : robots_) {
    if (!r.present) continue;
    h.add(r.slot);
    h.add(static_cast<int>(r.state));
    h.add(r.pose.position.x);
    h.add(r.pose.position.y);
    h.add(r.pose.heading_rad);
    h.add(r.score);
    h.add(r.collision_count);
    h.add(r.leds.end);
    h.add(r.leds.returning);
    h.add(r.leds.visiting);
    if (!r.has_frame) continue;
    const SensorFrame& f = r.frame;
    h.add(f.collision.value_or(false));
    h.add(f.compass_deg.value_or(1000));
    h.add(f.ground.value_or(1000));
    for (const auto& v : f.ir) h.add(v.value_or(-1000.0));
    for (const BeaconFrame& b : f.beacons) h.add(b.value_deg.value_or(1000));
    if (f.gps) {
      h.add(f.gps->x);
      h.add(f.gps->y);
    }
    for (const HeardMessage& m : f.messages) {
      h.add(m.from);
      h.add(m.text);
    }
  }
  hash_ = h.value();
}

}  // namespace tbots::sim
