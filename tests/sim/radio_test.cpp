// Say -> Message (PROTOCOL.md 7) and the radio extensions.
#include <gtest/gtest.h>

#include <string>

#include "sim/sim_fixtures.hpp"

namespace tbots::sim {
namespace {

using namespace testing;

RobotCommand say(std::string text) {
  RobotCommand c;
  c.say = std::move(text);
  return c;
}

// Slot 1 at (5, 7); slot 2 7.99 away; slot 3 exactly 8.0 away.
World radio_world(SimParameters p = exact_parameters(), std::uint64_t seed = 1) {
  World w(empty_lab(28, 20), grid_of({{{5, 7}, 0}, {{12.99, 7}, 0}, {{5, 15}, 0}}), p, seed);
  register_all(w, 3);
  w.step();
  return w;
}

TEST(Radio, RangeStrictlyBelowEightSenderHearsItself) {
  World w = radio_world();
  w.set_command(1, say("hello"));
  w.step();
  ASSERT_EQ(w.frame(1)->messages.size(), 1U);
  EXPECT_EQ(w.frame(1)->messages[0], (HeardMessage{1, "hello"}));
  ASSERT_EQ(w.frame(2)->messages.size(), 1U);  // 7.99
  EXPECT_TRUE(w.frame(3)->messages.empty());   // 8.0
  w.step();                                    // one-cycle life
  EXPECT_TRUE(w.frame(1)->messages.empty());
  EXPECT_TRUE(w.frame(2)->messages.empty());
}

TEST(Radio, HundredCharactersDeliveredHundredAndOneDropped) {
  World w = radio_world();
  w.set_command(1, say(std::string(100, 'a')));
  w.step();
  ASSERT_EQ(w.frame(2)->messages.size(), 1U);
  EXPECT_EQ(w.frame(2)->messages[0].text.size(), 100U);
  w.set_command(1, say(std::string(101, 'b')));
  w.step();
  EXPECT_TRUE(w.frame(1)->messages.empty());
  EXPECT_TRUE(w.frame(2)->messages.empty());
}

TEST(Radio, OrderedBySlotLastValidSayWins) {
  World w = radio_world();
  w.set_command(2, say("from two"));
  w.set_command(1, say("first"));
  w.set_command(1, say("second"));
  w.set_command(1, say(std::string(150, 'x')));  // ignored: "second" stays
  w.step();
  ASSERT_EQ(w.frame(1)->messages.size(), 2U);
  EXPECT_EQ(w.frame(1)->messages[0], (HeardMessage{1, "second"}));
  EXPECT_EQ(w.frame(1)->messages[1], (HeardMessage{2, "from two"}));
  // Robot 3 is 8.0 from robot 1 and sqrt(7.99^2 + 8^2) from robot 2: hears nobody.
  EXPECT_TRUE(w.frame(3)->messages.empty());
}

TEST(Radio, LatencyExtensionDelaysDelivery) {
  SimParameters p = exact_parameters();
  p.message_latency = 2;
  World w = radio_world(p);
  w.set_command(1, say("late"));
  w.step();
  EXPECT_TRUE(w.frame(2)->messages.empty());
  w.step();
  EXPECT_TRUE(w.frame(2)->messages.empty());
  w.step();
  ASSERT_EQ(w.frame(2)->messages.size(), 1U);
  EXPECT_EQ(w.frame(2)->messages[0].text, "late");
  w.step();
  EXPECT_TRUE(w.frame(2)->messages.empty());
}

TEST(Radio, LossExtensionDropsSomeDeliveriesDeterministically) {
  SimParameters p = exact_parameters();
  p.message_loss = 0.5;
  const auto run = [&p](std::uint64_t seed) {
    World w = radio_world(p, seed);
    int heard = 0;
    for (int i = 0; i < 200; ++i) {
      w.set_command(1, say("ping"));
      w.step();
      heard += static_cast<int>(w.frame(2)->messages.size());
    }
    return heard;
  };
  const int heard = run(5);
  EXPECT_GT(heard, 60);
  EXPECT_LT(heard, 140);
  EXPECT_EQ(heard, run(5));
}

TEST(Radio, BytesPerCycleExtensionDropsLongTexts) {
  SimParameters p = exact_parameters();
  p.message_bytes_per_cycle = 10;
  World w = radio_world(p);
  w.set_command(1, say("0123456789"));
  w.step();
  EXPECT_EQ(w.frame(2)->messages.size(), 1U);
  w.set_command(1, say("0123456789A"));
  w.step();
  EXPECT_TRUE(w.frame(2)->messages.empty());
}

}  // namespace
}  // namespace tbots::sim
