#include "tbots/agent/team_brain.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "tbots/core/angles.hpp"

namespace tbots::agent {
namespace {

// A beacon sighting is only as good as the heading it is added to: use it only when the heading is this good.
constexpr double MaxSightingHeadingSigma = deg_to_rad(8.0);
// IR values at or above this (d <= 1) mark a wall face that is surely inside the arena.
constexpr double ExtentIrValue = 1.0;
// IR values at or above this (d <= 1.25, within ~0.2 at the noise's sigma) place a wall face for border hints.
constexpr double WallHintIrValue = 0.8;
// Spacing of the points a teammate's wall run gives the border hints (half their 0.5-unit bins).
constexpr double HeardWallStep = 0.25;
constexpr std::size_t HistoryLength = 32;
// A teammate's reported position is this recent at most to stand for where it is now (cycles).
constexpr Tick FreshTeammateCycles = 3;
// Two teammates' frame offsets this close (units) are the same border hint.
constexpr double FrameAgreement = 1.0;
// A reading this close to a teammate's near side (units: its GPS filter error plus the value noise) is its.
constexpr double TeammateReadingMargin = 0.35;
// A front IR value at or above this (an obstacle within 0.5 of the perimeter) hands the wheels to the bug
// (for AgentConfig::bug_hold_cycles).
constexpr double NearObstacleValue = 2.0;

team::TeamConfig team_config(const AgentConfig& c) {
  team::TeamConfig t;
  t.own_slot = c.own_slot;
  t.team_size = c.team_size;
  t.ground_report_fresh = c.behaviour.ground_report_fresh;
  return t;
}

navigation::MotorCommand capped(navigation::MotorCommand c, double max_power) {
  c = navigation::clamped(c);
  const double peak = std::max(std::abs(c.left), std::abs(c.right));
  if (peak > max_power && peak > 0.0) c = {c.left * max_power / peak, c.right * max_power / peak};
  return c;
}

// Where the agent mounts the IR sensors: registered so, and read so by the grid and the obstacle memory.
IrMountingDeg mounting_of(const AgentConfig& config) {
  return {0.0, config.ir_side_angle_deg, -config.ir_side_angle_deg, 180.0};
}

AgentConfig with_ir_mounting(AgentConfig config) {
  const IrMountingDeg mounting = mounting_of(config);
  for (std::size_t i = 0; i < mounting.size(); ++i) {
    config.grid.ir_angles_rad[i] = deg_to_rad(mounting[i]);
    config.memory.ir_angles_rad[i] = deg_to_rad(mounting[i]);
  }
  return config;
}

}  // namespace

Status AgentConfig::validate() const {
  if (own_slot < 1 || own_slot > team::MaxSlot) return Error{"slot", "must be in 1..9"};
  if (team_size < 1 || team_size > team::MaxSlot) return Error{"team_size", "must be in 1..9"};
  if (own_slot > team_size) return Error{"slot", "must not exceed team_size"};
  if (bug_hold_cycles < 0) return Error{"bug_hold_cycles", "must be >= 0"};
  if (map_reset_cycles < 0) return Error{"map_reset_cycles", "must be >= 0"};
  if (!(ir_side_angle_deg > 0.0 && ir_side_angle_deg < 180.0)) {
    return Error{"ir_side_angle", "must be in (0, 180) degrees"};
  }
  if (!(path_tracker.heading_gain > 0.0)) return Error{"path_heading_gain", "must be > 0"};
  if (!(target_line_tie_break >= 0.0)) return Error{"plan_line_tie_break", "must be >= 0"};
  for (const PointTrackerConfig* t : {&tracker, &path_tracker}) {
    if (!(t->heading_deadband_rad >= 0.0 && t->heading_deadband_rad < 0.5)) {
      return Error{"track_heading_deadband", "must be in [0, 0.5) rad"};
    }
    if (!(t->pursuit_min_distance >= 0.0)) return Error{"path_pursuit_min_distance", "must be >= 0"};
  }
  for (const Status& s :
       {behaviour.validate(), pose.validate(), memory.validate(), bug.validate(), grid.validate(),
        planner.validate(), walls.validate(), stuck.validate(), plan_border.validate()}) {
    if (!s.ok()) return s;
  }
  return ok_status();
}

TeamBrain::TeamBrain(AgentConfig config)
    : config_(with_ir_mounting(std::move(config))),
      filter_(config_.pose),
      memory_(config_.memory),
      bug_(config_.bug),
      grid_(config_.grid),
      planner_(config_.planner),
      walls_(config_.walls),
      team_(team_config(config_)),
      arena_(config_.behaviour.arena_size, config_.behaviour.border_hint_run,
             config_.behaviour.border_hint_single_run, config_.behaviour.border_hint_span,
             config_.behaviour.border_hint_span_reach),
      machine_(config_.behaviour, config_.own_slot),
      stuck_(config_.stuck) {
  assert(config_.validate().ok() && "TeamBrain needs a valid AgentConfig");
}

void TeamBrain::start(const SimParameters& parameters) {
  parameters_ = parameters;
  navigation::SensorSchedulerConfig schedule;
  schedule.requests_per_cycle = std::max(0, parameters.n_requests_per_cycle);
  if (schedule.validate().ok()) scheduler_ = navigation::SensorScheduler(schedule);
  navigation::PoseFilterConfig pose = config_.pose;
  pose.compass_latency = parameters.compass_latency;
  pose.gps_sigma = std::max(parameters.gps_lin_noise, 0.05);
  pose.compass_sigma_rad = std::max(deg_to_rad(parameters.compass_noise), deg_to_rad(0.5));
  pose.motor_noise = std::max(parameters.motors_noise / 100.0, 0.002);
  if (pose.validate().ok()) filter_ = navigation::PoseFilter(pose);
  config_.behaviour.beacon_range = parameters.beacon_range;
}

std::optional<team::Bearing> TeamBrain::sighting(const protocol::Measures& m) const {
  if (m.beacons.empty() || !m.beacons.front().value_deg || history_.empty()) return std::nullopt;
  // The value is BeaconLatency cycles old: pair it with the pose of that cycle.
  const Tick wanted = cycle_ - parameters_.beacon_latency;
  const auto it = std::find_if(history_.begin(), history_.end(), [&](const PastPose& p) { return p.cycle == wanted; });
  const PastPose& then = it != history_.end() ? *it : history_.front();
  if (it == history_.end() && history_.front().cycle > wanted && history_.size() >= HistoryLength) return std::nullopt;
  if (!then.heading_known) return std::nullopt;
  return team::Bearing{then.pose.position, wrap_pi(then.pose.heading_rad + deg_to_rad(*m.beacons.front().value_deg))};
}

void TeamBrain::observe_extent(const navigation::Pose2& pose, const navigation::IrReadings& ir,
                               const navigation::IrReadings& walls) {
  arena_.observe_body(pose.position);
  const bool hints = config_.behaviour.border_hint_run > 0.0;
  for (int i = 0; i < navigation::NumIr; ++i) {
    const auto& v = ir[static_cast<std::size_t>(i)];
    const auto& wall = walls[static_cast<std::size_t>(i)];
    const bool inside = v && *v >= ExtentIrValue;
    const bool face = hints && wall && *wall >= WallHintIrValue;
    if (!inside && !face) continue;
    const double dir = pose.heading_rad + config_.memory.ir_angles_rad[static_cast<std::size_t>(i)];
    // The wall face is within d of the sensor on the perimeter; stop a little short (pose error).
    if (inside) arena_.observe(pose.position + unit(dir) * std::max(0.0, 0.5 + 1.0 / *v - 0.25));
    if (face) arena_.observe_wall(pose.position + unit(dir) * (0.5 + 1.0 / *wall));
  }
  if (hints) arena_.settle_hints();
}

std::optional<double> TeamBrain::teammates_frame_hint(int axis, Tick now) const {
  // The offset most fresh teammates agree on (within a unit); a tie goes to the lowest slot.
  std::vector<double> offsets;
  for (int slot = 1; slot <= config_.team_size; ++slot) {
    const team::TeammateInfo* mate = team_.heard_within(slot, now, FreshTeammateCycles);
    if (mate && mate->frame_offset[static_cast<std::size_t>(axis)]) {
      offsets.push_back(*mate->frame_offset[static_cast<std::size_t>(axis)]);
    }
  }
  std::optional<double> best;
  std::ptrdiff_t best_votes = 0;
  for (const double offset : offsets) {
    const std::ptrdiff_t votes = std::count_if(
        offsets.begin(), offsets.end(), [&](double o) { return std::abs(o - offset) <= FrameAgreement; });
    if (votes > best_votes) {
      best_votes = votes;
      best = offset;
    }
  }
  return best;
}

bool TeamBrain::obstacle_ahead(const navigation::IrReadings& ir, Tick now) {
  bool near = false;
  for (std::size_t i = 0; i < 3; ++i) {  // front, front-left, front-right
    if (ir[i]) recent_ir_[i] = {*ir[i], now};
    if (recent_ir_[i].second + 2 >= now && recent_ir_[i].first >= NearObstacleValue) near = true;
  }
  return near;
}

navigation::IrReadings TeamBrain::without_teammates(const navigation::Pose2& pose, navigation::IrReadings ir,
                                                    Tick now) const {
  for (int i = 0; i < navigation::NumIr; ++i) {
    auto& v = ir[static_cast<std::size_t>(i)];
    if (!v || !(*v > 0.0)) continue;
    const double d = 1.0 / *v;
    const double dir = pose.heading_rad + config_.grid.ir_angles_rad[static_cast<std::size_t>(i)];
    const Vec2 sensor = pose.position + unit(dir) * config_.grid.sensor_offset;
    for (int slot = 1; slot <= config_.team_size && v; ++slot) {
      const team::TeammateInfo* mate = team_.heard_within(slot, now, FreshTeammateCycles);
      if (mate == nullptr) continue;
      const Vec2 rel = mate->position - sensor;
      const double centre_distance = norm(rel);
      if (centre_distance <= navigation::RobotRadius) {
        v.reset();
        continue;
      }
      // The body (radius 0.5) overlaps the +-30 degree cone, and the reading is about as far as its near side.
      const double half_width = std::asin(navigation::RobotRadius / centre_distance);
      const bool in_cone = std::abs(wrap_pi(angle_of(rel) - dir)) <= config_.grid.cone_half_angle_rad + half_width;
      const double near_side = centre_distance - navigation::RobotRadius;
      if (in_cone && d > near_side - TeammateReadingMargin && d < centre_distance + TeammateReadingMargin) v.reset();
    }
  }
  return ir;
}

std::optional<Vec2> TeamBrain::planned_subgoal(const navigation::Pose2& pose, Vec2 goal, Tick now) {
  if (!config_.use_planner || !grid_.initialised()) return std::nullopt;
  const bool to_target = machine_.mode() != behaviour::Mode::Quest;
  if (const auto bounds =
          plan_bounds(arena_, to_target ? std::optional{goal} : std::nullopt, config_.plan_border)) {
    planner_.set_bounds(*bounds);
  }
  // QUEST tours with the planner's own tie-break; heading for the target, plans keep to the straight line.
  planner_.set_line_tie_break(to_target ? config_.target_line_tie_break : config_.planner.line_tie_break);
  const navigation::PlannerStep step = planner_.step(grid_, pose, goal, now);
  goal_unreachable_ = step.status == navigation::PlanStatus::Unreachable &&
                     distance(planner_.last_plan().requested_goal, goal) < 1.0;
  return step.subgoal;
}

void TeamBrain::forget_map_if_unreachable(Tick now) {
  unreachable_cycles_ = goal_unreachable_ ? unreachable_cycles_ + 1 : 0;
  if (config_.map_reset_cycles <= 0 || unreachable_cycles_ < config_.map_reset_cycles) return;
  // 2013 m2 seed 95: a robot that knew the target wandered 600 cycles with no plan; forgetting gets it in.
  grid_.forget();  // in the same place: the grid still holds the arena
  planner_ = navigation::PathPlanner(config_.planner);
  unreachable_cycles_ = 0;
  ++map_resets_;
  notes_.push_back({now, "map forgotten: the goal was unreachable on it for " +
                             std::to_string(config_.map_reset_cycles) + " cycles"});
}

bool TeamBrain::give_walls(const std::function<bool(Vec2)>& is_wall) {
  if (!grid_.initialised()) return false;
  const auto top = static_cast<float>(grid_.config().max_level);
  for (int y = 0; y < grid_.height(); ++y) {
    for (int x = 0; x < grid_.width(); ++x) {
      if (is_wall(grid_.centre({x, y}))) grid_.set_log_odds({x, y}, top);
    }
  }
  return true;
}

std::vector<std::string> TeamBrain::requests(const behaviour::Decision& d) {
  navigation::SensorNeeds needs;
  needs.driving = d.motion != behaviour::Motion::Stop;
  needs.following_boundary = d.motion == behaviour::Motion::GoTo && bug_.mode() == navigation::BugMode::BoundaryFollowing;
  needs.searching_beacon = d.want_beacon;
  needs.near_target = d.want_ground;
  needs.heading_uncertain = !filter_.heading_known() || filter_.heading_sigma() > deg_to_rad(5.0) || d.want_compass;
  return scheduler_.choose(needs);
}

void TeamBrain::fresh_teammate_positions(Tick now, std::vector<Vec2>& out) const {
  out.clear();
  for (int slot = 1; slot <= config_.team_size; ++slot) {
    if (const auto* mate = team_.heard_within(slot, now, FreshTeammateCycles)) out.push_back(mate->position);
  }
}

IrMountingDeg TeamBrain::ir_mounting_deg() const { return mounting_of(config_); }

void TeamBrain::between_cycles() {
  if (!config_.use_planner) return;
  if (grid_input_pending_) {
    update_grid(grid_input_);
    grid_input_pending_ = false;
  }
  planner_.run_pending(grid_);
}

void TeamBrain::update_grid(const GridInput& in) {
  grid_.update(in.pose, in.ir, in.tick, in.collision, in.reversing);
  for (const Vec2 mate : in.teammates) grid_.free_body_at(mate);
  for (const team::HeardWallRun& heard : team_.heard_walls()) walls_.apply(grid_, heard.run);
  team_.forget_heard_walls();
  walls_.scan(grid_, in.tick);
}

protocol::Actions TeamBrain::step(const protocol::Measures& m) {
  between_cycles();  // a deferred plan is made on the grid it was asked for, before the new readings
  ++cycle_;
  const Tick now = m.time;
  const bool running = m.buttons.start;

