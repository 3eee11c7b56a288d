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

int enclosed_answers_kept = 0;

// Every cell centre gives the same obstacle distance and blocked flag, and the plan is the same.
void expect_same_as_fresh(PathPlanner& kept, const OccupancyGrid& grid, Vec2 start, Vec2 goal, Tick tick,
                          int round) {
  PathPlanner fresh;
  fresh.set_bounds(kept.bounds());
  const Plan& a = kept.plan(grid, start, goal, tick);
  const Plan& b = fresh.plan(grid, start, goal, tick);
  ASSERT_EQ(a.status, b.status) << "round " << round;
  ASSERT_EQ(a.points, b.points) << "round " << round;
  // The kept planner answers an enclosed goal it has proved so without a search (PathPlanner::still_enclosed):
  // the same answer, no nodes.
  if (a.status == PlanStatus::Unreachable && a.expansions == 0 && b.expansions > 0) {
    ++enclosed_answers_kept;
  } else {
    ASSERT_EQ(a.expansions, b.expansions) << "round " << round;
  }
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
  std::printf("%d enclosed answers without a search\n", enclosed_answers_kept);
}

TEST(PlannerField, AnEnclosedGoalKeptSoAgreesWithAFreshSearchThroughDoorsOpeningAndClosing) {
  // A box around the goal whose walls get holes and have them closed again, wall pieces around it, and
  // starts outside, beside the walls and inside: every plan is the fresh planner's.
  OccupancyGrid grid;
  const Vec2 centre{100.0, 50.0};
  grid.initialise(centre);
  const CellIndex c0 = *grid.cell_of(centre);
  const int half = 20;  // the box: 41 x 41 cells, walls one or two cells thick
  const auto wall_cell = [&](int x, int y) {
    return (std::abs(x - c0.x) == half || std::abs(y - c0.y) == half ||
            (std::abs(x - c0.x) == half - 1 && (x + y) % 3 != 0)) &&
           std::abs(x - c0.x) <= half && std::abs(y - c0.y) <= half;
  };
  for (int y = c0.y - half; y <= c0.y + half; ++y) {
    for (int x = c0.x - half; x <= c0.x + half; ++x) {
      if (wall_cell(x, y)) grid.set_log_odds({x, y}, Wall);
    }
  }
  std::mt19937 rng(1214);
  std::uniform_int_distribution<int> around(-half - 12, half + 12);
  std::uniform_int_distribution<int> len(1, 12);
  std::uniform_int_distribution<int> kind(0, 9);
  PathPlanner kept;
  const Vec2 goal = centre + Vec2{0.3, -0.2};
  enclosed_answers_kept = 0;
  int found = 0;
  std::vector<CellIndex> hole;
  for (int round = 0; round < 300; ++round) {
    const int k = kind(rng);
    if (k < 1 && hole.empty()) {
      // A hole in a wall, 10 to 21 cells long.
      const int x0 = c0.x + around(rng) / 2;
      const bool left = kind(rng) < 5;
      for (int i = 0; i < 10 + len(rng); ++i) {
        const CellIndex c = left ? CellIndex{c0.x - half + (i % 2), c0.y - 8 + i / 2} : CellIndex{x0 + i / 2, c0.y + half - (i % 2)};
        if (grid.state(c) == CellState::Occupied) {
          grid.set_log_odds(c, Cleared);
          hole.push_back(c);
        }
      }
    } else if (k < 5 && !hole.empty()) {
      for (const CellIndex& c : hole) grid.set_log_odds(c, Wall);  // closed again
      hole.clear();
    } else if (k < 7) {
      // A wall piece near the box appears or goes (never one of the box's own cells).
      const int x0 = c0.x + around(rng);
      const int y0 = c0.y + around(rng);
      const bool clear = kind(rng) < 5;
      for (int i = 0; i < len(rng); ++i) {
        const CellIndex c{x0 + i, y0};
        if (!grid.in_grid(c) || wall_cell(c.x, c.y)) continue;
        grid.set_log_odds(c, clear ? Cleared : Wall);
      }
    }
    // Starts far outside, just outside a wall (the cells opened around it reach over), or inside.
    Vec2 start;
    switch (round % 8) {
      case 5: start = centre + Vec2{-2.1 - 0.05 * (round % 5), 0.3}; break;
      case 6: start = centre + Vec2{0.2 * (round % 7) - 0.6, 2.15}; break;
      case 7: start = centre + Vec2{-1.2, 1.1 - 0.1 * (round % 6)}; break;
      default: start = centre + Vec2{-8.0 + 0.3 * (round % 8), 0.1 * (round % 7) - 5.0 * (round % 3)}; break;
    }
    if (grid.occupied(grid.index(*grid.cell_of(start)))) continue;
    expect_same_as_fresh(kept, grid, start, goal, round, round);
    found += kept.last_plan().status == PlanStatus::Found ? 1 : 0;
  }
  std::printf("%d enclosed answers without a search, %d plans found\n", enclosed_answers_kept, found);
  EXPECT_GT(enclosed_answers_kept, 30);
  EXPECT_GT(found, 30);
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
