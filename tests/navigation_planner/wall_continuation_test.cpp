// Where a seen wall probably goes on: the Unknown cells past the ends of straight Occupied runs, and the
// planner's way round a partly seen wall with and without their cost.
#include "tbots/navigation/wall_continuation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "tbots/navigation/path_planner.hpp"

namespace tbots::navigation {
namespace {

constexpr float Wall = 3.0F;
constexpr float Free = -2.0F;

// Every cell from the one holding lo to the one holding hi (by index: stepping in units skips cells).
void set_box(OccupancyGrid& grid, Vec2 lo, Vec2 hi, float value) {
  const CellIndex a = *grid.cell_of(lo);
  const CellIndex b = *grid.cell_of(hi);
  for (int y = a.y; y <= b.y; ++y) {
    for (int x = a.x; x <= b.x; ++x) grid.set_log_odds({x, y}, value);
  }
}

// The cells of the vertical line x from y0 to y1.
void set_column(OccupancyGrid& grid, double x, double y0, double y1, float value) {
  set_box(grid, {x, y0}, {x, y1}, value);
}

OccupancyGrid empty_grid() {
  OccupancyGrid grid;
  grid.initialise({10.0, 7.0});
  return grid;
}

// The cells `wall_continuations` marks, as their centres.
std::vector<Vec2> continuation_centres(const OccupancyGrid& grid, double length) {
  std::vector<int> cells;
  wall_continuations(grid, length, cells);
  std::vector<Vec2> out;
  for (const int i : cells) out.push_back(grid.centre({i % grid.width(), i / grid.width()}));
  return out;
}

TEST(WallContinuation, AStraightRunGoesOnPastBothEndsForTheLengthAlongItsLine) {
  OccupancyGrid grid = empty_grid();
  set_column(grid, 8.1, 4.1, 6.1, Wall);
  const std::vector<Vec2> marked = continuation_centres(grid, 1.0);
  ASSERT_FALSE(marked.empty());
  double low = 1e9;
  double high = -1e9;
  for (const Vec2 c : marked) {
    EXPECT_LE(std::abs(c.x - 8.1), 0.2 + 1e-6) << c.x << ", " << c.y;  // its line, one cell to either side
    EXPECT_TRUE(c.y < 4.1 || c.y > 6.1) << c.y;                        // only past the ends
    low = std::min(low, c.y);
    high = std::max(high, c.y);
  }
  EXPECT_NEAR(low, 4.1 - 1.0, 0.11);
  EXPECT_NEAR(high, 6.1 + 1.0, 0.11);
}

TEST(WallContinuation, SeenFreeCellsEndItAndShortRunsHaveNone) {
  OccupancyGrid grid = empty_grid();
  set_column(grid, 8.1, 4.1, 6.1, Wall);
  set_box(grid, {7.7, 6.3}, {8.5, 6.3}, Free);  // the cells past the north end were seen free: a door
  for (const Vec2 c : continuation_centres(grid, 2.0)) EXPECT_LT(c.y, 4.1) << c.y;

  OccupancyGrid dot = empty_grid();
  set_column(dot, 8.1, 4.1, 4.1 + 0.2 * (WallContinuationRun - 1), Wall);  // one cell short of a run
  EXPECT_TRUE(continuation_centres(dot, 2.0).empty());
}

// A wall x = 8 from y = 3.5 to 10.5, its part from y = 4 to 6 seen; the robot at (6, 5) has come round its
// south end (free cells there) and the goal is at (11, 7) behind it.
// The cells seen free on the robot's way round the south end, and nothing else.
OccupancyGrid way_round_seen() {
  OccupancyGrid grid = empty_grid();
  set_box(grid, {5.0, 2.0}, {11.0, 3.2}, Free);
  set_box(grid, {5.0, 3.2}, {7.4, 6.0}, Free);
  return grid;
}

OccupancyGrid partly_seen_wall() {
  OccupancyGrid grid = way_round_seen();
  set_column(grid, 8.1, 4.0, 6.0, Wall);
  return grid;
}

double lowest_y(const Plan& plan) {
  double low = 1e9;
  for (const Vec2 p : plan.points) low = std::min(low, p.y);
  return low;
}

// A wall guess that reaches 3 units past a run's end (the team's reaches 2).
PathPlannerConfig guessing_config() {
  PathPlannerConfig config;
  config.continuation_cost = 8.0;
  config.continuation_length = 3.0;
  return config;
}

const Vec2 Start{6.0, 5.0};
const Vec2 Goal{11.0, 7.0};

TEST(WallContinuation, ThePlanGoesRoundTheKnownEndInsteadOfPastTheSeenPart) {
  const OccupancyGrid grid = partly_seen_wall();
  PathPlanner optimistic;
  const Plan& through = optimistic.plan(grid, Start, Goal, 0);
  ASSERT_EQ(through.status, PlanStatus::Found) << through.reason;
  EXPECT_GT(lowest_y(through), 4.0);  // past the seen part's north end, into the unseen rest of the wall

  PathPlanner wary(guessing_config());
  const Plan& round = wary.plan(grid, Start, Goal, 0);
  ASSERT_EQ(round.status, PlanStatus::Found) << round.reason;
  EXPECT_LT(lowest_y(round), 3.5);  // round the south end, through cells seen free
}

// `planner` plans again on `grid` (changed since its last plan); the plan must be the one a fresh planner
// makes there.
Plan replan_as_fresh(PathPlanner& planner, const OccupancyGrid& grid) {
  Plan again = planner.plan(grid, Start, Goal, 1);
  PathPlanner fresh(planner.config());
  const Plan& first = fresh.plan(grid, Start, Goal, 1);
  EXPECT_EQ(again.status, PlanStatus::Found) << again.reason;
  EXPECT_EQ(again.points, first.points);
  EXPECT_DOUBLE_EQ(again.length, first.length);
  return again;
}

TEST(WallContinuation, MarksFollowTheGridFromPlanToPlan) {
  // The cells past the seen part's north end are seen free after the first plan (a door): their cost must go
  // although no Occupied cell changed, and the plan is the one a fresh planner makes, through the door.
  OccupancyGrid grid = partly_seen_wall();
  PathPlanner planner(guessing_config());
  ASSERT_LT(lowest_y(planner.plan(grid, Start, Goal, 0)), 3.5);
  set_box(grid, {7.4, 6.2}, {8.8, 8.0}, Free);
  EXPECT_GT(lowest_y(replan_as_fresh(planner, grid)), 4.0);
}

TEST(WallContinuation, NewWallCellsMoveTheGuessWithThem) {
  // The wall first seen after the first plan (new Occupied cells): the runs' ends are found again, and the
  // plan is the one a fresh planner makes, round the south end.
  OccupancyGrid grid = way_round_seen();
  PathPlanner planner(guessing_config());
  ASSERT_GT(lowest_y(planner.plan(grid, Start, Goal, 0)), 4.0);  // nothing in the way
  set_column(grid, 8.1, 4.0, 6.0, Wall);
  EXPECT_LT(lowest_y(replan_as_fresh(planner, grid)), 3.5);
  std::vector<WallRunEnd> ends;
  wall_run_ends(grid, ends);
  const auto north = std::find_if(ends.begin(), ends.end(), [](const WallRunEnd& e) { return e.dy == 1; });
  ASSERT_NE(north, ends.end());
  EXPECT_NEAR(grid.centre({north->cell % grid.width(), north->cell / grid.width()}).y, 6.0, 0.11);
}

}  // namespace
}  // namespace tbots::navigation
