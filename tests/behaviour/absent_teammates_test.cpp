#include "tbots/behaviour/absent_teammates.hpp"

#include <gtest/gtest.h>

#include "tbots/team/team_message.hpp"

namespace tbots::behaviour {
namespace {

// Robot 1 of a team of 3; teammates speak through hear() with their own on-ground flag.
team::TeamKnowledge robot_one() {
  team::TeamConfig c;
  c.own_slot = 1;
  c.team_size = 3;
  return team::TeamKnowledge(c);
}

void hear(team::TeamKnowledge& k, int from, bool on_ground, Tick now) {
  team::TeamMessage m;
  m.sender_slot = from;
  m.sequence = static_cast<int>(now - 1);
  m.on_ground = on_ground;
  ASSERT_TRUE(k.hear(from, m, now).ok());
}

void observe_inside(team::TeamKnowledge& k, Tick now) {
  team::SelfObservation self;
  self.on_ground = true;
  k.observe(self, now);
}

TEST(AbsentTeammates, ANeverHeardTeammateIsGoneOnlyAfterTheDelayAndWithEveryoneElseIn) {
  auto k = robot_one();
  for (Tick t = 1; t <= 700; ++t) {
    hear(k, 2, true, t);
    observe_inside(k, t);
    EXPECT_EQ(teammate_gone_while_others_in(k, t, 600), t > 600) << "cycle " << t;
  }
  EXPECT_FALSE(teammate_gone_while_others_in(k, 700, 0)) << "0 = wait forever";
}

TEST(AbsentTeammates, NotWhileAnotherRobotIsStillOutside) {
  auto k = robot_one();
  for (Tick t = 1; t <= 700; ++t) {
    if (t < 50) hear(k, 2, false, t);  // slot 2 outside, then silent too
    observe_inside(k, t);
  }
  EXPECT_TRUE(teammate_gone_while_others_in(k, 700, 600)) << "both silent for > 600 cycles";
  auto fresh = robot_one();
  for (Tick t = 1; t <= 700; ++t) {
    hear(fresh, 2, false, t);  // slot 2 outside but talking: it is on its way
    observe_inside(fresh, t);
  }
  EXPECT_FALSE(teammate_gone_while_others_in(fresh, 700, 600));
}

TEST(AbsentTeammates, RecentNewsKeepsTheTeamWaiting) {
  auto k = robot_one();
  for (Tick t = 1; t <= 1000; ++t) {
    hear(k, 2, true, t);
    if (t == 500) hear(k, 3, false, t);  // slot 3 was heard at cycle 500
    observe_inside(k, t);
  }
  EXPECT_FALSE(teammate_gone_while_others_in(k, 1000, 600));
  EXPECT_TRUE(teammate_gone_while_others_in(k, 1000, 400));
}

}  // namespace
}  // namespace tbots::behaviour
