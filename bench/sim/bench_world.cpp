// World::step with five robots on a Leg1-like lab (11 walls, beacon of height 2, V22 default noise,
// latencies and requests; every robot sends motors + 4 sensor requests every cycle, one Say every 10), and
// the same on the largest official maze (CiberRato 2011 final: 15 walls, 90 corners, some slanted faces)
// when ../shared/labs is there.
#include <benchmark/benchmark.h>

#include <optional>
#include <string>
#include <utility>

#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim/world.hpp"

namespace {

using namespace tbots;

Wall rect(double x0, double x1, double y0, double y1, double height) {
  return Wall{height, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

Lab leg1_like_lab() {
  Lab lab;
  lab.width = 28;
  lab.height = 14;
  lab.beacons.push_back(Beacon{{22, 7}, 2.0});
  lab.targets.push_back(Target{{22, 7}, 2.0});
  lab.walls = {
      Wall{3, {{5.5, 12}, {0, 12}, {0, 11.5}, {5, 11.5}, {5, 8.5}, {5.5, 8.5}}},
      Wall{3, {{5.5, 5.5}, {5, 5.5}, {5, 2.5}, {0, 2.5}, {0, 2}, {5.5, 2}}},
      rect(8, 13, 5, 5.5, 3),
      rect(8, 13, 8.5, 9, 3),
      rect(15.5, 16, 2, 12, 3),
      rect(18.5, 19, 4.5, 9.5, 1),
      rect(25.5, 26, 4.5, 9.5, 1),
      rect(20, 24.5, 2, 2.5, 1),
      rect(20, 24.5, 11.5, 12, 1),
      rect(8, 13, 2, 2.5, 3),
      rect(8, 13, 11.5, 12, 3),
  };
  return lab;
}

void register_five(sim::World& world) {
  for (int s = 1; s <= 5; ++s) {
    std::string name = "b";  // (operator+ on a literal trips a GCC 12 -Wrestrict false positive)
    name += std::to_string(s);
    (void)world.register_robot(name, s);
  }
  world.step();
  world.start();
  world.step();
}

// Steps five wandering robots; a finished world is replaced (outside the timing) by a fresh one.
void step_five_robots(benchmark::State& state, const Lab& lab, const Grid& grid) {
  sim::World world(lab, grid, SimParameters{}, 7);
  register_five(world);
  long cycle = 0;
  for (auto _ : state) {
    for (int s = 1; s <= 5; ++s) {
      sim::RobotCommand c;
      // Wander: alternate arcs so robots keep meeting walls and each other.
      const bool left_arc = ((cycle / 40) + s) % 2 == 0;
      c.left = left_arc ? 0.08 : 0.15;
      c.right = left_arc ? 0.15 : 0.08;
      c.sensor_requests = {"IRSensor0", "IRSensor1", "Compass", "Beacon0"};
      if ((cycle + s) % 10 == 0) c.say = "pos 12.3 4.5 heading 90";
      world.set_command(s, std::move(c));
    }
    world.step();
    benchmark::DoNotOptimize(world.frame(1));
    ++cycle;
    if (world.state() == sim::SimState::Finished) {
      state.PauseTiming();
      world = sim::World(lab, grid, SimParameters{}, static_cast<std::uint64_t>(cycle));
      register_five(world);
      state.ResumeTiming();
    }
  }
}

void BM_WorldStepFiveRobots(benchmark::State& state) {
  const Grid grid{{{{3.4, 7}, 0}, {{3.5, 4}, -180}, {{2, 8.5}, 0}, {{3.5, 10}, -90}, {{2, 5.5}, -180}}};
  step_five_robots(state, leg1_like_lab(), grid);
}
BENCHMARK(BM_WorldStepFiveRobots);

void BM_WorldStepFiveRobots2011Final(benchmark::State& state) {
  const std::string dir = std::string(TBOTS_SHARED_DIR) + "/labs/CiberRato2011/";
  const auto lab = protocol::load_lab(dir + "Ciber2011-final-lab.xml");
  const auto grid = protocol::load_grid(dir + "Ciber2011-final-grd.xml");
  if (!lab.ok() || !grid.ok()) {
    state.SkipWithError("CiberRato2011/Ciber2011-final-{lab,grd}.xml not found under ../shared/labs");
    return;
  }
  step_five_robots(state, *lab, *grid);
}
BENCHMARK(BM_WorldStepFiveRobots2011Final);

}  // namespace
