#include "tbots/behaviour/transitions.hpp"

#include <gtest/gtest.h>

namespace tbots::behaviour {
namespace {

TEST(Transitions, QuestStaysWithoutNews) {
  const Transition t = next_mode(Mode::Quest, {});
  EXPECT_EQ(t.next, Mode::Quest);
  EXPECT_TRUE(t.reason.empty());
}

TEST(Transitions, QuestToBeaconFoundOnASighting) {
  TransitionFacts f;
  f.beacon_known = true;
  const Transition t = next_mode(Mode::Quest, f);
  EXPECT_EQ(t.next, Mode::BeaconFound);
  EXPECT_FALSE(t.reason.empty());
}

TEST(Transitions, KnownGroundBeatsBeacon) {
  TransitionFacts f;
  f.beacon_known = true;
  f.ground_known = true;
  EXPECT_EQ(next_mode(Mode::Quest, f).next, Mode::GroundFound);
  EXPECT_EQ(next_mode(Mode::BeaconFound, f).next, Mode::GroundFound);
}

TEST(Transitions, OnGroundEntersGroundAccessFromAnyApproachMode) {
  TransitionFacts f;
  f.on_ground = true;
  for (const Mode m : {Mode::Quest, Mode::BeaconFound, Mode::GroundFound}) {
    EXPECT_EQ(next_mode(m, f).next, Mode::GroundAccess) << to_string(m);
  }
}

TEST(Transitions, GroundAccessFinishesWhenATeammateIsGone) {
  TransitionFacts f;
  f.on_ground = true;
  f.in_but_teammate_gone = true;
  const Transition t = next_mode(Mode::GroundAccess, f);
  EXPECT_EQ(t.next, Mode::Done);
  EXPECT_NE(t.reason.find("silent"), std::string::npos);
  // Only from inside: a robot still on its way does not give up on anybody.
  EXPECT_EQ(next_mode(Mode::GroundFound, f).next, Mode::GroundAccess);
  f.on_ground = false;
  EXPECT_EQ(next_mode(Mode::Quest, f).next, Mode::Quest);
}

TEST(Transitions, GroundAccessIsKeptEvenWhenTheGroundIsLost) {
  TransitionFacts f;
  f.on_ground = false;
  f.ground_known = true;
  EXPECT_EQ(next_mode(Mode::GroundAccess, f).next, Mode::GroundAccess);
}

TEST(Transitions, ReturningLedEndsEveryMode) {
  TransitionFacts f;
  f.returning_led = true;
  for (const Mode m : {Mode::Quest, Mode::BeaconFound, Mode::GroundFound, Mode::GroundAccess}) {
    EXPECT_EQ(next_mode(m, f).next, Mode::Done) << to_string(m);
  }
  EXPECT_EQ(next_mode(Mode::Done, {}).next, Mode::Done);
}

TEST(Transitions, BeaconFoundNoPathFallsBackToQuestWithReason) {
  TransitionFacts f;
  f.beacon_known = true;
  f.gave_up = true;
  f.gave_up_reason = "no path: loop";
  const Transition t = next_mode(Mode::BeaconFound, f);
  EXPECT_EQ(t.next, Mode::Quest);
  EXPECT_NE(t.reason.find("no path: loop"), std::string::npos);
}

TEST(Transitions, GroundFoundNoPathFallsBackToBeaconFound) {
  TransitionFacts f;
  f.beacon_known = true;
  f.ground_known = true;
  f.gave_up = true;
  f.gave_up_reason = "no path";
  EXPECT_EQ(next_mode(Mode::GroundFound, f).next, Mode::BeaconFound);
}

TEST(Transitions, CoolingPreventsImmediateReentry) {
  TransitionFacts f;
  f.beacon_known = true;
  f.beacon_found_cooling = true;
  EXPECT_EQ(next_mode(Mode::Quest, f).next, Mode::Quest);
}

}  // namespace
}  // namespace tbots::behaviour
