#include "tbots/navigation/go_to_point.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "navigation/scenarios.hpp"
#include "navigation/test_world.hpp"
#include "tbots/core/rng.hpp"

namespace tbots::navigation {
namespace {

using testing::Scenario;
using testing::TestWorld;

constexpr int Budget = 3000;

struct Outcome {
  NavStatus status = NavStatus::Running;
  int cycles = 0;
  int collisions = 0;
  double true_distance = 0.0;  // from the goal, truth
  int max_requests = 0;
};

// The facade in the loop: only requested sensors arrive (budget 4), compass 4 cycles old, GPS every cycle.
Outcome run_facade(const Scenario& sc, const testing::WorldConfig& wc, double heading, std::uint64_t seed) {
  TestWorld world(sc.walls, {sc.start, heading}, wc, seed);
  GoToPoint nav;
  nav.set_goal(sc.goal + wc.gps_offset);
  MotorCommand command;
  std::vector<std::string> requested;
  Outcome o;
  for (int t = 0; t < Budget; ++t) {
    if (t > 0) world.step(command);
    world.update_sensors();
    CycleInput in;
    in.time = t;
    in.gps = world.gps();
    in.collision = world.collided();
    in.last_command = command;
    for (const std::string& r : requested) {
      if (r == "Compass") in.compass_rad = world.compass_rad();
      for (int i = 0; i < NumIr; ++i) {
        if (r == "IRSensor" + std::to_string(i)) in.ir[static_cast<std::size_t>(i)] = world.ir_value(i);
      }
    }
    const GoToPointOutput out = nav.step(in);
    o.max_requests = std::max(o.max_requests, static_cast<int>(out.requests.size()));
    o.cycles = t;
    if (out.status != NavStatus::Running) {
      o.status = out.status;
      break;
    }
    command = out.motors;
    requested = out.requests;
  }
  o.collisions = world.collisions();
  o.true_distance = distance(world.truth().position, sc.goal);
  return o;
}

double median(std::vector<int> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void scenario_table(const char* title, const testing::WorldConfig& wc, int seeds, double min_success) {
  std::printf("\n  %s: %d seeded start headings per scenario, budget %d cycles\n", title, seeds, Budget);
  std::printf("  %-18s %8s %9s %10s %10s %10s %14s\n", "scenario", "success", "median", "lower bnd", "ratio",
              "max ratio", "max collisions");
  for (const Scenario& sc : testing::scenarios()) {
    int success = 0;
    int max_collisions = 0;
    std::vector<int> cycles;
    const double lower = distance(sc.start, sc.goal) / MaxMotorPower;
    for (int k = 0; k < seeds; ++k) {
      const std::uint64_t seed = 100 + static_cast<std::uint64_t>(k);
      Rng rng = Rng::derive(seed, "heading");
      const double heading = rng.uniform(-Pi, Pi);
      const Outcome o = run_facade(sc, wc, heading, seed);
      EXPECT_LE(o.max_requests, 4);
      // Reached counts only if the true centre is really near the goal (tolerance 0.4 + estimation error).
      const bool ok = sc.reachable ? (o.status == NavStatus::Reached && o.true_distance < 1.0)
                                   : o.status == NavStatus::NoPath;
      if (ok) {
        ++success;
        cycles.push_back(o.cycles);
      } else {
        std::printf("    %s seed %llu heading %.2f: %s after %d cycles, %.2f from goal\n", sc.name.c_str(),
                    static_cast<unsigned long long>(seed), heading, to_string(o.status), o.cycles,
                    o.true_distance);
      }
      max_collisions = std::max(max_collisions, o.collisions);
      EXPECT_LE(o.collisions, 6) << sc.name << " seed " << seed;
      if (ok) {
        EXPECT_LE(o.cycles, 15.0 * lower) << sc.name << " seed " << seed;  // no endless dithering
      }
    }
    const int worst = cycles.empty() ? 0 : *std::max_element(cycles.begin(), cycles.end());
    std::printf("  %-18s %5d/%-2d %9.0f %10.0f %10.2f %10.2f %14d\n", sc.name.c_str(), success, seeds,
                median(cycles), lower, median(cycles) / lower, worst / lower, max_collisions);
    EXPECT_GE(success, static_cast<int>(min_success * seeds)) << sc.name;
  }
}

TEST(GoToPoint, ScenariosThroughTheFacadeWithoutNoise) {
  testing::WorldConfig wc;
  wc.gps_offset = {840.19, 394.38};
  wc.compass_latency = 4;
  scenario_table("go-to-point, no noise (requests budget 4, compass 4 cycles old)", wc, 8, 1.0);
}

TEST(GoToPoint, ScenariosThroughTheFacadeWithV22Noise) {
  scenario_table("go-to-point, V22 noise (GPS 0.5 + offset, IR 0.1, motors 1.5 %, compass 2 deg 4 late)",
                 testing::noisy_world_config(), 20, 0.8);
}

TEST(GoToPoint, NoGoalStops) {
  GoToPoint nav;
  CycleInput in;
  in.gps = Vec2{1, 1};
  const GoToPointOutput out = nav.step(in);
  EXPECT_EQ(out.status, NavStatus::NoPath);
  EXPECT_EQ(out.motors, MotorCommand{});
  EXPECT_LE(out.requests.size(), 4U);
}

TEST(GoToPoint, AcquiresHeadingFirstAndAsksForTheCompass) {
  GoToPoint nav;
  nav.set_goal({10, 10});
  CycleInput in;
  in.gps = Vec2{1, 1};
  const GoToPointOutput out = nav.step(in);
  EXPECT_EQ(out.status, NavStatus::Running);
  EXPECT_EQ(out.reason, "acquiring heading");
  EXPECT_NE(std::find(out.requests.begin(), out.requests.end(), "Compass"), out.requests.end());
  EXPECT_NE(std::find(out.requests.begin(), out.requests.end(), "IRSensor0"), out.requests.end());
}

TEST(GoToPoint, DeterministicTwice) {
  const Scenario sc = testing::scenarios()[2];
  const Outcome a = run_facade(sc, testing::noisy_world_config(), 0.5, 7);
  const Outcome b = run_facade(sc, testing::noisy_world_config(), 0.5, 7);
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_EQ(a.true_distance, b.true_distance);
}

}  // namespace
}  // namespace tbots::navigation
