#pragma once
// Tangent Bug (Choset et al., Principles of Robot Motion, ch. 2; t-bots paper, sec. 3) on a robot with four
// IR cones: the "range scan" is the obstacle memory seen from the estimated pose.
//
// Motion-to-goal: head for the goal if its direction is free up to min(goal distance, sensing range), else
// for the best endpoint O (on each side of the blocked goal direction, the first direction free to the
// sensing range, or the longest free run before it if that scores better: noise in narrow passages), the one
// minimising d(x, O) + d(O, goal). It lasts while that heuristic distance decreases, judged by the slope of a
// least-squares line over the last samples (DistanceTrend) taken while facing the chosen direction, not by
// comparing two noisy samples (Choset's criterion; with a free goal direction it is the distance to the
// goal). Boundary following: keep the obstacle on the side of the last endpoint, remember x_bf (where it
// started) and d_followed (the smallest goal distance of a sensed boundary point); leave when d_reach (goal
// distance of the closest point reachable in free space towards the goal) < d_followed - hysteresis. Passing
// x_bf again, after having left it, heading the way it left: the obstacle was circled, NoPath (latched until
// the goal moves or reset()).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/navigation/distance_trend.hpp"
#include "tbots/navigation/nav_types.hpp"
#include "tbots/navigation/obstacle_memory.hpp"

namespace tbots::navigation {

enum class NavStatus { Running, Reached, NoPath };
enum class BugMode { MotionToGoal, BoundaryFollowing };

/// Name of a status / mode ("Running", "BoundaryFollowing", ...).
const char* to_string(NavStatus status);
const char* to_string(BugMode mode);

/// Per IR sensor: the reading is a wall's (not a teammate's body, as far as the caller can tell).
using WallReadings = std::array<bool, NumIr>;

struct TangentBugConfig {
  double goal_tolerance = 0.4;    ///< Reached when the estimated centre is this close, units
  double sensing_range = 2.0;     ///< obstacle points farther from the centre are ignored, units
  double clearance = 0.6;         ///< centre-to-point distance a planned straight path keeps, units
  double follow_distance = 0.95;  ///< centre-to-boundary distance while following, units
  double follow_gain = 1.2;       ///< heading correction per unit of follow-distance error, rad/unit
  double max_follow_correction_rad = deg_to_rad(60.0);
  double scan_step_rad = deg_to_rad(5.0);
  double min_open_distance = 0.8;  ///< no endpoint in range: head for the most open direction if this free
  DistanceTrendConfig trend{12, 0.01, 10};  ///< on the heuristic distance, from the filtered pose
  int max_stall_cycles = 40;                ///< motion-to-goal cycles turning in place before following
  double progress_heading_rad = deg_to_rad(30.0);  ///< trend samples only while this close to the direction
  int max_lost_cycles = 30;          ///< boundary following with no point in range before giving it up
  double endpoint_hysteresis = 0.3;  ///< the other endpoint must be this much better to switch side
  double leave_hysteresis = 0.1;     ///< d_reach < d_followed - this leaves boundary following
  double loop_departure = 2.0;       ///< distance from x_bf that counts as having left it
  double loop_return = 0.8;          ///< back within this of x_bf (after departure)...
  double loop_heading_tolerance_rad = deg_to_rad(75.0);  ///< ...heading the way it left: NoPath
  double max_follow_length = 400.0;             ///< path length of one boundary following before NoPath
  /// Following this far without leaving turns round once and follows the other way (0 = never): the side
  /// is chosen from a 2-unit view, and the wrong one can lead around the whole arena.
  double reverse_follow_length = 30.0;
  double goal_reset_distance = 1.0;             ///< a goal moved farther than this restarts motion-to-goal
  double heading_gain = 0.8;                    ///< omega command per radian of heading error
  double max_omega = 0.3;                       ///< rad/cycle (= right - left power)
  double turn_in_place_rad = deg_to_rad(60.0);  ///< heading errors above: no forward motion
  double cruise_power = MaxMotorPower;          ///< forward power in the open
  double min_power = 0.03;                      ///< forward power floor when slowed
  double slow_distance = 1.5;                   ///< free distance ahead below which the robot slows, units
  double goal_slow_distance = 1.5;              ///< goal distance below which the robot slows, units
  double front_stop_value = 2.5;                ///< IR0 value at or above which forward motion stops
  double side_slow_value = 4.0;                 ///< IR1/IR2 value at or above which forward power is minimal
  /// ... the same for a side reading the caller marks as a wall (not a teammate's body): a wall stands still,
  /// so the robot may pass closer to it at speed (README "Session 23"); defaults to side_slow_value.
  double wall_side_slow_value = 4.0;
  /// Ranges: positive distances and gains, loop_return < loop_departure, valid trend config.
  [[nodiscard]] Status validate() const;
};

struct BugOutput {
  MotorCommand command;
  NavStatus status = NavStatus::Running;
  BugMode mode = BugMode::MotionToGoal;
  std::string reason;  ///< why this status / mode (e.g. "heuristic distance not decreasing")
};

class TangentBug {
 public:
  /// Precondition: config.validate() is ok.
  explicit TangentBug(TangentBugConfig config = {});

