// A robot removed by a viewer at the start (its body stays where it is, it says nothing): the four others
// must not wait for it forever. Once they are all inside and it has been silent for absent_teammate_cycles,
// they finish inside the area, so the run ends before SimTime (all non-removed robots Finished). Checked in
// every match where the four got in early enough for the rule to act before SimTime.
// The maze is CiberRato 2014 m1 from ../shared/labs, where the team gets in quickly.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "tbots/agent/team_brain.hpp"
#include "tbots/match/in_process_match.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "team_match.hpp"

namespace tbots {
namespace {

TEST(RemovedTeammate, TheOthersFinishInsideInsteadOfWaitingUntilSimTime) {
  if (!std::filesystem::exists(scenario::shared_lab("CiberRato2014/Ciber2014-m1-lab.xml"))) {
    GTEST_SKIP() << "shared lab CiberRato2014/Ciber2014-m1-lab.xml not found under " << TBOTS_SHARED_DIR;
  }
  const auto lab = protocol::load_lab(scenario::shared_lab("CiberRato2014/Ciber2014-m1-lab.xml"));
  const auto grid = protocol::load_grid(scenario::shared_lab("CiberRato2014/Ciber2014-m1-grd.xml"));
  ASSERT_TRUE(lab.ok() && grid.ok());
  const SimParameters parameters;
  constexpr int absent_after = 300;  // shorter than the default 600, so that more matches test the rule
  constexpr Tick Margin = 250;  // cycles to settle well inside (VisitingLed, near the estimated centre)
  int qualifying = 0;
  constexpr int Seeds = 8;
  agent::AgentConfig config;
  config.behaviour.absent_teammate_cycles = absent_after;
  for (std::uint64_t seed = 1; seed <= Seeds; ++seed) {
    match::InProcessOptions options;
    options.seed = seed;
    options.removals = {{5, 10}};
    const auto outcome =
        match::run_in_process_match(*lab, *grid, parameters, scenario::team_of(config), options);
    EXPECT_EQ(outcome.final_status[4].state, sim::RobotState::Removed);
    EXPECT_FALSE(outcome.result.all_in_cycle) << "V22: a robot removed outside blocks the team condition";
    std::optional<Tick> last_entry = 0;
    for (int slot = 1; slot <= 4; ++slot) {
      const auto& status = outcome.final_status[static_cast<std::size_t>(slot - 1)];
      if (status.state == sim::RobotState::Finished) {
        // The centre is on the area (the ground sensor's test). The body may overlap the edge by the error of
        // the centre estimate: see absent_teammates.hpp.
        const Target& area = lab->targets[0];
        EXPECT_LE(distance(status.pose.position, area.position), area.radius)
            << "seed " << seed << ": robot " << slot << " finished outside target 0, at (" << status.pose.position.x
            << ", " << status.pose.position.y << ")";
      }
      const auto entered = outcome.result.robots[static_cast<std::size_t>(slot - 1)].entered_target_cycle;
      last_entry = entered && last_entry ? std::optional<Tick>(std::max(*last_entry, *entered)) : std::nullopt;
    }
    if (outcome.result.end_reason == "all_finished") {
      // Nobody gives up on it before it has been silent for absent_teammate_cycles.
      EXPECT_GT(outcome.result.final_cycle, absent_after) << "seed " << seed;
    }
    // The property: once the four are in, the run ends about absent_teammate_cycles later, not at SimTime.
    if (last_entry && *last_entry + absent_after + Margin < parameters.sim_time) {
      ++qualifying;
      EXPECT_EQ(outcome.result.end_reason, "all_finished")
          << "seed " << seed << ": the four were in at cycle " << *last_entry << " and kept waiting";
      EXPECT_LE(outcome.result.final_cycle, *last_entry + absent_after + Margin) << "seed " << seed;
    }
  }
  RecordProperty("qualifying_seeds", qualifying);
  EXPECT_GE(qualifying, 3) << "too few matches where the four got in early enough to test the rule";
}

}  // namespace
}  // namespace tbots