  // 1. The team: everything heard in these Measures.
  for (const auto& heard : m.messages) {
    if (heard.from != config_.own_slot) (void)team_.hear(heard.from, heard.text, now);
  }
  // The walls teammates found count for border hints as if seen here (the grid takes them later).
  if (config_.behaviour.border_hint_run > 0.0) {
    for (const team::HeardWallRun& heard : team_.heard_walls()) {
      // Teammates repeat their runs; one heard again adds nothing (a side keeps its outermost face per bin).
      if (!hinted_runs_.insert(team::wire_key(heard.run)).second) continue;
      const Vec2 along = heard.run.along_y ? Vec2{0.0, 1.0} : Vec2{1.0, 0.0};
      for (double s = 0.0; s <= heard.run.length + 1e-9; s += HeardWallStep) {
        arena_.observe_wall(heard.run.start + along * s);
      }
    }
  }

  if (config_.share_seen) {
    if (const auto& heard = team_.heard_seen()) {
      arena_.observe_team(behaviour::Extent{heard->min, heard->max});
    }
  }

  // 2. Pose.
  navigation::FilterInput input;
  input.tick = now;
  input.command = last_command_;
  input.collided = m.collision.value_or(false);
  if (m.gps) input.gps = Vec2{m.gps->x, m.gps->y};
  if (m.compass_deg) input.compass_rad = deg_to_rad(*m.compass_deg);
  filter_.step(input);

