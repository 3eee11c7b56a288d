// The planner keeps its obstacle-distance field and passable cells up to date from the grid's change log
// between plans. Whatever the grid and the bounds went through, every value and every plan must be exactly
// what a fresh planner (which computes everything from scratch) gives.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "tbots/navigation/occupancy_grid.hpp"
#include "tbots/navigation/path_planner.hpp"

namespace tbots::navigation {
namespace {

constexpr float Wall = 4.0F;
constexpr float Cleared = -1.0F;

// Every cell centre gives the same obstacle distance and blocked flag, and the plan is the same.
void expect_same_as_fresh(PathPlanner& kept, const OccupancyGrid& grid, Vec2 start, Vec2 goal, Tick tick,
                          int round) {
  PathPlanner fresh;
  fresh.set_bounds(kept.bounds());
  const Plan& a = kept.plan(grid, start, goal, tick);
  const Plan& b = fresh.plan(grid, start, goal, tick);
  ASSERT_EQ(a.status, b.status) << "round " << round;
  ASSERT_EQ(a.points, b.points) << "round " << round;
  ASSERT_EQ(a.expansions, b.expansions) << "round " << round;
  int differing = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Vec2 p = grid.centre({x, y});
      if (kept.obstacle_distance(p) != fresh.obstacle_distance(p) || kept.blocked(p) != fresh.blocked(p)) {
        ++differing;
      }
    }
  }
  ASSERT_EQ(differing, 0) << "round " << round;
}

TEST(PlannerField, KeptFieldEqualsAFreshOneThroughWallsComingAndGoingAndBoundsMoving) {
  OccupancyGrid grid;
  const Vec2 centre{100.0, 50.0};
  grid.initialise(centre);
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> col(2, grid.width() - 3);
  std::uniform_int_distribution<int> row(2, grid.height() - 3);
  std::uniform_int_distribution<int> len(1, 25);
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  PathPlanner kept;
  const Vec2 start = centre + Vec2{-20.0, 0.3};
  const Vec2 goal = centre + Vec2{20.0, -0.7};
  int removals = 0;
  int additions = 0;
  std::vector<CellIndex> lone;
  for (int round = 0; round < 120; ++round) {
    // A few wall pieces appear or are cleared (a cleared piece removes Occupied cells if it hits some).
    const int pieces = round % 17 == 16 ? 400 : 1 + round % 5;  // sometimes a flood of changes at once
    for (int k = 0; k < pieces; ++k) {
      const int x0 = col(rng);
      const int y0 = row(rng);
      const bool vertical = kind(rng) < 5;
      const bool clear = kind(rng) < 4;
      for (int i = 0; i < len(rng); ++i) {
        const CellIndex c{vertical ? x0 : std::min(grid.width() - 3, x0 + i),
                          vertical ? std::min(grid.height() - 3, y0 + i) : y0};
        if (c.x == grid.clamped_cell_of(start).x && c.y == grid.clamped_cell_of(start).y) continue;
        const bool was = grid.state(c) == CellState::Occupied;
        grid.set_log_odds(c, clear ? Cleared : Wall);
        removals += was && clear ? 1 : 0;
        additions += !was && !clear ? 1 : 0;
      }
    }
    // Lone cells (a teammate seen once) appear, and later vanish: nothing else explains their neighbours'
    // distances, so a removal that misses a cell within cost_range shows.
    for (int k = 0; k < 6; ++k) {
      const CellIndex c{col(rng), row(rng)};
      if (grid.state(c) != CellState::Occupied) {
        grid.set_log_odds(c, Wall);
        lone.push_back(c);
        ++additions;
      }
    }
    while (lone.size() > 20) {
      const CellIndex c = lone.front();
      lone.erase(lone.begin());
      removals += grid.state(c) == CellState::Occupied ? 1 : 0;
      grid.set_log_odds(c, Cleared);
    }
    // A cell that goes back and forth between two plans leaves the field as it was.
    const CellIndex flicker{col(rng), row(rng)};
    const float before = grid.log_odds(flicker);
    grid.set_log_odds(flicker, Wall);
    grid.set_log_odds(flicker, before);
    // The bounds move, shrink, grow, or go away now and then.
    if (round % 3 == 0) {
      kept.set_bounds(PlanBounds{centre - Vec2{25.0 + 5.0 * jitter(rng), 12.0 + 3.0 * jitter(rng)},
                                 centre + Vec2{25.0 + 5.0 * jitter(rng), 12.0 + 3.0 * jitter(rng)}});
    } else if (round % 11 == 0) {
      kept.set_bounds(std::nullopt);
    }
    expect_same_as_fresh(kept, grid, start, goal, round, round);
  }
  EXPECT_GT(removals, 500);
  EXPECT_GT(additions, 500);
}

