// Registration, simulator states, buttons and the cooperative / competitive rules (PROTOCOL.md 1.3, 4, 9).
#include <gtest/gtest.h>

#include <set>

#include "sim/sim_fixtures.hpp"

namespace tbots::sim {
namespace {

using namespace testing;

// Target 0 (beacon area) at (20, 7), target 1 (home) at (5, 7), both radius 2.
Lab coop_lab() {
  Lab lab = empty_lab();
  lab.beacons.push_back(Beacon{{20, 7}, 2.0});
  lab.targets.push_back(Target{{20, 7}, 2.0});
  lab.targets.push_back(Target{{5, 7}, 2.0});
  return lab;
}

RobotCommand leds(std::optional<bool> visiting, std::optional<bool> end = std::nullopt) {
  RobotCommand c;
  c.visiting_led = visiting;
  c.end_led = end;
  return c;
}

TEST(Registration, RefusalRules) {
  World w(empty_lab(), grid_of({{{3, 3}, 0}, {{5, 5}, 0}}), exact_parameters(), 1);
  EXPECT_EQ(w.state(), SimState::Ready);
  EXPECT_EQ(*w.register_robot("a", 2), 2);
  EXPECT_FALSE(w.register_robot("b", 2).ok());  // taken
  EXPECT_FALSE(w.register_robot("c", 3).ok());  // beyond the grid
  EXPECT_EQ(*w.register_robot("d", 0), 1);      // first free
  EXPECT_FALSE(w.register_robot("e", 0).ok());  // none free
  EXPECT_EQ(w.state(), SimState::Ready);        // changes at the end of the next step
  EXPECT_EQ(w.next_state(), SimState::Stopped);
  w.step();
  EXPECT_EQ(w.state(), SimState::Stopped);
  EXPECT_EQ(w.status(1).name, "d");
  World no_grid(empty_lab(), Grid{}, exact_parameters(), 1);
  EXPECT_FALSE(no_grid.register_robot("x", 0).ok());
}

TEST(Registration, ClosedWhileRunning) {
  WorldOptions o;
  o.registrations_open = false;
  World w(empty_lab(), grid_of({{{3, 3}, 0}, {{5, 5}, 0}}), exact_parameters(), 1, o);
  register_and_start(w, 1);
  EXPECT_FALSE(w.register_robot("late", 2).ok());
}

TEST(SimStates, ButtonsTimeFreezeAndFinish) {
  SimParameters p = exact_parameters();
  p.sim_time = 5;
  World w(empty_lab(), grid_of({{{3, 7}, 0}}), p, 1);
  register_all(w, 1);
  w.step();
  EXPECT_EQ(w.frame(1)->buttons, (Buttons{false, true}));
  EXPECT_EQ(w.status(1).state, RobotState::Stopped);
  w.start();
  w.step();  // the cycle in which Start is read: old time, Start On
  EXPECT_EQ(w.frame(1)->time, 0);
  EXPECT_EQ(w.frame(1)->buttons, (Buttons{true, false}));
  EXPECT_EQ(w.state(), SimState::Running);
  EXPECT_EQ(w.status(1).state, RobotState::Running);
  w.set_command(1, drive(0.1, 0.1));
  for (int t = 1; t <= 5; ++t) {
    w.step();
    EXPECT_EQ(w.frame(1)->time, t);
    EXPECT_EQ(w.frame(1)->buttons, (Buttons{true, false}));
  }
  EXPECT_EQ(w.state(), SimState::Finished);
  const double x = w.status(1).pose.position.x;
  w.step();
  EXPECT_EQ(w.frame(1)->time, 5);
  EXPECT_EQ(w.frame(1)->buttons, (Buttons{false, false}));
  EXPECT_DOUBLE_EQ(w.status(1).pose.position.x, x);  // no motion after the end
  w.start();                                         // ignored once finished
  w.step();
  EXPECT_EQ(w.state(), SimState::Finished);
}

TEST(SimStates, StopRemembersRobotState) {
  World w(coop_lab(), grid_of({{{19.5, 7}, 0}, {{10, 7}, 0}}), exact_parameters(), 1);
  register_and_start(w, 2);
  w.set_command(1, leds(true));
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Waiting);
  w.stop();
  w.step();
  EXPECT_EQ(w.state(), SimState::Stopped);
  EXPECT_EQ(w.status(1).state, RobotState::Stopped);
  EXPECT_EQ(w.status(2).state, RobotState::Stopped);
  const Tick t = w.time();
  w.step();
  EXPECT_EQ(w.time(), t);  // time does not advance while stopped
  w.start();
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Waiting);
  EXPECT_EQ(w.status(2).state, RobotState::Running);
}

