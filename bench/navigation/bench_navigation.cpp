// Time of one go-to-point step (estimator + memory + Tangent Bug + scheduler) on realistic inputs: the
// inputs of closed-loop runs in the noisy scenario worlds are recorded once, then replayed into fresh
// instances (the stack is deterministic, so a replay reproduces the recorded internal states).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "navigation/scenarios.hpp"
#include "navigation/test_world.hpp"
#include "tbots/navigation/go_to_point.hpp"

namespace tbots::navigation {
namespace {

struct Recording {
  Vec2 goal;
  std::vector<CycleInput> inputs;
};

Recording record(const testing::Scenario& sc, std::uint64_t seed, int max_cycles) {
  const testing::WorldConfig wc = testing::noisy_world_config();
  testing::TestWorld world(sc.walls, {sc.start, 0.3 * static_cast<double>(seed)}, wc, seed);
  GoToPoint nav;
  Recording rec{sc.goal + wc.gps_offset, {}};
  nav.set_goal(rec.goal);
  MotorCommand command;
  std::vector<std::string> requested;
  for (int t = 0; t < max_cycles; ++t) {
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
    rec.inputs.push_back(in);
    const GoToPointOutput out = nav.step(in);
    if (out.status != NavStatus::Running) break;
    command = out.motors;
    requested = out.requests;
  }
  return rec;
}

const std::vector<Recording>& recordings() {
  static const std::vector<Recording> all = [] {
    std::vector<Recording> r;
    for (const testing::Scenario& sc : testing::scenarios()) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) r.push_back(record(sc, seed, 3000));
    }
    return r;
  }();
  return all;
}

// Google Benchmark's loop over all recorded cycles; use --benchmark_repetitions for the spread.
void BM_GoToPointStep(benchmark::State& state) {
  const auto& recs = recordings();
  std::size_t r = 0;
  std::size_t i = 0;
  GoToPoint nav;
  nav.set_goal(recs[0].goal);
  for (auto _ : state) {
    if (i == recs[r].inputs.size()) {
      state.PauseTiming();
      r = (r + 1) % recs.size();
      i = 0;
      nav = GoToPoint();
      nav.set_goal(recs[r].goal);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(nav.step(recs[r].inputs[i]));
    ++i;
  }
}
BENCHMARK(BM_GoToPointStep);

// Every recorded cycle timed on its own: median, p99 and max (microseconds) as counters.
void BM_GoToPointStepPercentiles(benchmark::State& state) {
  const auto& recs = recordings();
  std::vector<double> us;
  for (auto _ : state) {
    us.clear();
    for (const Recording& rec : recs) {
      GoToPoint nav;
      nav.set_goal(rec.goal);
      for (const CycleInput& in : rec.inputs) {
        const auto t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(nav.step(in));
        const auto t1 = std::chrono::steady_clock::now();
        us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      }
    }
  }
  std::sort(us.begin(), us.end());
  state.counters["cycles"] = static_cast<double>(us.size());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[us.size() * 99 / 100];
  state.counters["max_us"] = us.back();
}
BENCHMARK(BM_GoToPointStepPercentiles)->Iterations(3)->Unit(benchmark::kMillisecond);

void BM_PoseFilterStepWithDelayedCompass(benchmark::State& state) {
  PoseFilterConfig c;
  c.initial_heading_rad = 0.0;
  PoseFilter f(c);
  Tick t = 0;
  for (auto _ : state) {
    f.step({t, {0.1, 0.12}, false, Vec2{0.01 * static_cast<double>(t), 0.0}, 0.0});
    ++t;
  }
}
BENCHMARK(BM_PoseFilterStepWithDelayedCompass);

}  // namespace
}  // namespace tbots::navigation