TEST(PlannerField, AnotherGridOrAReinitialisedOneIsNotMistakenForTheLastOne) {
  OccupancyGrid a;
  a.initialise({0.0, 0.0});
  for (int y = 60; y < 100; ++y) a.set_log_odds({150, y}, Wall);
  OccupancyGrid b = a;  // the same history so far, then a different wall
  for (int y = 60; y < 100; ++y) b.set_log_odds({150, y}, Cleared);
  for (int x = 100; x < 140; ++x) b.set_log_odds({x, 85}, Wall);
  PathPlanner kept;
  const Vec2 start{-10.0, 0.0};
  const Vec2 goal{10.0, 0.0};
  expect_same_as_fresh(kept, a, start, goal, 0, 0);
  expect_same_as_fresh(kept, b, start, goal, 1, 1);
  expect_same_as_fresh(kept, a, start, goal, 2, 2);
  a.initialise({0.0, 0.0});  // the same geometry, everything forgotten
  expect_same_as_fresh(kept, a, start, goal, 3, 3);
  // A grid of its own whose versions overlap the last one's: its log since that version is not the news.
  OccupancyGrid c;
  c.initialise({0.0, 0.0});
  for (int x = 100; x < 180; ++x) c.set_log_odds({x, 70}, Wall);
  OccupancyGrid d;
  d.initialise({0.0, 0.0});
  for (int y = 60; y < 100; ++y) d.set_log_odds({150, y}, Wall);
  expect_same_as_fresh(kept, d, start, goal, 4, 4);
  ASSERT_LT(d.occupied_version(), c.occupied_version());
  expect_same_as_fresh(kept, c, start, goal, 5, 5);
}

TEST(OccupancyGridChangeLog, ListsTheCellsThatChangedAndSaysWhenItNoLongerReachesBack) {
  OccupancyGrid grid;
  grid.initialise({0.0, 0.0});
  const std::uint64_t v0 = grid.occupied_version();
  ASSERT_TRUE(grid.occupied_changes_since(v0).has_value());
  EXPECT_TRUE(grid.occupied_changes_since(v0)->empty());
  grid.set_log_odds({10, 20}, Wall);
  grid.set_log_odds({10, 20}, 3.0F);  // still Occupied: not a change
  grid.set_log_odds({11, 20}, 0.1F);  // not Occupied: not a change
  grid.set_log_odds({10, 20}, Cleared);
  const auto changes = grid.occupied_changes_since(v0);
  ASSERT_TRUE(changes.has_value());
  const int i = grid.index({10, 20});
  ASSERT_EQ(changes->size(), 2U);
  EXPECT_EQ((*changes)[0], i);
  EXPECT_EQ((*changes)[1], i);
  EXPECT_FALSE(grid.occupied_changes_since(grid.occupied_version() + 1).has_value());
  // More changes than the log holds: the old version can no longer be served.
  for (std::size_t k = 0; k < OccupancyGrid::ChangeLogCapacity; ++k) {
    grid.set_log_odds({20 + static_cast<int>(k % 200), 30 + static_cast<int>(k / 200)}, Wall);
  }
  EXPECT_FALSE(grid.occupied_changes_since(v0).has_value());
  const std::uint64_t v1 = grid.occupied_version();
  grid.initialise({0.0, 0.0});
  EXPECT_FALSE(grid.occupied_changes_since(v1).has_value());
}

}  // namespace
}  // namespace tbots::navigation