  protocol::Actions actions;
  actions.left_motor = 0.0;
  actions.right_motor = 0.0;
  if (!filter_.initialised()) {
    team_.forget_heard_walls();  // no map to put them on this cycle
    last_command_ = {};
    actions.sensor_requests = {"Compass"};
    return actions;
  }
  const navigation::Pose2 pose = filter_.pose();
  history_.push_back({cycle_, pose, filter_.heading_known() && filter_.heading_sigma() < MaxSightingHeadingSigma});
  while (history_.size() > HistoryLength) history_.pop_front();

  // 3. Obstacles and the arena extent.
  navigation::IrReadings ir = m.ir;
  navigation::WallReadings wall_readings{};  // readings no fresh teammate's body explains
  if (filter_.heading_known()) {
    // Walls for the grid and the border hints: what teammates' bodies explain is no wall. The bug keeps those
    // readings too (not to run into the teammate) but only briefly: the teammate moves on.
    const navigation::IrReadings walls = without_teammates(pose, ir, now);
    std::array<bool, navigation::NumIr> teammate{};
    for (std::size_t i = 0; i < teammate.size(); ++i) {
      teammate[i] = ir[i].has_value() && !walls[i].has_value();
      wall_readings[i] = walls[i].has_value();
    }
    memory_.add_readings(pose, ir, now, teammate);
    if (config_.use_planner) {
      GridInput& in = grid_input_;
      in.pose = pose;
      in.ir = walls;
      in.tick = now;
      in.collision = m.collision.value_or(false);
      in.reversing = last_command_.left + last_command_.right < 0.0;
      fresh_teammate_positions(now, in.teammates);
      // Deferred plans: the grid too can wait until the Actions are out (this cycle's plan checks use the
      // grid of the last cycle; the plan made between the cycles uses this one).
      if (config_.planner.defer_plans) {
        grid_input_pending_ = true;
      } else {
        update_grid(in);
      }
    }
    observe_extent(pose, ir, walls);
  } else {
    arena_.observe(pose.position);
  }
  if (!config_.use_planner || !filter_.heading_known()) team_.forget_heard_walls();  // no grid update this cycle
  for (int slot = 1; slot <= config_.team_size; ++slot) {
    const auto& mate = team_.teammate(slot);
    if (slot != config_.own_slot && mate) arena_.observe_body(mate->position);
  }
  if (config_.share_frame) {
    for (int axis = 0; axis < 2; ++axis) arena_.adopt_team_hint(axis, teammates_frame_hint(axis, now));
  }

