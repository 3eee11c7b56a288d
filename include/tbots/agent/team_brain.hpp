#pragma once
// The t-bots agent: Measures in, Actions out. Per cycle: hear the team, estimate the pose (EKF), map the
// IR readings, note beacon sightings (delay-corrected) and the ground, update the shared team knowledge,
// run the mode machine, drive (Tangent Bug or point tracking), choose the sensor requests, and Say the
// team message.
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "tbots/agent/brain.hpp"
#include "tbots/agent/plan_bounds.hpp"
#include "tbots/agent/point_tracker.hpp"
#include "tbots/agent/stuck_watch.hpp"
#include "tbots/agent/wall_sharing.hpp"
#include "tbots/behaviour/arena_frame.hpp"
#include "tbots/behaviour/behaviour_config.hpp"
#include "tbots/behaviour/mode_machine.hpp"
#include "tbots/navigation/obstacle_memory.hpp"
#include "tbots/navigation/occupancy_grid.hpp"
#include "tbots/navigation/path_planner.hpp"
#include "tbots/navigation/pose_filter.hpp"
#include "tbots/navigation/sensor_scheduler.hpp"
#include "tbots/navigation/tangent_bug.hpp"
#include "tbots/team/team_knowledge.hpp"

namespace tbots::agent {

/// The occupancy grid as the team uses it: readings of teammates are left out (TeamBrain), so what the
/// grid holds is walls, and they are kept far longer than the grid's defaults (made for unexplained robots).
/// Decay in batches of 50 cycles: a batch visits every touched cell, and with walls held 400 cycles a finer
/// step changes nothing the team does (487 of 560 official matches with 10 and with 50), at a fifth of the
/// cost.
///
/// A wall cell is lasting (slow decay, and announced to the team by WallSharing) once it is seen again 6
/// cycles after its first reading, not the grid's 30: a robot that slides along a wall sees each stretch for
/// only some tens of cycles, and with 30 most of what it saw stayed its own (README, "Session 20"; 10 until
/// session 37).
inline navigation::OccupancyGridConfig team_grid_config() {
  navigation::OccupancyGridConfig c;
  c.persistence_span = 6;
  c.hold_ticks = 400;
  c.decay_per_tick = 0.01;
  c.decay_period = 50;
  // With the side sensors at 45 degrees (AgentConfig::ir_side_angle_deg) a reading carves 28 of the cone's 30
  // degrees, not 25: session 27, README "Session 27".
  c.carve_half_angle_rad = deg_to_rad(28.0);
  // Walls continue (README, "Session 30"): a reading's candidate next to a known wall is believed nearly as
  // much as the wall; the two-unit corridors of 2013 m2 stay open.
  c.continuation_gap = 0.5;
  // Every point of a reading's arc is a candidate about as likely as the ray ends (3 against 1 and 1.5, not
  // the grid's 0.05): the beliefs and the walls' continuation decide where the evidence goes, and one reading
  // puts no cell in the open Occupied (README, "Session 32").
  c.arc_weight = 3.0;
  return c;
}

/// The planner as the team uses it: plans wait until the Actions are sent (TeamBrain::between_cycles), so the
/// answer never waits for one; the team does as well with plans one cycle late (README). Turning round
/// costs 5 units of path (a 180-degree turn takes about 11 cycles, 1.6 units of driving, plus the speeding
/// up after it; 2.5 until session 38, which found 5 a little faster on every seed set), and a plan with news
/// since it was made is made again after 5 cycles, not 10: README, "Session 22".
inline navigation::PathPlannerConfig team_planner_config() {
  navigation::PathPlannerConfig c;
  c.defer_plans = true;
  c.turn_cost = 5.0;
  c.replan_period = 5;
  c.continuation_cost = 8.0;
  c.continuation_length = 2.0;
  return c;
}

/// The local obstacle memory as the team uses it: a reading that a teammate's body explains is kept only
/// briefly (the teammate moves on; kept longer, the old points are phantoms the bug follows round, as two
/// robots did at the same wall on 2013 m1). 14 official mazes, seeds 1-120: mean median last arrival 3.89 x
/// the oracle (3.97 x kept like walls); 5 cycles: 3.92 x, 20: 3.96 x.
inline navigation::ObstacleMemoryConfig team_memory_config() {
  navigation::ObstacleMemoryConfig c;
  c.teammate_max_age = 10;
  return c;
}

/// The Tangent Bug as the team uses it: a gentler heading gain. With 0.8 the turn (right - left power) takes
/// most of the motor range whenever the heading is off (the motors' low-pass makes it overshoot), and
/// forward power gives way. Measured in README, "Session 14: motion". Its goal is mostly a sub-goal of the
/// plan (at most the look-ahead away, nearer at corners), not a place to stop at: it slows only within 0.3
/// of it, not 1.5 (README, "Session 18").
inline navigation::TangentBugConfig team_bug_config() {
  navigation::TangentBugConfig c;
  c.heading_gain = 0.4;
  c.goal_slow_distance = 0.3;
  c.wall_side_slow_value = 6.0;
  return c;
}

struct AgentConfig {
  int own_slot = 1;      ///< grid slot 1..9 (the From of our messages)
  int team_size = 5;
  behaviour::BehaviourConfig behaviour;
  navigation::PoseFilterConfig pose;
  navigation::ObstacleMemoryConfig memory = team_memory_config();
  navigation::TangentBugConfig bug = team_bug_config();
  PointTrackerConfig tracker;
  /// Along the planned path: no reversing, pure pursuit (session 24).
  PointTrackerConfig path_tracker = {0.4, 0.5, 1.0, 3.0, 0.0, 0.0, 0.5, 0.35};
  /// An obstacle close ahead (or a collision) hands the wheels from the path tracker to the bug for this many
  /// cycles (0 = only in the cycle itself). 3 since session 20 (5 before): with walls shared sooner the plan
  /// knows more of them, and the tracker can have the wheels back sooner.
  Tick bug_hold_cycles = 3;
  /// Plans that find the goal unreachable this many cycles running (the goal may change meanwhile, e.g. the
  /// next key point) make the robot forget its map (grid and planner; 0 = never): a known target is
  /// reachable, so the map is wrong (phantom walls, pose errors).
  Tick map_reset_cycles = 100;
  /// GoTo drives the Tangent Bug towards sub-goals of an A* path on the robot's occupancy grid (unknown
  /// cells free); false: the Tangent Bug goes straight for the goal (the paper's controller).
  bool use_planner = true;
  navigation::OccupancyGridConfig grid = team_grid_config();
  navigation::PathPlannerConfig planner = team_planner_config();
  /// Walls found by one robot go to the others in the team message (with the planner only).
  WallSharingConfig walls;
  /// A robot going nowhere for long with a planned path creeps along it (with the planner only).
  StuckConfig stuck;
  /// Each robot Says the box around everything it knows to be inside the arena (its own and what it heard),
  /// and merges the boxes it hears into its arena frame: a border guess is refuted by where others have been.
  bool share_seen = true;
  /// Each robot Says the frame offsets its own border hints give, and takes on an axis where it has none the
  /// one most fresh teammates Say (README "Session 34").
  bool share_frame = true;
  /// IR sensors 1 and 2 are mounted at +- this (degrees from the front; 0 stays ahead, 3 behind): the agent
  /// registers them so, and the grid and the obstacle memory read them so (their ir_angles_rad are set from
  /// it). 45 since session 27 (the official 60 before): the arcs of a side reading lie nearer the robot's
  /// way, and the cones leave less of it unseen (README "Session 27").
  double ir_side_angle_deg = 45.0;
  /// The planner's line_tie_break on the way to the target (every mode but QUEST; QUEST plans with
  /// planner.line_tie_break, 0): among equal paths the one along the straight line, so that successive plans
  /// agree. Session 28: 14 official mazes, 2.328 x the oracle (2.342), the mirrors too; in QUEST as well it
  /// gained nothing (2.341-2.360; README "Session 28").
  double target_line_tie_break = 0.05;
  /// On the way to the target, a border the frame's hints place where a long stretch of wall faces runs
  /// bounds the plans (agent/plan_bounds.hpp; session 33).
  PlanBorderConfig plan_border;
  /// Ranges of every part.
  [[nodiscard]] Status validate() const;
};

/// One line per notable event (mode transitions), for the agent's log.
struct BrainNote {
  Tick time = 0;
  std::string text;
};

class TeamBrain final : public Brain {
 public:
  /// Precondition: config.validate() is ok.
  explicit TeamBrain(AgentConfig config);

