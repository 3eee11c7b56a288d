// Graceful degradation: with every team message lost (Parameters MessageLoss = 1) no robot hears anything,
// and each must still search, find the area on its own (beacon, ground sensor) and enter it, without ever
// lighting VisitingLed outside target 0. The maze is CiberRato 2014 m1 from ../shared/labs.
#include <gtest/gtest.h>

#include <filesystem>

#include "tbots/agent/team_brain.hpp"
#include "tbots/match/in_process_match.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim_server/translate.hpp"
#include "team_match.hpp"

namespace tbots {
namespace {

TEST(DeafTeam, RobotsThatHearNothingStillSearchAndEnter) {
  if (!std::filesystem::exists(scenario::shared_lab("CiberRato2014/Ciber2014-m1-lab.xml"))) {
    GTEST_SKIP() << "shared lab CiberRato2014/Ciber2014-m1-lab.xml not found under " << TBOTS_SHARED_DIR;
  }
  const auto lab = protocol::load_lab(scenario::shared_lab("CiberRato2014/Ciber2014-m1-lab.xml"));
  const auto grid = protocol::load_grid(scenario::shared_lab("CiberRato2014/Ciber2014-m1-grd.xml"));
  ASSERT_TRUE(lab.ok() && grid.ok());
  SimParameters parameters;
  parameters.message_loss = 1.0;
  int robots_in = 0;
  int matches_with_entries = 0;
  constexpr int Seeds = 4;
  for (std::uint64_t seed = 1; seed <= Seeds; ++seed) {
    match::InProcessOptions options;
    options.seed = seed;
    std::vector<agent::TeamBrain*> team;
    const auto outcome = match::run_in_process_match(*lab, *grid, parameters,
                                                     scenario::team_of(agent::AgentConfig{}, &team), options);
    for (const auto* brain : team) {
      EXPECT_EQ(brain->team().stats().accepted, 0) << "seed " << seed << ": a message got through";
    }
    int in = 0;
    for (const auto& robot : outcome.result.robots) in += robot.entered_target_cycle ? 1 : 0;
    for (const auto& status : outcome.final_status) {
      if (status.state == sim::RobotState::Finished || status.state == sim::RobotState::Waiting) {
        EXPECT_TRUE(sim_server::inside_target(*lab, 0, status.pose.position))
            << "seed " << seed << ": robot " << status.slot << " is " << sim::to_string(status.state)
            << " outside target 0";
      }
    }
    robots_in += in;
    matches_with_entries += in > 0 ? 1 : 0;
  }
  RecordProperty("robots_in", robots_in);
  EXPECT_EQ(matches_with_entries, Seeds) << "in some match no robot found the area alone";
  EXPECT_GE(robots_in, 2 * Seeds) << "robots in, out of " << 5 * Seeds;
}

}  // namespace
}  // namespace tbots