  // 4. Beacon and ground.
  const auto bearing = sighting(m);
  if (m.ground) {
    ground_streak_ = *m.ground == 0 ? ground_streak_ + 1 : 0;
    last_ground_ = m.ground;
  }
  team::SelfObservation self;
  self.position = pose.position;
  if (filter_.heading_known()) self.heading_rad = pose.heading_rad;
  self.mode = machine_.mode();
  self.beacon = bearing;
  self.on_ground = m.ground ? *m.ground == 0 : (last_ground_ == 0 && ground_streak_ > 0);
  team_.observe(self, now);

  // 5. The mode machine.
  const behaviour::Perception perception{now,
                                         config_.own_slot,
                                         running,
                                         pose,
                                         m.ground,
                                         ground_streak_,
                                         m.leds.returning,
                                         m.leds.visiting,
                                         bearing,
                                         nav_status_,
                                         bug_.mode() == navigation::BugMode::BoundaryFollowing,
                                         nav_reason_,
                                         team_,
                                         arena_,
                                         goal_unreachable_};
  const behaviour::Decision d = machine_.step(perception);
  last_decision_ = d;
  for (int axis = 0; axis < 2; ++axis) {
    if (d.refute_frame[static_cast<std::size_t>(axis)] && arena_.refute_hint(axis)) {
      notes_.push_back({now, std::string("frame: the border hint on ") + (axis == 0 ? "x" : "y") +
                                 " is refuted (a key point it placed is beyond the mapped walls)"});
    }
  }
  for (; transitions_reported_ < machine_.transitions().size(); ++transitions_reported_) {
    const auto& t = machine_.transitions()[transitions_reported_];
    notes_.push_back({t.time, std::string(behaviour::to_string(t.from)) + " -> " + behaviour::to_string(t.to) +
                                  ": " + t.reason});
  }

