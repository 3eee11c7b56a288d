// Per-cycle cost of the occupancy grid and cost of one A* plan. Inputs come from closed-loop runs of the
// planner tests (28 x 14 maze, IR noise 0.1, all four IR every cycle) recorded once, then replayed into fresh
// grids (the grid is deterministic, so a replay reproduces the recorded states, decay batches included).
#include <benchmark/benchmark.h>

#include <vector>

#include "navigation_planner/closed_loop.hpp"

namespace tbots::navigation {
namespace {

using planner_testing::LoopSetup;
using planner_testing::RecordedCycle;

const Vec2 Offset{840.19, 394.38};

struct Recording {
  std::vector<RecordedCycle> cycles;
  OccupancyGrid final_grid;
  Vec2 start;
  Vec2 goal;
};

const Recording& recording() {
  static const Recording r = [] {
    Recording rec;
    LoopSetup s;
    s.start = {{3, 3}, 1.0};
    s.goal = {24.5, 10.5};
    s.budget = 2500;
    planner_testing::run_loop(planner_testing::maze28x14(), s, Offset, &rec.cycles, &rec.final_grid);
    rec.start = s.start.position + Offset;
    rec.goal = s.goal + Offset;
    return rec;
  }();
  return r;
}

// One update per iteration, cycling through the recorded run (a fresh grid at each pass). Arg 1: with the
// team's walls-continue prior (continuation_gap 0.5), which looks at 8 neighbours of every candidate.
void BM_GridUpdate(benchmark::State& state) {
  const Recording& rec = recording();
  OccupancyGridConfig config;
  if (state.range(0) != 0) config.continuation_gap = 0.5;
  OccupancyGrid grid(config);
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == rec.cycles.size()) {
      state.PauseTiming();
      grid = OccupancyGrid{config};
      k = 0;
      state.ResumeTiming();
    }
    const RecordedCycle& c = rec.cycles[k++];
    grid.update(c.pose, c.ir, c.tick, c.collision, c.reversing);
    benchmark::DoNotOptimize(grid.occupied_count());
  }
  state.counters["cycles_recorded"] = static_cast<double>(rec.cycles.size());
}
BENCHMARK(BM_GridUpdate)->Arg(0)->Arg(1);

// A* from the start room to the goal room on the map learned by the end of the run (range(0) = 1: with the
// team's cost on the continuations of seen walls, found again at every plan).
void BM_PlanLearnedMap(benchmark::State& state) {
  const Recording& rec = recording();
  PathPlannerConfig config;
  if (state.range(0) != 0) config.continuation_cost = 8.0;
  PathPlanner planner(config);
  int expansions = 0;
  for (auto _ : state) {
    const Plan& p = planner.plan(rec.final_grid, rec.start, rec.goal, 0);
    expansions = p.expansions;
    benchmark::DoNotOptimize(p.length);
  }
  state.counters["expansions"] = expansions;
}
BENCHMARK(BM_PlanLearnedMap)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The same on the true map (every wall known), across the whole maze.
void BM_PlanKnownMaze(benchmark::State& state) {
  OccupancyGrid grid;
  grid.initialise(Vec2{3, 3} + Offset);
  planner_testing::maze28x14().rasterise(grid, Offset);
  PathPlanner planner;
  int expansions = 0;
  for (auto _ : state) {
    const Plan& p = planner.plan(grid, Vec2{3, 3} + Offset, Vec2{24.5, 10.5} + Offset, 0);
    expansions = p.expansions;
    benchmark::DoNotOptimize(p.length);
  }
  state.counters["expansions"] = expansions;
}
BENCHMARK(BM_PlanKnownMaze)->Unit(benchmark::kMicrosecond);

// An enclosed goal with nothing else known, unknown = free: the flood from the goal proves it enclosed
// (range(0) = 1: with the arena as bounds).
void BM_PlanUnreachable(benchmark::State& state) {
  const planner_testing::World box({{12, 4, 16, 4.3}, {12, 7.7, 16, 8}, {12, 4, 12.3, 8}, {15.7, 4, 16, 8}});
  OccupancyGrid grid;
  grid.initialise(Vec2{4, 6} + Offset);
  box.rasterise(grid, Offset);
  PathPlanner planner;
  if (state.range(0) != 0) planner.set_bounds(PlanBounds{Offset, Offset + Vec2{28, 14}});
  int expansions = 0;
  for (auto _ : state) {
    const Plan& p = planner.plan(grid, Vec2{4, 6} + Offset, Vec2{14, 6} + Offset, 0);
    expansions = p.expansions;
    benchmark::DoNotOptimize(p.status);
  }
  state.counters["expansions"] = expansions;
}
BENCHMARK(BM_PlanUnreachable)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Worst case: a known wall across the whole grid, start and goal on either side: both regions are large, so
// A* searches the start's whole side (150 x 160 cells) before Unreachable (range(0) = 1: arena bounds).
void BM_PlanSplitGrid(benchmark::State& state) {
  const planner_testing::World split({{13.9, -20.0, 14.1, 40.0}});
  OccupancyGrid grid;
  grid.initialise(Vec2{14, 7} + Offset);
  split.rasterise(grid, Offset);
  PathPlanner planner;
  if (state.range(0) != 0) planner.set_bounds(PlanBounds{Offset, Offset + Vec2{28, 14}});
  int expansions = 0;
  for (auto _ : state) {
    const Plan& p = planner.plan(grid, Vec2{4, 6} + Offset, Vec2{24, 6} + Offset, 0);
    expansions = p.expansions;
    benchmark::DoNotOptimize(p.status);
  }
  state.counters["expansions"] = expansions;
}
BENCHMARK(BM_PlanSplitGrid)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The per-cycle planner call when no replan is due: replan check + sub-goal.
void BM_StepWithoutReplan(benchmark::State& state) {
  const Recording& rec = recording();
  PathPlanner planner;
  planner.plan(rec.final_grid, rec.start, rec.goal, 0);
  const Pose2 pose{rec.start, 0.0};
  for (auto _ : state) {
    const PlannerStep s = planner.step(rec.final_grid, pose, rec.goal, 1);
    benchmark::DoNotOptimize(s.subgoal);
  }
}
BENCHMARK(BM_StepWithoutReplan);

}  // namespace
}  // namespace tbots::navigation
