// A whole in-process match (simulator core + TeamBrains, lock-step, no sockets) for a fixed budget of
// cycles, with 5, 10 and 20 robots on a 28 x 14 and a 56 x 28 maze built here. The time per match is the
// cost of that many cycles; the "cycles" rate makes sizes comparable.
// The team codec names slots 1..9 (team::MaxSlot): robot k > 9 runs a TeamBrain of slot ((k - 1) mod 9) + 1,
// whose messages its mates reject (From differs from the sender slot). Its cost is a full robot's; the
// team's behaviour beyond 9 robots is not what this measures.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>

#include "tbots/agent/team_brain.hpp"
#include "tbots/match/in_process_match.hpp"

namespace {

using namespace tbots;

constexpr Tick Cycles = 400;

Wall rect(double x0, double x1, double y0, double y1, double height) {
  return Wall{height, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// scale 1: 28 x 14; scale 2: 56 x 28 with the same walls doubled in size plus a second row of pillars.
Lab make_lab(int scale) {
  const double s = scale;
  Lab lab;
  lab.name = "bench " + std::to_string(28 * scale) + "x" + std::to_string(14 * scale);
  lab.width = 28 * s;
  lab.height = 14 * s;
  lab.beacons.push_back(Beacon{{23.5 * s, 7 * s}, 2.0});
  lab.targets.push_back(Target{{23.5 * s, 7 * s}, 2.0});
  lab.walls = {rect(8 * s, 8.5 * s, 0, 5 * s, 3),        rect(8 * s, 8.5 * s, 9 * s, 14 * s, 3),
               rect(11 * s, 16 * s, 7 * s, 7.5 * s, 1),  rect(13 * s, 14 * s, 10.5 * s, 14 * s, 3),
               rect(13 * s, 14 * s, 0, 3 * s, 3),        rect(19 * s, 19.5 * s, 3 * s, 11 * s, 3),
               rect(21 * s, 26 * s, 9.5 * s, 10 * s, 1), rect(26 * s, 26.5 * s, 3 * s, 10 * s, 1)};
  if (scale > 1) {
    for (int k = 0; k < 4; ++k) {
      const double x = 30 + 5 * k;
      lab.walls.push_back(rect(x, x + 1, 4, 5, 3));
      lab.walls.push_back(rect(x, x + 1, 23, 24, 3));
    }
  }
  return lab;
}

// n start poses in the west room: columns of 5, 1.5 apart, facing east.
Grid make_grid(int n, int scale) {
  Grid g;
  const double y0 = 7.0 * scale - 3.0;
  for (int k = 0; k < n; ++k) {
    g.positions.push_back(GridPosition{{1.5 + 1.5 * (k / 5), y0 + 1.5 * (k % 5)}, 0.0});
  }
  return g;
}

void BM_InProcessMatch(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  const int scale = static_cast<int>(state.range(1));
  const Lab lab = make_lab(scale);
  const Grid grid = make_grid(robots, scale);
  const int team_size = std::min(robots, team::MaxSlot);
  const match::BrainFactory factory = [&](int slot) {
    agent::AgentConfig c;
    c.own_slot = (slot - 1) % team::MaxSlot + 1;
    c.team_size = team_size;
    return agent::make_team_brain(c);
  };
  match::InProcessOptions options;
  options.robots = robots;
  options.seed = 7;
  options.max_cycles = Cycles;
  Tick cycles = 0;
  for (auto _ : state) {
    const auto outcome = match::run_in_process_match(lab, grid, SimParameters{}, factory, options);
    benchmark::DoNotOptimize(outcome.trace_hash);
    cycles += outcome.result.final_cycle;
  }
  state.counters["cycles"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.counters["robot_cycles"] =
      benchmark::Counter(static_cast<double>(cycles) * robots, benchmark::Counter::kIsRate);
  state.SetLabel(lab.name + ", " + std::to_string(robots) + " robots, " + std::to_string(Cycles) + " cycles");
}

BENCHMARK(BM_InProcessMatch)
    ->ArgNames({"robots", "scale"})
    ->ArgsProduct({{5, 10, 20}, {1, 2}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