  void start(const SimParameters& parameters) override;
  protocol::Actions step(const protocol::Measures& measures) override;
  /// With PathPlannerConfig::defer_plans: puts this cycle's readings into the occupancy grid, then makes the
  /// plan step() deferred.
  void between_cycles() override;
  /// 0, +ir_side_angle_deg, -ir_side_angle_deg, 180.
  [[nodiscard]] IrMountingDeg ir_mounting_deg() const override;

  [[nodiscard]] behaviour::Mode mode() const { return machine_.mode(); }
  [[nodiscard]] const navigation::PoseFilter& pose_filter() const { return filter_; }
  [[nodiscard]] const team::TeamKnowledge& team() const { return team_; }
  [[nodiscard]] const behaviour::ModeMachine& machine() const { return machine_; }
  /// The last decision of the mode machine and the last Tangent Bug output (logs, debugging).
  [[nodiscard]] const behaviour::Decision& last_decision() const { return last_decision_; }
  [[nodiscard]] const navigation::BugOutput& last_bug() const { return last_bug_; }
  /// What moved the robot this cycle: the planned path, or the bug's reason.
  [[nodiscard]] const std::string& nav_reason() const { return nav_reason_; }
  /// The global planner and the map it plans on (logs, debugging).
  [[nodiscard]] const navigation::PathPlanner& planner() const { return planner_; }
  [[nodiscard]] const navigation::OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] const navigation::ObstacleMemory& obstacle_memory() const { return memory_; }
  /// Where the robot believes the lab lies in the GPS frame.
  [[nodiscard]] const behaviour::ArenaFrame& arena() const { return arena_; }
  /// How often the map was forgotten (AgentConfig::map_reset_cycles).
  [[nodiscard]] int map_resets() const { return map_resets_; }
  /// Notes produced since the last call (mode transitions with reasons).
  std::vector<BrainNote> take_notes();
  /// Hands the brain the target area's centre (GPS frame) as known from cycle `now` on: a diagnostic that
  /// takes the search out of a match (tbots-trial --know-target; TeamKnowledge::give_ground).
  void give_target(Vec2 gps_position, Tick now) { team_.give_ground(gps_position, now); }
  /// Hands the brain the true GPS offset (GPS - lab) as its arena frame from now on: a diagnostic that
  /// takes the frame's error out of a match (tbots-trial --know-frame; ArenaFrame::set_known_offset).
  void give_frame(Vec2 gps_offset) { arena_.set_known_offset(gps_offset); }
  /// Hands the brain the true walls: every cell of its map whose centre `is_wall` (GPS frame) is set
  /// Occupied and persistent, at the grid's top level. A diagnostic that takes the exploration out of a match
  /// (tbots-trial --know-map). False, and nothing done, while the map is not placed yet (before the first
  /// cycle with a known heading): call again on the next cycle. Forgetting the map (map_reset_cycles) forgets
  /// these walls too.
  bool give_walls(const std::function<bool(Vec2)>& is_wall);

