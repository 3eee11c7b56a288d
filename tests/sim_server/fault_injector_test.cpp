#include "sim_server/fault_injector.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace tbots::sim_server::detail {
namespace {

constexpr int Draws = 10000;

struct Tally {
  int lost = 0;
  int duplicated = 0;
  int delayed = 0;
};

Tally measures_tally(FaultInjector& f, int slot, int n = Draws) {
  Tally t;
  for (int i = 0; i < n; ++i) {
    const int copies = f.measures_copies(slot);
    EXPECT_GE(copies, 0);
    EXPECT_LE(copies, 2);
    t.lost += copies == 0 ? 1 : 0;
    t.duplicated += copies == 2 ? 1 : 0;
  }
  return t;
}

Tally actions_tally(FaultInjector& f, int slot, int n = Draws) {
  Tally t;
  for (int i = 0; i < n; ++i) {
    const ActionsFate fate = f.actions_fate(slot);
    t.lost += fate.dropped ? 1 : 0;
    t.duplicated += !fate.dropped && fate.duplicated ? 1 : 0;
    t.delayed += !fate.dropped && fate.delay_cycles > 0 ? 1 : 0;
  }
  return t;
}

TEST(FaultInjector, OffByDefaultNeverFaults) {
  FaultInjector f(NetworkFaults{}, 1);
  const Tally m = measures_tally(f, 1);
  const Tally a = actions_tally(f, 1);
  EXPECT_EQ(m.lost + m.duplicated, 0);
  EXPECT_EQ(a.lost + a.duplicated + a.delayed, 0);
}

TEST(FaultInjector, RatesMatchTheProbabilities) {
  NetworkFaults faults;
  faults.measures_loss = 0.2;
  faults.measures_duplicate = 0.5;  // of the Measures not lost
  faults.actions_loss = 0.1;
  faults.actions_duplicate = 0.3;
  FaultInjector f(faults, 7);
  const Tally m = measures_tally(f, 1);
  const Tally a = actions_tally(f, 1);
  // 10000 draws: the standard deviation of a count is at most 50, so +-250 is five of them.
  EXPECT_NEAR(m.lost, 2000, 250);
  EXPECT_NEAR(m.duplicated, 4000, 250);  // 0.8 * 0.5
  EXPECT_NEAR(a.lost, 1000, 250);
  EXPECT_NEAR(a.duplicated, 2700, 250);  // 0.9 * 0.3
  EXPECT_EQ(a.delayed, 0);
}

TEST(FaultInjector, CertainAndImpossibleFaults) {
  NetworkFaults faults;
  faults.measures_loss = 1.0;
  faults.measures_duplicate = 1.0;
  faults.actions_duplicate = 1.0;
  FaultInjector f(faults, 3);
  const Tally m = measures_tally(f, 2, 100);
  EXPECT_EQ(m.lost, 100);  // loss is decided first
  const Tally a = actions_tally(f, 2, 100);
  EXPECT_EQ(a.lost, 0);
  EXPECT_EQ(a.duplicated, 100);
}

TEST(FaultInjector, DelayIsTheSameForEveryDatagram) {
  NetworkFaults faults;
  faults.actions_delay = 3;
  FaultInjector f(faults, 5);
  for (int i = 0; i < 50; ++i) {
    const ActionsFate fate = f.actions_fate(1 + i % 5);
    EXPECT_FALSE(fate.dropped);
    EXPECT_FALSE(fate.duplicated);
    EXPECT_EQ(fate.delay_cycles, 3);
  }
}

std::vector<int> copies_sequence(FaultInjector& f, int slot, int n) {
  std::vector<int> out;
  for (int i = 0; i < n; ++i) out.push_back(f.measures_copies(slot));
  return out;
}

TEST(FaultInjector, SameSeedSameDecisionsAndRobotsAreIndependent) {
  NetworkFaults faults;
  faults.measures_loss = 0.3;
  faults.measures_duplicate = 0.3;
  FaultInjector a(faults, 11);
  FaultInjector b(faults, 11);
  // b interleaves another robot's traffic and Actions decisions: robot 1's Measures faults do not change.
  std::vector<int> from_b;
  for (int i = 0; i < 200; ++i) {
    (void)b.measures_copies(2);
    (void)b.actions_fate(1);
    from_b.push_back(b.measures_copies(1));
  }
  EXPECT_EQ(copies_sequence(a, 1, 200), from_b);
  FaultInjector other_seed(faults, 12);
  FaultInjector same_seed(faults, 11);
  EXPECT_NE(copies_sequence(other_seed, 1, 200), copies_sequence(same_seed, 1, 200));
  FaultInjector slots(faults, 11);
  EXPECT_NE(copies_sequence(slots, 1, 200), copies_sequence(slots, 2, 200));
}

TEST(FaultInjector, FixedSeedGivesTheseExactCounts) {
  // A regression anchor: the decisions of a fixed seed are part of a reproducible run (the Measures and
  // Actions streams of one robot differ, hence the two counts).
  NetworkFaults faults;
  faults.measures_loss = 0.25;
  faults.actions_loss = 0.25;
  FaultInjector f(faults, 1);
  const Tally m = measures_tally(f, 1, 1000);
  const Tally a = actions_tally(f, 1, 1000);
  EXPECT_EQ(m.lost, 226);
  EXPECT_EQ(a.lost, 250);
  FaultInjector again(faults, 1);
  EXPECT_EQ(measures_tally(again, 1, 1000).lost, m.lost);
  EXPECT_EQ(actions_tally(again, 1, 1000).lost, a.lost);
}

}  // namespace
}  // namespace tbots::sim_server::detail
