// The same seed gives the same trace; another seed another one (DESIGN.md: determinism is tested).
#include <gtest/gtest.h>

#include "sim/sim_fixtures.hpp"

namespace tbots::sim {
namespace {

using namespace testing;

std::uint64_t run(std::uint64_t seed) {
  Lab lab = empty_lab();
  lab.walls.push_back(rect(10, 5, 11, 9));
  lab.beacons.push_back(Beacon{{20, 7}, 2.0});
  lab.targets.push_back(Target{{20, 7}, 2.0});
  World w(lab, grid_of({{{3, 7}, 0}, {{3, 4}, 0}, {{3, 10}, 0}}), SimParameters{}, seed);  // V22 noise
  register_and_start(w, 3);
  for (int t = 0; t < 300; ++t) {
    for (int s = 1; s <= 3; ++s) {
      RobotCommand c = drive(0.1 + 0.01 * s, 0.12 - 0.005 * ((t / 20) % 3));
      c.sensor_requests = {"IRSensor0", "Compass", "Beacon0", "Ground"};
      if (t % 10 == 0) {
        std::string text = "r";
        text += std::to_string(s);
        text += " at ";
        text += std::to_string(t);
        c.say = text;
      }
      w.set_command(s, c);
    }
    w.step();
  }
  return w.trace_hash();
}

TEST(Determinism, SameSeedSameTraceHash) {
  EXPECT_EQ(run(42), run(42));
}

TEST(Determinism, DifferentSeedDifferentTraceHash) {
  EXPECT_NE(run(42), run(43));
}

TEST(Determinism, NoiseFreeRunDoesNotDependOnTheSeedExceptGpsOffset) {
  const auto noise_free = [](std::uint64_t seed) {
    WorldOptions o;
    o.gps_offset = OfficialGpsOffset;
    World w(empty_lab(), grid_of({{{3, 7}, 0}}), exact_parameters(), seed, o);
    register_and_start(w, 1);
    w.set_command(1, drive(0.1, 0.15));
    for (int i = 0; i < 50; ++i) w.step();
    return w.trace_hash();
  };
  EXPECT_EQ(noise_free(1), noise_free(2));
}

}  // namespace
}  // namespace tbots::sim