 private:
  struct PastPose {
    Tick cycle = 0;  // own cycle count (Measures seen)
    navigation::Pose2 pose;
    bool heading_known = false;
  };

  [[nodiscard]] std::optional<team::Bearing> sighting(const protocol::Measures& m) const;
  [[nodiscard]] std::vector<std::string> requests(const behaviour::Decision& d);
  /// ir: the readings; walls: the same without what teammates' bodies explain (for the border hints).
  void observe_extent(const navigation::Pose2& pose, const navigation::IrReadings& ir,
                      const navigation::IrReadings& walls);
  /// `out` = the positions of the teammates heard within FreshTeammateCycles of now.
  void fresh_teammate_positions(Tick now, std::vector<Vec2>& out) const;
  /// The readings for the occupancy grid: a reading that a teammate's reported body explains is left out
  /// (teammates move; as walls they would close corridors in the map for a hundred cycles).
  [[nodiscard]] navigation::IrReadings without_teammates(const navigation::Pose2& pose, navigation::IrReadings ir,
                                                         Tick now) const;
  /// Something within about 0.5 of the front sensors in the last two cycles (remembers the readings).
  [[nodiscard]] bool obstacle_ahead(const navigation::IrReadings& ir, Tick now);
  // The frame offset on this axis that most teammates heard within FreshTeammateCycles Say (share_frame).
  [[nodiscard]] std::optional<double> teammates_frame_hint(int axis, Tick now) const;
  /// The planner's sub-goal on the way to `goal` this cycle (nullopt: no planner, no map or no path).
  [[nodiscard]] std::optional<Vec2> planned_subgoal(const navigation::Pose2& pose, Vec2 goal, Tick now);
  // After planned_subgoal: counts the cycles the goal stays unreachable and forgets the map after
  // map_reset_cycles of them.
  void forget_map_if_unreachable(Tick now);