TEST(Cooperative, WaitingThenAllInsideGoReturningWithSimulatorLed) {
  World w(coop_lab(), grid_of({{{19.5, 7}, 0}, {{10, 7}, 0}}), exact_parameters(), 1);
  register_and_start(w, 2);
  EXPECT_EQ(w.status(1).score.score, 0);  // nothing scored before the first running step
  w.set_command(1, leds(true));
  w.step();
  EXPECT_TRUE(w.frame(1)->leds.visiting);  // LED echoed in the same cycle
  EXPECT_EQ(w.status(1).state, RobotState::Waiting);
  EXPECT_EQ(w.status(1).score.score, 100);  // initial 100*(2-1)+100 = 200, minus TargetReward
  EXPECT_EQ(w.status(1).score.visited_mask, "10");
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Waiting);  // robot 2 still outside
  EXPECT_EQ(w.status(2).state, RobotState::Running);

  w.teleport(2, Pose{{20.5, 7.5}, 0});
  w.set_command(2, leds(true));
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Returning);
  EXPECT_EQ(w.status(2).state, RobotState::Returning);
  EXPECT_FALSE(w.frame(1)->leds.returning);  // switched on after the Measures were built
  int changes = 0;
  for (const Event& e : w.events())
    changes += (e.kind == EventKind::StateChanged && e.to == RobotState::Returning);
  EXPECT_EQ(changes, 2);
  w.step();
  EXPECT_TRUE(w.frame(1)->leds.returning);
  EXPECT_TRUE(w.frame(2)->leds.returning);

  // Robot 2 ends at home: HomeReward; robot 1 ends outside home: no reward.
  w.teleport(2, Pose{{5, 7}, 0});
  w.set_command(2, leds(std::nullopt, true));
  w.set_command(1, leds(std::nullopt, true));
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Finished);
  EXPECT_EQ(w.status(2).state, RobotState::Finished);
  EXPECT_EQ(w.status(2).score.score, 0);
  EXPECT_EQ(w.status(2).score.visited_mask, "11");
  EXPECT_EQ(w.status(1).score.score, 100);
}

TEST(Cooperative, VisitingOutsideTargetFinishesAndBlocksTheTeam) {
  World w(coop_lab(), grid_of({{{19.5, 7}, 0}, {{10, 7}, 0}}), exact_parameters(), 1);
  register_and_start(w, 2);
  w.set_command(1, leds(true));
  w.set_command(2, leds(true));  // outside target 0
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Waiting);
  EXPECT_EQ(w.status(2).state, RobotState::Finished);
  // Robot 2 stays outside (Finished robots do not move): the team condition can never hold.
  for (int i = 0; i < 20; ++i) w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Waiting);
  EXPECT_FALSE(w.frame(1)->leds.returning);
}

TEST(Cooperative, WaitingRobotMustStayInside) {
  World w(coop_lab(), grid_of({{{19.5, 7}, 0}, {{10, 7}, 0}}), exact_parameters(), 1);
  register_and_start(w, 2);
  w.set_command(1, leds(true));
  w.step();
  w.teleport(1, Pose{{23, 7}, 0});  // left the area while waiting
  w.teleport(2, Pose{{20.5, 7.5}, 0});
  w.set_command(2, leds(true));
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Waiting);
  EXPECT_EQ(w.status(2).state, RobotState::Waiting);
  w.teleport(1, Pose{{19.5, 7}, 0});  // back inside: the team condition holds now
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Returning);
  EXPECT_EQ(w.status(2).state, RobotState::Returning);
}

TEST(Cooperative, IntendedRuleHomeAreaDoesNotCount) {
  // Robot 2 sits inside the home target (1), not target 0: with the official defect it would count.
  World w(coop_lab(), grid_of({{{19.5, 7}, 0}, {{5, 7}, 0}}), exact_parameters(), 1);
  register_and_start(w, 2);
  w.set_command(1, leds(true));
  w.step();
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Waiting);
}

