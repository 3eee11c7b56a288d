// Agent step = decode a recorded Measures datagram + TeamBrain::step + encode the Actions, for the five robots
// of the official cooperative recording (coop_5robots_enter_target). Reports the median per step through
// Google Benchmark, and the median / 99th percentile of single steps timed one by one (BM_AgentStepPercentiles).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <cstdio>
#include <string>
#include <vector>

#include "support/jsonl.hpp"
#include "tbots/agent/team_brain.hpp"
#include "tbots/protocol/codec.hpp"

namespace {

struct Stream {
  int slot = 0;
  std::vector<std::string> measures;
};

std::vector<Stream> load() {
  std::vector<Stream> streams(5);
  const std::string path = std::string(TBOTS_SHARED_DIR) + "/recordings/official-2014-coop/coop_5robots_enter_target.jsonl";
  std::vector<tbots::test::RecordedDatagram> recorded;
  try {
    recorded = tbots::test::read_jsonl(path);
  } catch (const std::exception&) {
    return {};
  }
  for (const auto& d : recorded) {
    if (d.dir != "sim->robot" || !d.sim_time || d.robot < 1 || d.robot > 5) continue;
    streams[static_cast<std::size_t>(d.robot - 1)].slot = d.robot;
    streams[static_cast<std::size_t>(d.robot - 1)].measures.push_back(d.data);
  }
  return streams;
}

const std::vector<Stream>& streams() {
  static const std::vector<Stream> s = load();
  return s;
}

void BM_AgentStep(benchmark::State& state) {
  const auto& all = streams();
  if (all.empty() || all[0].measures.empty()) {
    state.SkipWithError("recordings not found in ../shared");
    return;
  }
  std::vector<tbots::agent::TeamBrain> brains;
  for (int slot = 1; slot <= 5; ++slot) {
    tbots::agent::AgentConfig c;
    c.own_slot = slot;
    brains.emplace_back(c);
    brains.back().start(tbots::SimParameters{});
  }
  std::size_t i = 0;
  std::size_t robot = 0;
  for (auto _ : state) {
    const auto& s = all[robot];
    const auto m = tbots::protocol::decode_measures(s.measures[i % s.measures.size()]);
    if (m.ok()) {
      const auto actions = brains[robot].step(*m);
      auto text = tbots::protocol::encode_actions(actions);
      benchmark::DoNotOptimize(text);
    }
    robot = (robot + 1) % all.size();
    if (robot == 0) ++i;
  }
}
BENCHMARK(BM_AgentStep);

void BM_AgentStepPercentiles(benchmark::State& state) {
  const auto& all = streams();
  if (all.empty() || all[0].measures.empty()) {
    state.SkipWithError("recordings not found in ../shared");
    return;
  }
  for (auto _ : state) {
    std::vector<double> us;
    for (const auto& s : all) {
      tbots::agent::AgentConfig c;
      c.own_slot = s.slot;
      tbots::agent::TeamBrain brain(c);
      brain.start(tbots::SimParameters{});
      for (const auto& text : s.measures) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto m = tbots::protocol::decode_measures(text);
        if (m.ok()) {
          auto out = tbots::protocol::encode_actions(brain.step(*m));
          benchmark::DoNotOptimize(out);
        }
        us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      }
    }
    std::sort(us.begin(), us.end());
    state.counters["median_us"] = us[us.size() / 2];
    state.counters["p99_us"] = us[us.size() * 99 / 100];
    state.counters["steps"] = static_cast<double>(us.size());
  }
}
BENCHMARK(BM_AgentStepPercentiles)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