  AgentConfig config_;
  SimParameters parameters_;
  navigation::PoseFilter filter_;
  navigation::ObstacleMemory memory_;
  navigation::TangentBug bug_;
  navigation::OccupancyGrid grid_;
  navigation::PathPlanner planner_;
  WallSharing walls_;
  navigation::SensorScheduler scheduler_;
  team::TeamKnowledge team_;
  behaviour::ArenaFrame arena_;
  behaviour::ModeMachine machine_;
  std::unordered_set<std::uint64_t> hinted_runs_;  // wire keys of the heard wall runs given to arena_
  std::deque<PastPose> history_;  // the last poses, for sensors that report old values
  navigation::MotorCommand last_command_;
  navigation::NavStatus nav_status_ = navigation::NavStatus::Running;
  std::string nav_reason_;
  Tick unreachable_cycles_ = 0;  // cycles running with goal_unreachable_
  int map_resets_ = 0;
  bool goal_unreachable_ = false;  // the last plan, made for the last goal, proved it unreachable
  int ground_streak_ = 0;
  std::optional<int> last_ground_;
  std::optional<Tick> last_time_;
  Tick cycle_ = 0;
  std::size_t transitions_reported_ = 0;
  std::vector<BrainNote> notes_;
  behaviour::Decision last_decision_;
  navigation::BugOutput last_bug_;
  std::array<std::pair<double, Tick>, 3> recent_ir_{};  // front sensors' last values and when
  Tick bug_until_ = 0;                                   // the bug drives until then (obstacle near)
  StuckWatch stuck_;
  // This cycle's readings for the occupancy grid, kept for between_cycles() when plans are deferred (one
  // object reused: no allocation per cycle).
  struct GridInput {
    navigation::Pose2 pose;
    navigation::IrReadings ir;
    Tick tick = 0;
    bool collision = false;
    bool reversing = false;
    std::vector<Vec2> teammates;  // fresh teammate positions: their bodies are free
  };
  GridInput grid_input_;
  bool grid_input_pending_ = false;
  void update_grid(const GridInput& in);
};

/// A TeamBrain behind the Brain interface.
std::unique_ptr<Brain> make_team_brain(const AgentConfig& config);

}  // namespace tbots::agent