  /// One cycle: pose (estimated, GPS frame), obstacle memory, the latest raw IR (safety), goal, tick.
  /// A goal moved by more than goal_reset_distance restarts motion-to-goal (and clears NoPath).
  /// `wall_readings`: which of latest_ir are known to be walls (wall_side_slow_value applies to those); none
  /// by default.
  BugOutput step(const Pose2& pose, const ObstacleMemory& memory, const IrReadings& latest_ir, Vec2 goal,
                 Tick tick, const WallReadings& wall_readings = {});
  /// Back to motion-to-goal with no history (also clears a latched NoPath).
  void reset();

  [[nodiscard]] BugMode mode() const { return mode_; }
  /// Where boundary following started and the best goal distance on the followed boundary.
  [[nodiscard]] Vec2 boundary_start() const { return x_bf_; }
  [[nodiscard]] double d_followed() const { return d_followed_; }
  [[nodiscard]] const TangentBugConfig& config() const { return config_; }

 private:
  struct Heading {
    double direction_rad = 0.0;
    double speed_scale = 1.0;
  };
  double free_towards(double direction_rad, double range) const;
  bool any_point_within(double radius) const;
  MotorCommand drive(const Pose2& pose, Heading h, const IrReadings& ir, double goal_distance) const;
  [[nodiscard]] bool side_close(const IrReadings& ir, std::size_t i) const;
  void enter_boundary_following(const Pose2& pose, Vec2 goal);
  Heading follow_heading(const Pose2& pose) const;

  TangentBugConfig config_;
  WallReadings wall_readings_{};  // of the current step
  BugMode mode_ = BugMode::MotionToGoal;
  bool has_goal_ = false;
  Vec2 goal_;
  bool no_path_ = false;
  std::string no_path_reason_;
  DistanceTrend trend_;
  int stall_cycles_ = 0;
  int lost_cycles_ = 0;
  int endpoint_side_ = 0;  // +1 = last endpoint counter-clockwise of the goal direction, -1 = clockwise
  int follow_side_ = -1;   // +1 = obstacle kept on the left, -1 = on the right
  Vec2 x_bf_;
  double d_followed_ = 0.0;
  bool departed_ = false;
  std::optional<double> departure_dir_;  // direction from x_bf once 0.3 away
  double follow_length_ = 0.0;
  bool reversed_ = false;  // this boundary following already turned round
  Vec2 last_position_;
  std::optional<Tick> last_tick_;
  std::vector<Vec2> scratch_;  // obstacle points relative to the robot (reused, no per-cycle allocation)
};

}  // namespace tbots::navigation
