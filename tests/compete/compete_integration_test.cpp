// tbots-compete end to end: real tbots-sim and tbot processes on the project's default maze, a short match.
// Skips when the simulator or the agent executable is not built.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "integration/child_process.hpp"
#include "tbots/render/json.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

// Processes whose command line mentions `needle` (our temp folder): none may survive a run.
int processes_mentioning(const std::string& needle) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read(e.path() / "cmdline");
    for (char& c : cmdline) {
      if (c == '\0') c = ' ';
    }
    if (cmdline.find(needle) != std::string::npos) ++n;
  }
  return n;
}

class CompeteRun : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* exe : {TBOTS_SIM_EXE, TBOTS_TBOT_EXE}) {
      if (::access(exe, X_OK) != 0)
        GTEST_SKIP() << exe << " is not built: tbots-compete not checked end to end";
    }
    dir_ = fs::temp_directory_path() / ("tbots-compete-it-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "short.xml") << "<Parameters SimTime=\"150\"/>\n";
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
  const std::string lab_ = std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-lab.xml";
  const std::string grid_ = std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-grid.xml";
};

TEST_F(CompeteRun, OneSeedOnTheDefaultMazeWritesTheRunFolderAndSummaries) {
  const fs::path run = dir_ / "run";
  const auto r = tbots::testing::run_child(
      {TBOTS_COMPETE_EXE, lab_, grid_, "--seeds", "1", "-j", "1", "--param", (dir_ / "short.xml").string(),
       "--out", run.string(), "--sim", TBOTS_SIM_EXE, "--tbot", TBOTS_TBOT_EXE, "--timeout", "60"},
      std::chrono::seconds(90));
  ASSERT_TRUE(r.started);
  ASSERT_FALSE(r.killed) << r.output;
  ASSERT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 0) << r.output;

  const fs::path match = run / "tbots-default" / "1";
  for (const char* f : {"result.json", "trace.jsonl", "sim.log", "sim.out", "tbot1.log", "tbot5.log",
                        "picture.svg", "replay.html", "match.json"}) {
    EXPECT_TRUE(fs::exists(match / f)) << f;
  }
  const auto result = tbots::render::parse_json(read(match / "result.json"));
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result->find("final_cycle")->as_number(), 150.0);
  EXPECT_EQ(result->find("robots")->as_array()->size(), 5U);

  const std::string csv = read(run / "summary.csv");
  EXPECT_EQ(
      first_line(csv),
      "maze,matches,errors,success_rate,mean_robots_in,median_all_in_cycle,p90_all_in_cycle,mean_collisions,"
      "mean_score,oracle_cycles,ratio_median_oracle");
  const std::string row = first_line(csv.substr(csv.find('\n') + 1));
  EXPECT_EQ(row.rfind("tbots-default,1,0,", 0), 0U) << row;
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 10);
  EXPECT_EQ(first_line(read(run / "matches.csv")).substr(0, 21), "maze,seed,status,robo");
  const auto summary = tbots::render::parse_json(read(run / "summary.json"));
  ASSERT_TRUE(summary.ok()) << summary.error().message();
  const auto& maze = summary->find("mazes")->as_array()->at(0);
  EXPECT_EQ(*maze.find("maze")->as_string(), "tbots-default");
  ASSERT_TRUE(maze.find("oracle_cycles")->as_number().has_value());
  EXPECT_GT(*maze.find("oracle_cycles")->as_number(), 50.0);
  EXPECT_EQ(*summary->find("matches")->as_array()->at(0).find("status")->as_string(), "ok");
  const std::string md = read(run / "summary.md");
  EXPECT_NE(md.find("[svg](tbots-default/1/picture.svg)"), std::string::npos) << md;
  EXPECT_NE(md.find("[html](tbots-default/1/replay.html)"), std::string::npos);

  // --summarize rebuilds the same per-maze figures from the folder alone.
  fs::rename(run / "summary.csv", dir_ / "first.csv");
  const auto s =
      tbots::testing::run_child({TBOTS_COMPETE_EXE, "--summarize", run.string()}, std::chrono::seconds(30));
  ASSERT_TRUE(s.exited);
  EXPECT_EQ(s.exit_code, 0) << s.output;
  EXPECT_EQ(read(run / "summary.csv"), read(dir_ / "first.csv"));
  EXPECT_EQ(processes_mentioning(dir_.string()), 0);
}

TEST_F(CompeteRun, AMatchOverItsTimeLimitIsKilledAndReported) {
  // Agents that exit at once: the simulator waits for five registrations until the 1 s limit kills it.
  const fs::path run = dir_ / "run";
  const auto r = tbots::testing::run_child(
      {TBOTS_COMPETE_EXE, lab_, grid_, "--seeds", "1", "--out", run.string(), "--sim", TBOTS_SIM_EXE,
       "--tbot", "/bin/false", "--timeout", "1", "--no-render"},
      std::chrono::seconds(30));
  ASSERT_TRUE(r.exited) << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto meta = tbots::render::parse_json(read(run / "tbots-default" / "1" / "match.json"));
  ASSERT_TRUE(meta.ok());
  EXPECT_EQ(*meta->find("status")->as_string(), "timeout");
  EXPECT_NE(read(run / "summary.csv").find("\ntbots-default,1,1,0.000,"), std::string::npos);
  EXPECT_EQ(processes_mentioning(dir_.string()), 0);
}

}  // namespace
