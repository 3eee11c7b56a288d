#include "tbots/sim_server/match_result.hpp"

#include <gtest/gtest.h>

namespace tbots::sim_server {
namespace {

Lab target_lab() {
  Lab lab;
  lab.name = "t \"lab\"";
  lab.targets = {Target{Vec2{10, 10}, 2.0}, Target{Vec2{2, 2}, 2.0}};
  return lab;
}

sim::RobotStatus robot(int slot, double x, double y, sim::RobotState state = sim::RobotState::Running) {
  sim::RobotStatus s;
  s.slot = slot;
  s.name = std::string(1, 'r');
  s.name += std::to_string(slot);
  s.pose.position = Vec2{x, y};
  s.state = state;
  return s;
}

TEST(MatchTracker, AllInIsTheFirstCycleWithEveryoneInsideAtOnce) {
  MatchTracker t(target_lab());
  t.observe(1, {robot(1, 10, 10), robot(2, 5, 5)});    // only robot 1 in
  t.observe(2, {robot(1, 15, 10), robot(2, 10, 11)});  // robot 1 left, robot 2 in
  EXPECT_FALSE(t.all_in_cycle());
  t.observe(3, {robot(1, 11.5, 10), robot(2, 10, 8.5)});  // both exactly on the limit R - 0.5
  EXPECT_EQ(t.all_in_cycle(), 3);
  t.observe(4, {robot(1, 10, 10), robot(2, 10, 10)});
  EXPECT_EQ(t.all_in_cycle(), 3);  // the first one stays
  EXPECT_EQ(t.entered_target_cycle(1), 1);
  EXPECT_EQ(t.entered_target_cycle(2), 2);
  EXPECT_FALSE(t.entered_target_cycle(3));
}

TEST(MatchTracker, OtherTargetsDoNotCount) {
  MatchTracker t(target_lab());
  t.observe(1, {robot(1, 10, 10), robot(2, 2, 2)});  // robot 2 in the home area (target 1), not target 0
  EXPECT_FALSE(t.all_in_cycle());
  EXPECT_FALSE(t.entered_target_cycle(2));
}

TEST(MatchTracker, ALateRobotMustAlsoBeInside) {
  MatchTracker t(target_lab());
  t.observe(1, {robot(1, 10, 10)});
  EXPECT_EQ(t.all_in_cycle(), 1);  // at cycle 1 the only registered robot was inside
  MatchTracker u(target_lab());
  u.observe(1, {robot(1, 10, 10), robot(2, 0, 0)});
  EXPECT_FALSE(u.all_in_cycle());
}

TEST(MatchTracker, NoRobotsIsNeverAllIn) {
  MatchTracker t(target_lab());
  t.observe(1, {});
  EXPECT_FALSE(t.all_in_cycle());
}

TEST(MatchTracker, FinishedCycleIsTheFirstObservedFinish) {
  MatchTracker t(target_lab());
  t.observe(5, {robot(1, 0, 0, sim::RobotState::Running)});
  t.observe(6, {robot(1, 0, 0, sim::RobotState::Finished)});
  t.observe(7, {robot(1, 0, 0, sim::RobotState::Finished)});
  EXPECT_EQ(t.finished_cycle(1), 6);
}

TEST(MatchResultJson, HasTheDocumentedKeys) {
  MatchTracker t(target_lab());
  t.observe(3, {robot(1, 10, 10), robot(2, 10, 10.5)});
  sim::RobotStatus r1 = robot(1, 10, 10, sim::RobotState::Finished);
  r1.score.collisions = 2;
  r1.score.score = 104;
  t.observe(4, {r1, robot(2, 10, 10.5)});
  MatchResult m = t.result({r1, robot(2, 10, 10.5)}, 1800);
  m.seed = 7;
  m.end_reason = "sim_time";
  m.rules = "cooperative";
  m.sim_state = "Finished";
  m.counters.cycles = 1810;
  EXPECT_EQ(to_json(m),
            "{\"lab\":\"t \\\"lab\\\"\",\"seed\":7,\"final_cycle\":1800,"
            "\"team\":{\"all_in_target\":true,\"all_in_cycle\":3},"
            "\"robots\":[{\"slot\":1,\"name\":\"r1\",\"state\":\"Finished\",\"entered_target_cycle\":3,"
            "\"finished_cycle\":4,\"collisions\":2,\"score\":104},"
            "{\"slot\":2,\"name\":\"r2\",\"state\":\"Running\",\"entered_target_cycle\":3,\"finished_cycle\":null,"
            "\"collisions\":0,\"score\":0}],"
            "\"end_reason\":\"sim_time\",\"rules\":\"cooperative\",\"sim_state\":\"Finished\","
            "\"server\":{\"cycles\":1810,\"malformed_actions\":0,\"foreign_datagrams\":0,\"dropped_says\":0,"
            "\"bad_registrations\":0,\"refused_registrations\":0,\"sync_timeouts\":0,\"dropped_measures\":0,"
            "\"duplicated_measures\":0,\"dropped_actions\":0,\"delayed_actions\":0,\"duplicated_actions\":0}}\n");
}

TEST(MatchResultJson, NeverAllInIsFalseAndNull) {
  MatchTracker t(target_lab());
  t.observe(1, {robot(1, 0, 0)});
  const std::string json = to_json(t.result({robot(1, 0, 0)}, 1));
  EXPECT_NE(json.find("\"team\":{\"all_in_target\":false,\"all_in_cycle\":null}"), std::string::npos) << json;
  EXPECT_NE(json.find("\"entered_target_cycle\":null"), std::string::npos);
}

}  // namespace
}  // namespace tbots::sim_server
