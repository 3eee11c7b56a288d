// A robot removed by a viewer at the start (its body stays where it is, it says nothing): the four others
// must not wait for it forever. Once they are all inside and it has been silent for absent_teammate_cycles,
// they finish inside the area, so the run ends before SimTime (all non-removed robots Finished).
// The maze is CiberRato 2014 m1 from ../shared/labs, where the team gets in quickly.
#include <filesystem>

#include <gtest/gtest.h>

#include "tbots/agent/team_brain.hpp"
#include "tbots/match/in_process_match.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim_server/translate.hpp"

namespace tbots {
namespace {

const std::string LabDir = std::string(TBOTS_SHARED_DIR) + "/labs/CiberRato2014";

TEST(RemovedTeammate, TheOthersFinishInsideInsteadOfWaitingUntilSimTime) {
  if (!std::filesystem::exists(LabDir + "/Ciber2014-m1-lab.xml")) {
    GTEST_SKIP() << "shared lab CiberRato2014/Ciber2014-m1-lab.xml not found under " << TBOTS_SHARED_DIR;
  }
  const auto lab = protocol::load_lab(LabDir + "/Ciber2014-m1-lab.xml");
  const auto grid = protocol::load_grid(LabDir + "/Ciber2014-m1-grd.xml");
  ASSERT_TRUE(lab.ok() && grid.ok());
  const SimParameters parameters;
  int ended_early = 0;
  constexpr int Seeds = 6;
  for (std::uint64_t seed = 1; seed <= Seeds; ++seed) {
    match::InProcessOptions options;
    options.seed = seed;
    options.removals = {{5, 10}};
    const auto outcome = match::run_in_process_match(
        *lab, *grid, parameters,
        [](int slot) {
          agent::AgentConfig c;
          c.own_slot = slot;
          return agent::make_team_brain(c);
        },
        options);
    EXPECT_EQ(outcome.final_status[4].state, sim::RobotState::Removed);
    EXPECT_FALSE(outcome.result.all_in_cycle) << "V22: a robot removed outside blocks the team condition";
    for (int slot = 1; slot <= 4; ++slot) {
      const auto& status = outcome.final_status[static_cast<std::size_t>(slot - 1)];
      if (status.state == sim::RobotState::Finished) {
        EXPECT_TRUE(sim_server::inside_target(*lab, 0, status.pose.position))
            << "seed " << seed << ": robot " << slot << " finished outside target 0";
      }
    }
    if (outcome.result.end_reason == "all_finished") {
      ++ended_early;
      EXPECT_LT(outcome.result.final_cycle, parameters.sim_time);
      // Nobody gives up on it before it has been silent for absent_teammate_cycles.
      EXPECT_GT(outcome.result.final_cycle, behaviour::BehaviourConfig{}.absent_teammate_cycles);
    }
  }
  RecordProperty("ended_early", ended_early);
  EXPECT_GE(ended_early, Seeds - 1) << "the four robots kept waiting for the removed one";
}

}  // namespace
}  // namespace tbots
