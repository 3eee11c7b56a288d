// tbots-trial --map: a robot's occupancy map moved into the lab frame with the match's GPS offset. If the
// offset or the cell geometry were wrong, the Occupied cells would not lie on the true walls.
#include "tbots/match/map_snapshot.hpp"

#include <gtest/gtest.h>

#include <map>
#include <optional>

#include "tbots/core/geometry.hpp"
#include "tbots/match/in_process_match.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "team_match.hpp"

namespace tbots {
namespace {

// Distance from p to the nearest wall face or the border (0 inside a wall).
double wall_distance(const Lab& lab, Vec2 p) {
  double best = std::min({p.x, p.y, lab.width - p.x, lab.height - p.y});
  for (const Wall& w : lab.walls) {
    if (point_in_polygon(p, w.corners)) return 0.0;
    for (std::size_t i = 0; i < w.corners.size(); ++i) {
      best = std::min(best, point_segment_distance(p, w.corners[i], w.corners[(i + 1) % w.corners.size()]));
    }
  }
  return best;
}

TEST(MapSnapshot, ARobotsOccupiedCellsLieOnTheTrueWallsInTheLabFrame) {
  const auto lab = protocol::load_lab(scenario::project_lab("tbots-default-lab.xml"));
  const auto grid = protocol::load_grid(scenario::project_lab("tbots-default-grid.xml"));
  const auto config = scenario::shipped_config();
  ASSERT_TRUE(lab.ok() && grid.ok() && config.ok());
  // Still on its way at cycle 300 (slot 2 waits in the target since session 29, slot 5 since session 32).
  constexpr int Slot = 3;
  constexpr Tick At = 300;
  std::vector<agent::TeamBrain*> brains;
  std::optional<render::MapSnapshot> snapshot;
  std::optional<sim::RobotStatus> truth;
  std::optional<navigation::Plan> plan;  // the planner's own record of the plan the snapshot draws
  match::InProcessOptions options;
  options.seed = 3;
  options.max_cycles = At;
  std::map<Tick, Vec2> track;  // the robot's true position per cycle
  options.on_step = [&](const sim::World& world) {
    if (world.registered(Slot)) track[world.time()] = world.status(Slot).pose.position;
    if (world.time() != At) return;
    snapshot = match::map_snapshot(*brains[Slot - 1], world, options.seed);
    truth = world.status(Slot);
    plan = brains[Slot - 1]->planner().last_plan();
  };
  (void)match::run_in_process_match(*lab, *grid, SimParameters{}, scenario::team_of(*config, &brains),
                                    options);
  ASSERT_TRUE(snapshot.has_value()) << "no snapshot at cycle " << At;
  ASSERT_TRUE(snapshot->validate().ok());
  EXPECT_EQ(snapshot->time, At);
  EXPECT_EQ(snapshot->seed, std::optional<std::uint64_t>(3));
  EXPECT_EQ(snapshot->robot.slot, Slot);
  EXPECT_EQ(snapshot->robot.position, truth->pose.position);
  EXPECT_EQ(snapshot->teammates.size(), 4U);
  ASSERT_TRUE(snapshot->estimated.has_value());
  EXPECT_LT(distance(*snapshot->estimated, truth->pose.position), 0.5);

  int occupied = 0;
  int on_walls = 0;
  for (int y = 0; y < snapshot->height; ++y) {
    for (int x = 0; x < snapshot->width; ++x) {
      if (snapshot->cells[static_cast<std::size_t>(y * snapshot->width + x)] != render::MapCell::Occupied)
        continue;
      ++occupied;
      const Vec2 centre =
          snapshot->origin + Vec2{(x + 0.5) * snapshot->cell_size, (y + 0.5) * snapshot->cell_size};
      if (wall_distance(*lab, centre) <= 0.25) ++on_walls;
    }
  }
  // Seed 3, cycle 300, slot 3: 344 of 362 (95 %) within a quarter unit of a wall (cells of 0.2; slot 5 in
  // session 31: 311 of 332, slot 2 in session 28: 307 of 336, session 21's team: 201 of 219). When written
  // (an earlier team, 231 of 256) the same map moved by 0.4 along y gave 83 %, along x 66 %; a wrong GPS
  // offset (hundreds of units) about none.
  ASSERT_GT(occupied, 100) << "robot " << Slot << " has mapped almost nothing by cycle " << At;
  EXPECT_GE(on_walls, occupied * 17 / 20)
      << on_walls << " of " << occupied << " Occupied cells near a true wall";
  ASSERT_GE(snapshot->plan.size(), 2U);
  ASSERT_TRUE(plan.has_value());
  // The plan starts where the robot believed it was when it planned (a plan with no news since is kept, so
  // that may be many cycles ago: seed 3, cycle 300, slot 2 in session 28, a plan of cycle 271, 3.5 units
  // behind; slot 3 now, one of cycle 299): the true position
  // then, within the pose error (under 0.5) and one cycle's motion (plans are made between cycles).
  ASSERT_EQ(track.count(plan->tick), 1U) << "no true position at the plan's cycle " << plan->tick;
  EXPECT_LT(distance(snapshot->plan.front(), track.at(plan->tick)), 0.65)
      << "the plan starts where the robot was at cycle " << plan->tick;
  ASSERT_TRUE(snapshot->goal.has_value());
  // The goal is placed in the team's estimate of the arena frame, which is off by up to the arena's size
  // along an axis while unsure (session 28, slot 2's QUEST key point 4: 5.2 units in x, the goal at x =
  // -1.32; now slot 3's target estimate, (23.43, 6.04), the target's centre being (23.5, 6)). A goal left in
  // the GPS frame, or moved by the offset twice, would be hundreds of units off.
  EXPECT_GE(snapshot->goal->x, -lab->width);
  EXPECT_LE(snapshot->goal->x, 2.0 * lab->width);
  EXPECT_GE(snapshot->goal->y, -lab->height);
  EXPECT_LE(snapshot->goal->y, 2.0 * lab->height);
  // The plan was asked for it and leads to it (its cells are 0.2 wide), or, when the goal lies in a blocked
  // cell, to the free cell the planner moved it to, within goal_snap_radius.
  const Vec2 offset = plan->points.front() - snapshot->plan.front();  // GPS - lab, as the snapshot used it
  EXPECT_LT(distance(plan->requested_goal - offset, *snapshot->goal), 0.5) << "the plan is for another goal";
  // (The brains are gone with the match: the radius comes from the configuration they were made with.)
  const double reach = plan->goal_snapped ? config->planner.goal_snap_radius : 0.5;
  EXPECT_LT(distance(snapshot->plan.back(), *snapshot->goal), reach);
  EXPECT_LT(distance(snapshot->plan.back(), plan->goal - offset), 1e-9);
}

}  // namespace
}  // namespace tbots
