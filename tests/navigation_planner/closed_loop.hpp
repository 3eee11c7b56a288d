#pragma once
// Closed loop for the planner tests: the truth world, exact unicycle kinematics, perfect pose, IR with noise;
// OccupancyGrid + PathPlanner give sub-goals to a simple pure-pursuit controller. Deterministic per seed.
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "navigation_planner/planner_world.hpp"
#include "tbots/navigation/occupancy_grid.hpp"
#include "tbots/navigation/path_planner.hpp"

namespace tbots::navigation::planner_testing {

struct LoopSetup {
  Pose2 start;  ///< lab frame
  Vec2 goal;    ///< lab frame
  int budget = 3000;
  double ir_noise = 0.1;
  std::uint64_t seed = 1;
  bool arena_bounds = false;    ///< give the planner the arena box (28 x 14) as bounds
  unsigned ir_mask_even = 0xF;  ///< IR sensors read on even cycles
  unsigned ir_mask_odd = 0xF;   ///< ... and on odd cycles
  /// Teammates walking back and forth between two lab points at 0.1 per cycle (seen by IR, collide).
  std::vector<std::pair<Vec2, Vec2>> patrols;
  OccupancyGridConfig grid;
  PathPlannerConfig planner;
};

/// Where a patrolling teammate is at cycle t.
inline Vec2 patrol_position(const std::pair<Vec2, Vec2>& p, int t) {
  const double len = distance(p.first, p.second);
  if (len <= 0.0) return p.first;
  const double s = std::fmod(0.1 * t, 2.0 * len);
  const double along = s <= len ? s : 2.0 * len - s;
  return p.first + (p.second - p.first) * (along / len);
}

/// One cycle's input to the grid, for replays (benchmarks).
struct RecordedCycle {
  Pose2 pose;  ///< GPS frame
  IrReadings ir;
  Tick tick = 0;
  bool collision = false;
  bool reversing = false;
};

struct LoopResult {
  bool reached = false;
  int cycles = 0;
  int collisions = 0;
  int replans = 0;
  int unreachable_cycles = 0;  ///< cycles the planner reported no path
  double travelled = 0.0;
  Pose2 final_pose;
};

/// Pure pursuit towards `target`: turn in place beyond 60 degrees, else arc with curvature 2 sin(a) / L.
inline void pursue(const Pose2& pose, Vec2 target, double& v, double& omega) {
  const Vec2 d = target - pose.position;
  const double a = wrap_pi(angle_of(d) - pose.heading_rad);
  const double l = std::max(0.3, norm(d));
  if (std::abs(a) > deg_to_rad(60.0)) {
    v = 0.0;
    omega = std::clamp(0.8 * a, -0.3, 0.3);
    return;
  }
  v = 0.15 * std::max(0.2, std::cos(a));
  omega = std::clamp(v * 2.0 * std::sin(a) / l + 0.2 * a, -0.3, 0.3);
}

/// Runs until the goal is within 0.4 or the budget is spent; `record` (if given) gets every grid input and
/// `final_grid` the map at the end.
inline LoopResult run_loop(const World& world, const LoopSetup& s, const Vec2 offset = {840.19, 394.38},
                           std::vector<RecordedCycle>* record = nullptr,
                           OccupancyGrid* final_grid = nullptr) {
  OccupancyGrid grid(s.grid);
  PathPlanner planner(s.planner);
  if (s.arena_bounds) planner.set_bounds(PlanBounds{offset, offset + Vec2{28.0, 14.0}});
  Rng rng = Rng::derive(s.seed, "ir");
  Unicycle robot{s.start};
  LoopResult r;
  const Vec2 goal = s.goal + offset;
  double v = 0.0;
  double omega = 0.0;
  for (int t = 0; t < s.budget; ++t) {
    const Pose2 est{robot.pose.position + offset, robot.pose.heading_rad};
    const unsigned mask = (t % 2 == 0) ? s.ir_mask_even : s.ir_mask_odd;
    std::vector<Vec2> mates;
    for (const auto& p : s.patrols) mates.push_back(patrol_position(p, t));
    const IrReadings ir = world.ir(robot.pose, &rng, s.ir_noise, mates, mask);
    grid.update(est, ir, t, robot.collided, v < 0.0);
    if (record != nullptr) record->push_back({est, ir, t, robot.collided, v < 0.0});
    if (distance(est.position, goal) < 0.4) {
      r.reached = true;
      r.cycles = t;
      break;
    }
    const PlannerStep step = planner.step(grid, est, goal, t);
    if (step.replanned != ReplanReason::None) ++r.replans;
    if (step.status == PlanStatus::Unreachable) ++r.unreachable_cycles;
    if (step.subgoal) {
      pursue(est, *step.subgoal, v, omega);
    } else {
      v = 0.0;
      omega = 0.3;
    }
    const Vec2 before = robot.pose.position;
    robot.step(world, v, omega, mates);
    r.travelled += distance(before, robot.pose.position);
    r.cycles = t + 1;
  }
  r.collisions = robot.collisions;
  r.final_pose = robot.pose;
  if (final_grid != nullptr) *final_grid = grid;
  return r;
}

/// Length of the planner's path on a grid holding the truth (the best a robot that knew the map could do).
inline double oracle_length(const World& world, Vec2 start, Vec2 goal, const Vec2 offset = {840.19, 394.38}) {
  OccupancyGrid grid;
  grid.initialise(start + offset);
  world.rasterise(grid, offset);
  PathPlanner planner;
  const Plan& plan = planner.plan(grid, start + offset, goal + offset, 0);
  return plan.status == PlanStatus::Found ? plan.length : -1.0;
}

}  // namespace tbots::navigation::planner_testing