  // 6. Motion.
  navigation::MotorCommand command;
  goal_unreachable_ = false;  // until a plan for this cycle's goal says otherwise
  if (d.motion != behaviour::Motion::GoTo || !filter_.heading_known()) stuck_.reset();
  switch (d.motion) {
    case behaviour::Motion::Stop:
      nav_status_ = navigation::NavStatus::Running;
      break;
    case behaviour::Motion::GoTo: {
      if (!filter_.heading_known()) {
        command = {-0.05, 0.05};  // turn slowly while the compass answers: the heading is unknown
        break;
      }
      // With a plan: the point tracker follows its sub-goal, or near an obstacle the bug drives to the sub-goal
      // (its NoPath then concerns only that sub-goal). Without one (no map yet, or no path on a map that pose
      // errors can close) the bug goes for the goal itself and its NoPath is the answer: the map alone never
      // gives up on a goal.
      const std::optional<Vec2> subgoal = planned_subgoal(pose, d.goal, now);
      forget_map_if_unreachable(now);
      if (obstacle_ahead(ir, now) || m.collision.value_or(false)) bug_until_ = now + config_.bug_hold_cycles;
      if (stuck_.step(pose.position, d.goal, subgoal.has_value(), now)) {
        // Going nowhere for long near walls: creep along the plan, which keeps the middle of the passage.
        const StuckConfig& creep = config_.stuck;
        const Vec2 along = planner_.subgoal(pose, creep.creep_lookahead).value_or(*subgoal);
        // The grid's input of this cycle holds the fresh teammates already (planner on, heading known).
        const std::optional<Vec2> round = keep_right_goal(pose.position, along, grid_input_.teammates, creep);
        command = track_point(pose, round.value_or(along), std::min(creep.creep_power, d.max_power), ir,
                              config_.path_tracker);
        bug_.reset();
        nav_status_ = navigation::NavStatus::Running;
        nav_reason_ = round ? "stuck: keeping right of a teammate" : "stuck: creeping along the planned path";
        break;
      }
      if (subgoal && now >= bug_until_) {
        // Free ahead: drive along the planned path. Near something the bug takes over for a while.
        command = track_point(pose, *subgoal, d.max_power, ir, config_.path_tracker);
        bug_.reset();
        nav_status_ = navigation::NavStatus::Running;
        nav_reason_ = "following the planned path";
        break;
      }
      navigation::BugOutput out = bug_.step(pose, memory_, ir, subgoal.value_or(d.goal), now, wall_readings);
      if (subgoal && out.status == navigation::NavStatus::NoPath) {
        bug_.reset();
        out.status = navigation::NavStatus::Running;
      }
      last_bug_ = out;
      command = capped(out.command, d.max_power);
      nav_status_ = out.status;
      nav_reason_ = out.reason;
      break;
    }
    case behaviour::Motion::Track:
      command = filter_.heading_known() ? track_point(pose, d.goal, d.max_power, ir, config_.tracker)
                                        : navigation::MotorCommand{};
      nav_status_ = navigation::NavStatus::Running;
      break;
  }
  if (!running) command = {};
  last_command_ = command;

  actions.left_motor = command.left;
  actions.right_motor = command.right;
  actions.visiting_led = d.visiting_led;
  actions.end_led = d.end_led;
  actions.sensor_requests = requests(d);
  if (config_.use_planner) team_.set_outgoing_walls(walls_.next(grid_));
  if (config_.share_frame) team_.set_outgoing_frame({arena_.own_hint(0), arena_.own_hint(1)});
  if (config_.share_seen) {
    const auto seen = arena_.team_extent();
    team_.set_outgoing_seen(seen ? std::optional<team::SeenBox>(team::SeenBox{seen->min, seen->max})
                                 : std::nullopt);
  }
  actions.say = team_.outgoing_text(now);
  return actions;
}

std::vector<BrainNote> TeamBrain::take_notes() {
  std::vector<BrainNote> out;
  out.swap(notes_);
  return out;
}

std::unique_ptr<Brain> make_team_brain(const AgentConfig& config) { return std::make_unique<TeamBrain>(config); }

}  // namespace tbots::agent
