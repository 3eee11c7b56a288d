// A whole lock-step match with five scripted clients: it finishes by itself, writes the result JSON, and the
// same seed with the same scripted actions gives the same trace file twice.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "harness.hpp"
#include "tbots/sim/trace_hasher.hpp"

namespace tbots::server_test {
namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct MatchOutput {
  std::string trace;
  std::string result;
  std::uint64_t world_hash = 0;
  sim_server::RunSummary summary;
};

// Five robots on a circle of radius 1.9 around the target centre (22, 7), facing it (the 2014 cooperative
// recording's grid). Each requests Ground every cycle and drives 0.1/0.1 until it reads Ground 0, then stops.
MatchOutput run_match(std::uint64_t seed, int sim_time, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("tbots_match_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  SimParameters params;
  params.sim_time = sim_time;
  const Lab lab = load_lab_or_throw(leg1_lab_path());
  const Grid grid = load_grid_or_throw(coop_recordings() / "files" / "coop_outside_target_grid.xml");
  auto config = test_config();
  config.autostart = 5;
  config.seed = seed;
  config.trace_path = (dir / "trace.jsonl").string();
  config.result_path = (dir / "result.json").string();
  config.log_path = (dir / "sim.log").string();

  MatchOutput out;
  {
    ServerRun run(sim::World(lab, grid, params, seed), grid, config);
    std::vector<TestClient> clients(5);
    std::vector<TestClient*> ptrs;
    std::vector<std::string> regs;
    for (int k = 0; k < 5; ++k) {
      ptrs.push_back(&clients[static_cast<std::size_t>(k)]);
      regs.push_back(robot_registration("m" + std::to_string(k + 1), k + 1));
    }
    EXPECT_TRUE(register_for_autostart(ptrs, run.port(), regs));
    std::vector<bool> inside(5, false);
    const int cycles = drive(
        ptrs,
        [&](std::size_t i, const std::string& m) {
          if (m.find("Ground=\"0\"") != std::string::npos) inside[i] = true;
          return with_nul(std::string("<Actions LeftMotor=\"") + (inside[i] ? "0" : "0.1") + "\" RightMotor=\"" +
                          (inside[i] ? "0" : "0.1") + "\"><SensorRequests Ground=\"Yes\"/></Actions>");
        },
        sim_time + 50);
    EXPECT_GT(cycles, sim_time);
    out.summary = run.join();
    out.world_hash = run.server().world().trace_hash();
    EXPECT_EQ(run.server().counters().sync_timeouts, 0U);
  }
  out.trace = read_file(dir / "trace.jsonl");
  out.result = read_file(dir / "result.json");
  EXPECT_NE(read_file(dir / "sim.log").find("</Log>"), std::string::npos);
  fs::remove_all(dir);
  return out;
}

std::uint64_t text_hash(const std::string& s) {
  sim::TraceHasher h;
  h.add(std::string_view(s));
  return h.value();
}

TEST(ServerMatch, FiveClientsFinishAndTheResultHasTheKeys) {
  TBOTS_REQUIRE_SHARED();
  const MatchOutput m = run_match(4, 300, "keys");
  EXPECT_EQ(m.summary.reason, sim_server::EndReason::SimTime);
  EXPECT_EQ(m.summary.final_cycle, 300);
  ASSERT_TRUE(m.summary.all_in_cycle);
  const std::string& r = m.result;
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.rfind("{\"lab\":\"CiberRTSS2007 Stage 1\",\"seed\":4,\"final_cycle\":300,", 0), 0U) << r;
  EXPECT_NE(r.find("\"team\":{\"all_in_target\":true,\"all_in_cycle\":" + std::to_string(*m.summary.all_in_cycle) + "}"),
            std::string::npos)
      << r;
  EXPECT_EQ(count_of(r, "\"slot\":"), 5);
  EXPECT_EQ(count_of(r, "\"entered_target_cycle\":null"), 0) << r;
  EXPECT_EQ(count_of(r, "\"entered_target_cycle\":"), 5);
  EXPECT_EQ(count_of(r, "\"finished_cycle\":null"), 5);  // nobody sent EndLed
  EXPECT_EQ(count_of(r, "\"collisions\":"), 5);
  EXPECT_EQ(count_of(r, "\"score\":"), 5);
  EXPECT_EQ(count_of(r, "\"state\":\"Running\""), 5);
  EXPECT_NE(r.find("\"end_reason\":\"sim_time\""), std::string::npos);
  // entered_target_cycle of each robot <= all_in_cycle (everybody was in by then).
  const std::string key = "\"entered_target_cycle\":";
  for (std::size_t p = r.find(key); p != std::string::npos; p = r.find(key, p + key.size())) {
    EXPECT_LE(std::stol(r.substr(p + key.size())), *m.summary.all_in_cycle);
  }
  // The trace: one line per cycle until the end, the last one at time 300.
  const int lines = count_of(m.trace, "\n");
  EXPECT_GT(lines, 300);
  EXPECT_NE(m.trace.find("{\"cycle\":" + std::to_string(lines) + ",\"time\":300,\"sim_state\":\"Finished\""),
            std::string::npos);
}

TEST(ServerMatch, SameSeedSameActionsSameTrace) {
  TBOTS_REQUIRE_SHARED();
  const MatchOutput a = run_match(9, 120, "det_a");
  const MatchOutput b = run_match(9, 120, "det_b");
  ASSERT_FALSE(a.trace.empty());
  EXPECT_EQ(text_hash(a.trace), text_hash(b.trace));
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_EQ(a.world_hash, b.world_hash);
  EXPECT_EQ(a.result, b.result);
  // A different seed gives a different trace (the hash is not blind).
  const MatchOutput c = run_match(10, 120, "det_c");
  EXPECT_NE(text_hash(a.trace), text_hash(c.trace));
  EXPECT_NE(a.world_hash, c.world_hash);
}

}  // namespace
}  // namespace tbots::server_test
