// The team message codec on the messages a match carries: a robot in GroundFound with two sightings, a ground
// fix, a leader, the on-ground table and three wall runs (the common case once walls are shared), and the same
// without wall runs.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "tbots/team/team_knowledge.hpp"
#include "tbots/team/team_message.hpp"

namespace tbots::team {
namespace {

TeamMessage typical(int sender, bool walls) {
  TeamMessage m;
  m.sender_slot = sender;
  m.sequence = 812;
  m.mode = TeamMode::GroundFound;
  m.position = {851.3 + sender, 402.6};
  m.heading_rad = 1.2;
  m.sightings = {BeaconSighting{{860.1, 401.0}, 0.7, 120, 2}, BeaconSighting{{855.4, 399.2}, 1.1, 300, 4}};
  m.ground = GroundFix{{862.0, 404.5}, 60, 3, 12};
  m.beacon_dir_rad = 0.9;
  m.leader = LeaderClaim{3, 40};
  m.knows_beacon_mask = 0x1F;
  m.knows_ground_mask = 0x1D;
  for (int k = 0; k < 5; ++k) m.ground_table[static_cast<std::size_t>(k)] = GroundReport{k == 2, 3 + k};
  if (walls) {
    m.walls = {WallRun{{850.0, 405.5}, false, 6.2}, WallRun{{849.8, 401.0}, true, 3.4},
               WallRun{{853.1, 398.2}, false, 1.0}};
  }
  return m;
}

void BM_Decode(benchmark::State& state) {
  const std::string text = encode(typical(2, state.range(0) != 0));
  for (auto _ : state) {
    auto m = decode(text);
    benchmark::DoNotOptimize(m);
  }
  state.counters["chars"] = static_cast<double>(text.size());
}
BENCHMARK(BM_Decode)->Arg(0)->Arg(1)->ArgName("walls");

void BM_Encode(benchmark::State& state) {
  const TeamMessage m = typical(2, state.range(0) != 0);
  for (auto _ : state) {
    std::string text = encode(m);
    benchmark::DoNotOptimize(text);
  }
}
BENCHMARK(BM_Encode)->Arg(0)->Arg(1)->ArgName("walls");

// One robot's cycle of listening: the four teammates' messages.
void BM_HearFour(benchmark::State& state) {
  TeamConfig config;
  config.own_slot = 1;
  std::vector<std::string> texts;
  for (int k = 2; k <= 5; ++k) texts.push_back(encode(typical(k, state.range(0) != 0)));
  TeamKnowledge team(config);
  for (auto _ : state) {
    for (std::size_t k = 0; k < texts.size(); ++k) {
      benchmark::DoNotOptimize(team.hear(static_cast<int>(k) + 2, texts[k], 813));
    }
    team.forget_heard_walls();
  }
}
BENCHMARK(BM_HearFour)->Arg(0)->Arg(1)->ArgName("walls");

}  // namespace
}  // namespace tbots::team
