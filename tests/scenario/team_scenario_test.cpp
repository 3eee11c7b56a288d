// Five TeamBrains in the in-process simulator (V22 rules and noise) on the project's default maze.
// What is asserted is what the team reliably does today: deterministic runs, nobody lights VisitingLed
// outside target 0 (which would block the team for good), and robots reach the area. "All five in within
// 1800 cycles" is measured by tbots-trial and reported in the issue notes; it is not yet reliable.
#include <gtest/gtest.h>

#include "tbots/agent/team_brain.hpp"
#include "tbots/match/in_process_match.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim_server/translate.hpp"
#include "team_match.hpp"

namespace tbots {
namespace {

match::InProcessOutcome run(std::uint64_t seed) {
  const auto lab = protocol::load_lab(scenario::project_lab("tbots-default-lab.xml"));
  const auto grid = protocol::load_grid(scenario::project_lab("tbots-default-grid.xml"));
  EXPECT_TRUE(lab.ok() && grid.ok());
  match::InProcessOptions options;
  options.seed = seed;
  return match::run_in_process_match(*lab, *grid, SimParameters{}, scenario::team_of(agent::AgentConfig{}),
                                     options);
}

TEST(TeamScenario, SameSeedSameMatch) {
  const auto a = run(11);
  const auto b = run(11);
  EXPECT_EQ(a.trace_hash, b.trace_hash);
  EXPECT_EQ(a.result.final_cycle, b.result.final_cycle);
  EXPECT_NE(a.trace_hash, run(12).trace_hash);
}

/// Passes start() and step() on; between_cycles() does nothing.
class NoBetweenCycles final : public agent::Brain {
 public:
  explicit NoBetweenCycles(std::unique_ptr<agent::Brain> inner) : inner_(std::move(inner)) {}
  void start(const SimParameters& p) override { inner_->start(p); }
  protocol::Actions step(const protocol::Measures& m) override { return inner_->step(m); }
  void between_cycles() override {}
  [[nodiscard]] agent::IrMountingDeg ir_mounting_deg() const override { return inner_->ir_mounting_deg(); }

 private:
  std::unique_ptr<agent::Brain> inner_;
};

TEST(TeamScenario, DeferredPlansGiveTheSameMatchWhetherOrNotBetweenCyclesIsCalled) {
  const auto lab = protocol::load_lab(scenario::project_lab("tbots-default-lab.xml"));
  const auto grid = protocol::load_grid(scenario::project_lab("tbots-default-grid.xml"));
  ASSERT_TRUE(lab.ok() && grid.ok());
  const auto run_with = [&](bool defer, bool call_between) {
    match::InProcessOptions options;
    options.seed = 5;
    options.max_cycles = 500;
    return match::run_in_process_match(
        *lab, *grid, SimParameters{},
        [&](int slot) -> std::unique_ptr<agent::Brain> {
          agent::AgentConfig c;
          c.own_slot = slot;
          c.planner.defer_plans = defer;
          auto brain = agent::make_team_brain(c);
          if (call_between) return brain;
          return std::make_unique<NoBetweenCycles>(std::move(brain));
        },
        options);
  };
  const auto called = run_with(true, true);
  EXPECT_EQ(called.trace_hash, run_with(true, false).trace_hash);
  // Deferring is a change of behaviour (plans come a cycle later), so the match is another one.
  EXPECT_NE(called.trace_hash, run_with(false, true).trace_hash);
}

TEST(TeamScenario, NobodyFinishesOutsideTheTargetAndRobotsGetIn) {
  const auto lab = protocol::load_lab(scenario::project_lab("tbots-default-lab.xml"));
  ASSERT_TRUE(lab.ok());
  int robots_in = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto outcome = run(seed);
    EXPECT_EQ(outcome.dropped_says, 0U) << "every team message must be a valid Say";
    for (const auto& status : outcome.final_status) {
      if (status.state == sim::RobotState::Finished || status.state == sim::RobotState::Waiting) {
        EXPECT_TRUE(sim_server::inside_target(*lab, 0, status.pose.position))
            << "seed " << seed << " robot " << status.slot << " is " << sim::to_string(status.state)
            << " outside target 0";
      }
    }
    for (const auto& robot : outcome.result.robots) robots_in += robot.entered_target_cycle ? 1 : 0;
  }
  EXPECT_GE(robots_in, 3) << "over three seeds, at least three robot arrivals in target 0";
}

}  // namespace
}  // namespace tbots
