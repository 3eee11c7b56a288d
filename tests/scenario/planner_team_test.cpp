// The team with the opt-in global planner ('planner = on': A* on each robot's occupancy grid gives the
// sub-goals of GoTo) on CiberRTSS 2008 Leg1 from ../shared/labs, the maze where it helps most (measured with
// tbots-trial, 20 seeds: 17/20 all in, median last arrival 987, 5.1 collisions per match, against 17/20,
// 1328 and 21.9 with the Tangent Bug alone). Checked here: nobody ends Finished or Waiting outside target 0,
// and most matches of ten seeds get all five in.
#include <gtest/gtest.h>

#include <filesystem>

#include "tbots/agent/team_brain.hpp"
#include "tbots/match/in_process_match.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim_server/translate.hpp"
#include "team_match.hpp"

namespace tbots {
namespace {

TEST(PlannerTeam, GetsInOnLeg1AndNobodyFinishesOutside) {
  if (!std::filesystem::exists(scenario::shared_lab("CiberRTSS2008/CiberRTSS08_Leg1Lab.xml"))) {
    GTEST_SKIP() << "shared lab CiberRTSS2008/CiberRTSS08_Leg1Lab.xml not found under " << TBOTS_SHARED_DIR;
  }
  const auto lab = protocol::load_lab(scenario::shared_lab("CiberRTSS2008/CiberRTSS08_Leg1Lab.xml"));
  const auto grid = protocol::load_grid(scenario::shared_lab("CiberRTSS2008/CiberRTSS08_Leg1Grid.xml"));
  ASSERT_TRUE(lab.ok() && grid.ok());
  agent::AgentConfig config;
  config.use_planner = true;
  constexpr int Seeds = 10;
  int all_in = 0;
  for (std::uint64_t seed = 1; seed <= Seeds; ++seed) {
    match::InProcessOptions options;
    options.seed = seed;
    const auto outcome =
        match::run_in_process_match(*lab, *grid, SimParameters{}, scenario::team_of(config), options);
    all_in += outcome.result.all_in_cycle ? 1 : 0;
    for (const auto& status : outcome.final_status) {
      if (status.state == sim::RobotState::Finished || status.state == sim::RobotState::Waiting) {
        EXPECT_TRUE(sim_server::inside_target(*lab, 0, status.pose.position))
            << "seed " << seed << " robot " << status.slot << " is " << sim::to_string(status.state)
            << " outside target 0";
      }
    }
  }
  RecordProperty("all_in", all_in);
  // Measured 9/10 for seeds 1-10 (deterministic per seed); the margin is for changes elsewhere in the team.
  EXPECT_GE(all_in, 7) << "all five in for only " << all_in << " of " << Seeds << " seeds";
}

}  // namespace
}  // namespace tbots