TEST(Cooperative, EndLedFinishes) {
  World w(coop_lab(), grid_of({{{10, 7}, 0}}), exact_parameters(), 1);
  register_and_start(w, 1);
  w.set_command(1, leds(std::nullopt, true));
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Finished);
  EXPECT_TRUE(w.frame(1)->leds.end);
}

TEST(Cooperative, SingleRobotGoesStraightToReturning) {
  World w(coop_lab(), grid_of({{{19.5, 7}, 0}}), exact_parameters(), 1);
  register_and_start(w, 1);
  w.set_command(1, leds(true));
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Returning);
}

TEST(Cooperative, LateVisitRewardDecays) {
  SimParameters p = exact_parameters();
  p.sim_time = 20;
  p.key_time = 10;
  World w(coop_lab(), grid_of({{{19.5, 7}, 0}}), p, 1);
  register_and_start(w, 1);
  for (int i = 0; i < 15; ++i) w.step();
  w.set_command(1, leds(true));
  w.step();  // t = 16: reward 50 + 50 * (20 - 16) / (20 - 10) = 50 + 20
  EXPECT_EQ(w.time(), 16);
  EXPECT_EQ(w.status(1).score.score, 200 - 70);
}

TEST(Cooperative, PreparedScoringScoresTheSame) {
  // A wall between home (5, 7) and the beacon: the return term uses the path around it (~16.5 units, so it
  // grows from cycle ~110 of the return on). prepare_scoring computes it before the run: same scores.
  Lab lab = coop_lab();
  lab.walls.push_back(rect(12, 2, 13, 12));
  SimParameters p = exact_parameters();
  p.sim_time = 400;
  World lazy(lab, grid_of({{{5, 7}, 0}}), p, 1);
  World prepared(lab, grid_of({{{5, 7}, 0}}), p, 1);
  prepared.prepare_scoring();
  std::set<long> scores;
  for (World* w : {&lazy, &prepared}) {
    register_and_start(*w, 1);
    w->teleport(1, Pose{{19.5, 7}, 0.0});
    w->step();
    w->set_command(1, leds(true));
  }
  for (int i = 0; i < 300; ++i) {
    lazy.step();
    prepared.step();
    ASSERT_EQ(lazy.status(1).state, RobotState::Returning);
    EXPECT_EQ(lazy.status(1).score, prepared.status(1).score) << "cycle " << lazy.time();
    scores.insert(lazy.status(1).score.score);
  }
  EXPECT_GE(scores.size(), 2U);  // the return term did grow
}

TEST(Remove, RemovedRobotGetsNoFrame) {
  World w(empty_lab(), grid_of({{{3, 3}, 0}, {{5, 5}, 0}}), exact_parameters(), 1);
  register_and_start(w, 2);
  w.remove(2);
  w.step();
  EXPECT_NE(w.frame(2), nullptr);  // removed at the end of that cycle
  EXPECT_EQ(w.status(2).state, RobotState::Removed);
  w.step();
  EXPECT_EQ(w.frame(2), nullptr);
  EXPECT_NE(w.frame(1), nullptr);
}

TEST(Competitive, VisitThenReturnOnTarget) {
  SimParameters p = exact_parameters();
  p.rules = Rules::Competitive;
  Lab lab = coop_lab();
  lab.targets.pop_back();  // one target
  World w(lab, grid_of({{{19.5, 7}, 0}}), p, 1);
  register_and_start(w, 1);
  w.set_command(1, leds(true));
  w.step();
  EXPECT_EQ(w.status(1).score.visited_mask, "1");
  EXPECT_EQ(w.status(1).state, RobotState::Running);  // no Waiting in competitive rules
  RobotCommand ret;
  ret.returning_led = true;
  ret.visiting_led = false;
  w.set_command(1, ret);
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Returning);
}

TEST(Competitive, ReturningLedWithoutVisitFinishes) {
  SimParameters p = exact_parameters();
  p.rules = Rules::Competitive;
  World w(coop_lab(), grid_of({{{10, 7}, 0}}), p, 1);
  register_and_start(w, 1);
  RobotCommand ret;
  ret.returning_led = true;
  w.set_command(1, ret);
  w.step();
  EXPECT_EQ(w.status(1).state, RobotState::Finished);
}

}  // namespace
}  // namespace tbots::sim
