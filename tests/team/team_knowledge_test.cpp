#include "tbots/team/team_knowledge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "tbots/core/angles.hpp"
#include "tbots/core/rng.hpp"

namespace tbots::team {
namespace {

// A radio for tests: robots exchange encoded strings; who hears whom is an adjacency relation
// (robots hear themselves), deliveries may be lost and arrive `latency` cycles after the Say.
class Radio {
 public:
  Radio(int n, std::function<bool(int, int)> hears, double loss = 0.0, int latency = 1,
        std::uint64_t seed = 1)
      : hears_(std::move(hears)), loss_(loss), latency_(latency), rng_(seed) {
    for (int k = 1; k <= n; ++k) {
      TeamConfig c;
      c.own_slot = k;
      c.team_size = n;
      EXPECT_TRUE(c.validate().ok());
      robots_.emplace_back(c);
      obs_.emplace_back();
      obs_.back().position = {500.0 + 5.0 * k, 300.0};
    }
  }

  TeamKnowledge& robot(int slot) { return robots_[static_cast<std::size_t>(slot - 1)]; }
  SelfObservation& obs(int slot) { return obs_[static_cast<std::size_t>(slot - 1)]; }
  Tick now() const { return now_; }

  /// One cycle: deliver what is due, observe, Say. hook(t) may change observations before they are made.
  void step(const std::function<void(Tick)>& hook = {}) {
    ++now_;
    if (hook) hook(now_);
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      for (const Pending& p : pending_) {
        if (p.due == now_ && p.to == static_cast<int>(i) + 1) {
          EXPECT_TRUE(robots_[i].hear(p.from, p.text, now_).ok());
        }
      }
      robots_[i].observe(obs_[i], now_);
    }
    std::erase_if(pending_, [&](const Pending& p) { return p.due <= now_; });
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const int from = static_cast<int>(i) + 1;
      const std::string text = robots_[i].outgoing_text(now_);
      EXPECT_LE(text.size(), 100U);
      for (int to = 1; to <= static_cast<int>(robots_.size()); ++to) {
        if (to != from && !hears_(from, to)) continue;
        if (to != from && rng_.bernoulli(loss_)) continue;
        pending_.push_back(Pending{now_ + latency_, from, to, text});
      }
    }
  }

  void run(int cycles, const std::function<void(Tick)>& hook = {}) {
    for (int c = 0; c < cycles; ++c) step(hook);
  }

 private:
  struct Pending {
    Tick due;
    int from;
    int to;
    std::string text;
  };
  std::function<bool(int, int)> hears_;
  double loss_;
  int latency_;
  Rng rng_;
  Tick now_ = 0;
  std::vector<TeamKnowledge> robots_;
  std::vector<SelfObservation> obs_;
  std::vector<Pending> pending_;
};

bool chain(int a, int b) {
  return std::abs(a - b) == 1;
}

TEST(TeamKnowledge, OwnSaidPositionIsWhatTeammatesHeardForTheSameCycle) {
  // QUEST shares out the start indices from these numbers: every robot must hold the same ones.
  Radio radio(3, [](int, int) { return true; });
  radio.obs(1).position = {500.123456, 300.987654};
  radio.run(2);
  const Tick said_at = radio.now() - 1;
  const auto own = radio.robot(1).said_position(said_at);
  ASSERT_TRUE(own.has_value());
  for (int slot = 2; slot <= 3; ++slot) {
    const auto& heard = radio.robot(slot).teammate(1);
    ASSERT_TRUE(heard.has_value());
    ASSERT_EQ(heard->heard_at, said_at);
    EXPECT_EQ(heard->position, *own) << "robot " << slot;
  }
  EXPECT_NE(*own, (Vec2{500.123456, 300.987654}));  // quantised
  EXPECT_TRUE(radio.robot(1).said_position(radio.now()).has_value());
  EXPECT_FALSE(radio.robot(1).said_position(radio.now() - 2).has_value());  // only the last two cycles
  EXPECT_FALSE(radio.robot(1).said_position(radio.now() + 1).has_value());
}

TEST(TeamKnowledge, WallRunsGoOutAsSetAndComeInWithTheirSender) {
  Radio radio(3, chain);  // 1 - 2 - 3
  const std::vector<WallRun> runs = {WallRun{{510.0, 300.5}, false, 2.0}, WallRun{{511.0, 300.0}, true, 1.0},
                                     WallRun{{512.0, 300.0}, true, 0.5}, WallRun{{513.0, 300.0}, true, 0.5}};
  radio.robot(2).set_outgoing_walls(runs);  // more than a message holds: the first three go
  EXPECT_EQ(radio.robot(2).outgoing(0).walls, std::vector<WallRun>(runs.begin(), runs.begin() + 3));
  radio.run(2);
  for (const int slot : {1, 3}) {
    const auto heard = radio.robot(slot).heard_walls();
    ASSERT_EQ(heard.size(), 3U) << "slot " << slot;  // said at cycles 1 and 2, heard at 2: not forgotten yet
    TeamMessage sent;
    sent.walls = {runs[0]};
    EXPECT_EQ(heard[0].run, quantised(sent).walls[0]);
    EXPECT_EQ(heard[0].source_slot, 2);
    radio.robot(slot).forget_heard_walls();
  }
  EXPECT_TRUE(radio.robot(2).heard_walls().empty()) << "own echo and teammates that said none";
  radio.robot(2).set_outgoing_walls({});
  radio.run(2);
  EXPECT_EQ(radio.robot(1).heard_walls().size(), 3U) << "the Say of cycle 2, heard at 3; cycle 3 says none";
  // Walls are not facts to relay: robot 1 never passes robot 2's runs on to robot 3 (out of its range).
  radio.robot(3).forget_heard_walls();
  radio.run(3);
  EXPECT_TRUE(radio.robot(3).heard_walls().empty());
}

TEST(TeamKnowledge, SeenBoxesGoOutAsSetAndMergeIntoOneBox) {
  Radio radio(3, [](int, int) { return true; });
  EXPECT_FALSE(radio.robot(1).outgoing(0).seen.has_value()) << "none until set";
  radio.robot(2).set_outgoing_seen(SeenBox{{510.0, 300.0}, {515.0, 304.0}});
  radio.robot(3).set_outgoing_seen(SeenBox{{512.0, 298.5}, {520.25, 302.0}});
  EXPECT_EQ(radio.robot(2).outgoing(0).seen, (SeenBox{{510.0, 300.0}, {515.0, 304.0}}));
  radio.run(2);
  ASSERT_TRUE(radio.robot(1).heard_seen().has_value());
  EXPECT_EQ(*radio.robot(1).heard_seen(), (SeenBox{{510.0, 298.5}, {520.25, 304.0}}));
  // Robot 2 hears robot 3 only (its own box comes back as an echo, ignored).
  EXPECT_EQ(*radio.robot(2).heard_seen(), (SeenBox{{512.0, 298.5}, {520.25, 302.0}}));
  // A box heard stays in the union when its sender says a smaller one or none.
  radio.robot(3).set_outgoing_seen(std::nullopt);
  radio.robot(2).set_outgoing_seen(SeenBox{{511.0, 301.0}, {512.0, 302.0}});
  radio.run(2);
  EXPECT_EQ(*radio.robot(1).heard_seen(), (SeenBox{{510.0, 298.5}, {520.25, 304.0}}));
}

TEST(TeamKnowledge, FrameOffsetsGoOutAsSetAndComeInPerTeammate) {
  Radio radio(3, [](int, int) { return true; });
  EXPECT_FALSE(radio.robot(1).outgoing(0).frame_offset[0].has_value()) << "none until set";
  radio.robot(2).set_outgoing_frame({490.0, std::nullopt});
  radio.run(2);
  const auto& mate = radio.robot(1).teammate(2);
  ASSERT_TRUE(mate.has_value());
  ASSERT_TRUE(mate->frame_offset[0].has_value());
  EXPECT_NEAR(*mate->frame_offset[0], 490.0, FrameLabStep / 2 + 1e-9);
  EXPECT_FALSE(mate->frame_offset[1].has_value());
  EXPECT_FALSE(radio.robot(1).teammate(3)->frame_offset[0].has_value());
  // Not relayed: each robot Says its own, and a teammate's latest message replaces what it said before.
  EXPECT_FALSE(radio.robot(3).outgoing(radio.now()).frame_offset[0].has_value());
  radio.robot(2).set_outgoing_frame({});
  radio.run(2);
  EXPECT_FALSE(radio.robot(1).teammate(2)->frame_offset[0].has_value());
}

TEST(TeamKnowledge, BeaconSightingTravelsOneHopPerCycleWithExactAge) {
  Radio radio(4, chain);
  radio.run(9);
  const Vec2 place{505.0, 300.0};
  radio.step([&](Tick t) {
    ASSERT_EQ(t, 10);
    radio.obs(1).beacon = Bearing{place, 0.5};
  });
  radio.obs(1).beacon.reset();
  EXPECT_EQ(radio.robot(1).sightings().size(), 1U);
  for (int k = 2; k <= 4; ++k) EXPECT_TRUE(radio.robot(k).sightings().empty());
  for (int hop = 1; hop <= 3; ++hop) {
    radio.step();  // cycle 10 + hop
    for (int k = 1; k <= 4; ++k) {
      const bool should_know = k <= hop + 1;
      ASSERT_EQ(radio.robot(k).sightings().size(), should_know ? 1U : 0U) << "robot " << k << " hop " << hop;
    }
  }
  const Tick now = radio.now();
  ASSERT_EQ(now, 13);
  const KnownSighting s = radio.robot(4).sightings().front();
  EXPECT_EQ(s.observed_at, 10);
  EXPECT_EQ(s.source_slot, 1);
  EXPECT_NEAR(s.dir_rad, 0.5, Pi / AngleSteps);
  const TeamMessage out = radio.robot(4).outgoing(now);
  ASSERT_FALSE(out.sightings.empty());
  EXPECT_EQ(out.sightings.front().age_cycles, 3);
  EXPECT_TRUE(out.knows_beacon());
  // Everybody now knows that slot 1 knows the beacon, and robot 4 learned that 2 and 3 know it too.
  EXPECT_EQ(radio.robot(4).knows_beacon_mask() & 0xF, 0xF);
}

TEST(TeamKnowledge, AgesStayExactWithExtraLatency) {
  Radio radio(3, chain, 0.0, 3);  // every delivery 3 cycles late: the sequence number reveals it
  radio.run(19);
  radio.step([&](Tick) { radio.obs(1).beacon = Bearing{{505, 300}, -1.0}; });  // cycle 20
  radio.obs(1).beacon.reset();
  radio.run(6);  // two hops of 3 cycles
  ASSERT_EQ(radio.robot(3).sightings().size(), 1U);
  EXPECT_EQ(radio.robot(3).sightings().front().observed_at, 20);
  EXPECT_EQ(radio.robot(3).stats().clock_mismatches, 0);
  EXPECT_EQ(radio.robot(3).outgoing(radio.now()).sightings.front().age_cycles, 6);
}

TEST(TeamKnowledge, StaleFactsAreReplacedByFresherOnes) {
  Radio radio(4, chain);
  const Vec2 place{505.0, 300.0};
  radio.step([&](Tick) { radio.obs(1).beacon = Bearing{place, 0.2}; });
  radio.obs(1).beacon.reset();
  radio.run(10);
  ASSERT_EQ(radio.robot(4).sightings().front().observed_at, 1);
  // Seen again from (almost) the same place: one sighting, now the fresher one everywhere.
  radio.step([&](Tick) { radio.obs(1).beacon = Bearing{place + Vec2{0.3, 0.0}, 0.25}; });
  radio.obs(1).beacon.reset();
  const Tick seen = radio.now();
  radio.run(3);
  for (int k = 1; k <= 4; ++k) {
    const auto s = radio.robot(k).sightings();
    ASSERT_EQ(s.size(), 1U) << "robot " << k;
    EXPECT_EQ(s.front().observed_at, seen);
    EXPECT_NEAR(s.front().dir_rad, 0.25, Pi / AngleSteps);
  }
  // A relayed stale copy does not undo it.
  TeamMessage old = radio.robot(2).outgoing(radio.now());
  old.sightings = {BeaconSighting{place, 0.2, 100, 1}};
  ASSERT_TRUE(radio.robot(3).hear(2, old, radio.now() + 1).ok());
  EXPECT_EQ(radio.robot(3).sightings().front().observed_at, seen);
}

TEST(TeamKnowledge, GroundFixWithMoreReadingsWinsAndTravels) {
  Radio radio(4, chain);
  radio.obs(4).position = {700.0, 800.0};
  radio.obs(4).on_ground = true;
  radio.run(5);
  radio.obs(4).on_ground = false;
  const auto g4 = radio.robot(4).ground();
  ASSERT_TRUE(g4.has_value());
  EXPECT_EQ(g4->fixes, 5);
  radio.run(3);
  const auto g1 = radio.robot(1).ground();
  ASSERT_TRUE(g1.has_value());
  EXPECT_EQ(g1->source_slot, 4);
  EXPECT_EQ(g1->fixes, 5);
  EXPECT_NEAR(g1->position.x, 700.0, CoordinateStep);
  EXPECT_EQ(radio.robot(1).knows_ground_mask() & 0xF, 0xF);
  // Robot 1 reads the ground once elsewhere: its own 1-fix estimate does not beat the 5-fix one.
  radio.obs(1).position = {701.0, 800.5};
  radio.obs(1).on_ground = true;
  radio.step();
  radio.obs(1).on_ground = false;
  EXPECT_EQ(radio.robot(1).ground()->source_slot, 4);
}

TEST(TeamKnowledge, GivenGroundComesFirstAndIsPassedOn) {
  Radio radio(3, chain);  // 1 - 2 - 3
  radio.obs(3).position = {700.0, 800.0};
  radio.obs(3).on_ground = true;  // robot 3 reads the ground elsewhere
  radio.run(5);
  for (int slot : {1, 3}) radio.robot(slot).give_ground({600.0, 400.0}, radio.now());
  const auto g1 = radio.robot(1).ground();
  ASSERT_TRUE(g1.has_value());
  EXPECT_EQ(g1->position, (Vec2{600.0, 400.0}));
  EXPECT_EQ(g1->source_slot, 1);
  EXPECT_EQ(g1->fixes, MaxGroundFixes);
  // Robot 3's own readings do not override what it was given.
  EXPECT_EQ(radio.robot(3).ground()->position, (Vec2{600.0, 400.0}));
  // Robot 2 was given nothing: it hears the given fact (full fixes) from robot 1 over its own radio.
  radio.run(2);
  const auto g2 = radio.robot(2).ground();
  ASSERT_TRUE(g2.has_value());
  EXPECT_EQ(g2->fixes, MaxGroundFixes);
  EXPECT_NEAR(g2->position.x, 600.0, CoordinateStep);
  EXPECT_NEAR(g2->position.y, 400.0, CoordinateStep);
}

TEST(TeamKnowledge, LeaderElectionConvergesWhenTwoEnterTheSameCycle) {
  Radio radio(5, chain);
  radio.run(10);
  radio.obs(2).on_ground = true;
  radio.obs(4).on_ground = true;
  radio.step();
  // Right after: each of the two believes it leads, their neighbours have not heard yet.
  EXPECT_TRUE(radio.robot(2).is_leader());
  EXPECT_TRUE(radio.robot(4).is_leader());
  radio.step();
  EXPECT_EQ(radio.robot(3).leader(), 2);  // heard both in the same cycle: lowest slot wins
  EXPECT_EQ(radio.robot(5).leader(), 4);  // only heard 4 so far
  radio.run(3);
  for (int k = 1; k <= 5; ++k) EXPECT_EQ(radio.robot(k).leader(), 2) << "robot " << k;
  radio.run(2);
  for (int k = 1; k <= 5; ++k) EXPECT_TRUE(radio.robot(k).leader_agreed(radio.now())) << "robot " << k;
  // A later entrant with a lower slot does not take over.
  radio.obs(1).on_ground = true;
  radio.run(10);
  for (int k = 1; k <= 5; ++k) EXPECT_EQ(radio.robot(k).leader(), 2);
  EXPECT_FALSE(radio.robot(1).outgoing(radio.now()).is_leader());
  EXPECT_TRUE(radio.robot(2).outgoing(radio.now()).is_leader());
}

TEST(TeamKnowledge, EarliestEntrantLeadsEvenWithAHigherSlot) {
  Radio radio(5, chain);
  radio.obs(5).on_ground = true;
  radio.run(1);
  radio.obs(1).on_ground = true;
  radio.run(8);
  for (int k = 1; k <= 5; ++k) EXPECT_EQ(radio.robot(k).leader(), 5) << "robot " << k;
}

TEST(TeamKnowledge, LeaderElectionConvergesUnderLossInRandomChains) {
  Rng setup(77);
  for (int trial = 0; trial < 40; ++trial) {
    // A random order of the five robots along a chain, random entry cycles (often equal), 25% loss.
    std::vector<int> order{1, 2, 3, 4, 5};
    for (int i = 4; i > 0; --i)
      std::swap(order[static_cast<std::size_t>(i)], order[setup.next_u64() % (i + 1U)]);
    std::vector<int> pos(6);
    for (int i = 0; i < 5; ++i) pos[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = i;
    std::vector<Tick> entry(6);
    for (int k = 1; k <= 5; ++k)
      entry[static_cast<std::size_t>(k)] = 5 + static_cast<Tick>(setup.next_u64() % 4);
    int expected = 1;
    for (int k = 2; k <= 5; ++k) {
      if (entry[static_cast<std::size_t>(k)] < entry[static_cast<std::size_t>(expected)]) expected = k;
    }
    Radio radio(
        5,
        [&](int a, int b) {
          return std::abs(pos[static_cast<std::size_t>(a)] - pos[static_cast<std::size_t>(b)]) == 1;
        },
        0.25, 1, 1000 + static_cast<std::uint64_t>(trial));
    radio.run(60, [&](Tick t) {
      for (int k = 1; k <= 5; ++k) radio.obs(k).on_ground = t >= entry[static_cast<std::size_t>(k)];
    });
    for (int k = 1; k <= 5; ++k) {
      ASSERT_EQ(radio.robot(k).leader(), expected) << "trial " << trial << " robot " << k;
      EXPECT_TRUE(radio.robot(k).leader_agreed(radio.now()));
    }
    EXPECT_TRUE(radio.robot(1).all_on_ground(radio.now()));
  }
}

TEST(TeamKnowledge, AllFiveOnGroundBecomesKnownThroughRelay) {
  Radio radio(5, chain);
  const std::vector<Tick> entry{0, 12, 20, 15, 18, 25};  // slot 5 is the last, at the chain's end
  const auto hook = [&](Tick t) {
    for (int k = 1; k <= 5; ++k) radio.obs(k).on_ground = t >= entry[static_cast<std::size_t>(k)];
  };
  radio.run(25, hook);  // through cycle 25
  for (int k = 1; k <= 5; ++k) EXPECT_EQ(radio.robot(k).all_on_ground(radio.now()), k == 5) << "robot " << k;
  // Slot 5's report reaches slot 5-h after h cycles.
  for (int h = 1; h <= 4; ++h) {
    radio.step(hook);
    for (int k = 1; k <= 5; ++k) {
      EXPECT_EQ(radio.robot(k).all_on_ground(radio.now()), k >= 5 - h) << "robot " << k << " after " << h;
    }
  }
  // The flag in the messages says it too.
  for (int k = 1; k <= 5; ++k) EXPECT_TRUE(radio.robot(k).outgoing(radio.now()).all_on_ground);
  // It stays true while everybody stays, and a robot that leaves is noticed by all.
  radio.run(40, hook);
  for (int k = 1; k <= 5; ++k) EXPECT_TRUE(radio.robot(k).all_on_ground(radio.now()));
  radio.step([&](Tick t) {
    hook(t);
    radio.obs(3).on_ground = false;
  });
  radio.run(3, [&](Tick t) {
    hook(t);
    radio.obs(3).on_ground = false;
  });
  for (int k = 1; k <= 5; ++k) EXPECT_FALSE(radio.robot(k).all_on_ground(radio.now())) << "robot " << k;
}

TEST(TeamKnowledge, NewsOfASlotTravelsByRelayAndStopsWhenItFallsSilent) {
  Radio radio(3, chain);  // 1 - 2 - 3: slot 1 never hears slot 3 directly
  EXPECT_FALSE(radio.robot(1).last_news_at(3));
  radio.run(10);
  ASSERT_TRUE(radio.robot(1).last_news_at(3));
  EXPECT_EQ(*radio.robot(1).last_news_at(3), 8) << "two hops: news of cycle 8 arrives in cycle 10";
  EXPECT_EQ(*radio.robot(3).last_news_at(3), 10) << "own news is current";
  // Slot 3 goes silent: nobody hears it any more, and its news ages everywhere.
  Radio silent(3, [](int a, int b) { return a != 3 && chain(a, b); });
  silent.run(50);
  EXPECT_FALSE(silent.robot(1).last_news_at(3));
  EXPECT_FALSE(silent.robot(2).last_news_at(3));
  EXPECT_FALSE(radio.robot(1).last_news_at(0));
  EXPECT_FALSE(radio.robot(1).last_news_at(4)) << "outside the team";
}

TEST(TeamKnowledge, AllOnGroundReachesEveryoneUnderLoss) {
  Radio radio(5, chain, 0.3, 1, 99);
  radio.obs(1).on_ground = true;
  radio.obs(2).on_ground = true;
  radio.obs(3).on_ground = true;
  radio.obs(4).on_ground = true;
  radio.obs(5).on_ground = true;
  int cycles = 0;
  const auto everyone = [&] {
    for (int k = 1; k <= 5; ++k) {
      if (!radio.robot(k).all_on_ground(radio.now())) return false;
    }
    return true;
  };
  while (!everyone() && cycles < 40) {
    radio.step();
    ++cycles;
  }
  RecordProperty("cycles", cycles);
  EXPECT_LT(cycles, 40);
  EXPECT_GE(cycles, 4);  // 4 hops at least
}

// The knowledge of the robot in slot `own`, and a message from `sender` built in its cycle `sequence`.
TeamKnowledge robot_in_slot(int own) {
  TeamConfig c;
  c.own_slot = own;
  return TeamKnowledge(c);
}
TeamMessage message_from(int sender, int sequence) {
  TeamMessage m;
  m.sender_slot = sender;
  m.sequence = sequence;
  return m;
}

TEST(TeamKnowledge, RejectsMismatchedSenderGarbageAndOutsiders) {
  TeamKnowledge k = robot_in_slot(2);
  TeamMessage m = message_from(3, 9);
  const std::string text = encode(m);
  EXPECT_FALSE(k.hear(4, text, 10).ok());  // From differs from the sender field
  EXPECT_FALSE(k.hear(1, "hello", 10).ok());
  m.sender_slot = 7;  // outside a team of 5
  EXPECT_FALSE(k.hear(7, encode(m), 10).ok());
  EXPECT_EQ(k.stats().rejected, 3);
  EXPECT_FALSE(k.teammate(3).has_value());
  EXPECT_TRUE(k.hear(3, text, 10).ok());
  ASSERT_TRUE(k.teammate(3).has_value());
  EXPECT_EQ(k.teammate(3)->heard_at, 9);
  // Our own message heard back is ignored.
  m.sender_slot = 2;
  EXPECT_TRUE(k.hear(2, encode(m), 10).ok());
  EXPECT_EQ(k.stats().own_echoes, 1);
  EXPECT_FALSE(k.teammate(2).has_value());
  EXPECT_EQ(k.stats().accepted, 1);
}

TEST(TeamKnowledge, HeardWithinGivesOnlyTeammatesHeardLately) {
  TeamKnowledge k = robot_in_slot(1);
  TeamMessage m = message_from(2, 9);  // built in the sender's cycle 9, heard in our 10
  m.position = {12.0, 34.0};
  ASSERT_TRUE(k.hear(2, m, 10).ok());
  const TeammateInfo* fresh = k.heard_within(2, 10, 1);
  ASSERT_NE(fresh, nullptr);
  EXPECT_EQ(fresh->position, (Vec2{12.0, 34.0}));
  EXPECT_EQ(k.heard_within(2, 11, 1), nullptr);  // two cycles old
  EXPECT_NE(k.heard_within(2, 11, 2), nullptr);
  EXPECT_EQ(k.heard_within(3, 10, 1000), nullptr);  // never heard
  EXPECT_EQ(k.heard_within(1, 10, 1000), nullptr);  // our own slot
}

TEST(TeamKnowledge, ClockMismatchFallsBackToOneCycle) {
  TeamKnowledge k = robot_in_slot(1);
  TeamMessage m = message_from(2, 3000);  // far from our cycle 50
  m.sightings = {BeaconSighting{{10, 10}, 0.0, 4, 2}};
  ASSERT_TRUE(k.hear(2, m, 50).ok());
  EXPECT_EQ(k.stats().clock_mismatches, 1);
  EXPECT_EQ(k.sightings().front().observed_at, 45);
}

TEST(TeamKnowledge, TeammateInfoComesFromDirectMessages) {
  Radio radio(3, chain);
  radio.obs(3).mode = TeamMode::GroundAccess;
  radio.obs(3).heading_rad = 1.0;
  radio.obs(3).filtered_beacon_dir_rad = -2.0;
  radio.run(3);
  const auto& t = radio.robot(2).teammate(3);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->mode, TeamMode::GroundAccess);
  EXPECT_EQ(t->heard_at, radio.now() - 1);
  EXPECT_NEAR(t->position.x, 515.0, CoordinateStep);
  EXPECT_NEAR(*t->heading_rad, 1.0, Pi / AngleSteps);
  EXPECT_NEAR(*t->beacon_dir_rad, -2.0, Pi / AngleSteps);
  EXPECT_FALSE(radio.robot(1).teammate(3).has_value());  // out of range: positions are not relayed
}

TEST(TeamKnowledge, SightingsFromSeveralRobotsTriangulateTheBeacon) {
  Rng rng(11);
  const Vec2 beacon{612.4, 388.9};
  Radio radio(4, chain);
  const std::vector<Vec2> places{{609.0, 386.0}, {615.5, 386.5}, {614.0, 392.0}, {609.5, 391.5}};
  radio.step([&](Tick) {
    for (int k = 1; k <= 4; ++k) {
      const Vec2 p = places[static_cast<std::size_t>(k - 1)];
      radio.obs(k).beacon = Bearing{p, angle_of(beacon - p) + rng.normal(0.0, deg_to_rad(2.0))};
    }
  });
  for (int k = 1; k <= 4; ++k) radio.obs(k).beacon.reset();
  EXPECT_FALSE(radio.robot(1).beacon_estimate().ok());  // one line only
  // Two sightings per message (freshest + a rotating one): all four reach every robot in a few cycles.
  radio.run(12);
  for (int k = 1; k <= 4; ++k) {
    EXPECT_EQ(radio.robot(k).sightings().size(), 4U) << "robot " << k;
    const auto e = radio.robot(k).beacon_estimate();
    ASSERT_TRUE(e.ok()) << e.error().message();
    EXPECT_LT(distance(e->position, beacon), 0.3) << "robot " << k;
    EXPECT_EQ(e->lines, 4);
  }
}

TEST(TeamKnowledge, SightingStoreIsBoundedAndKeepsPlacesSpread) {
  TeamConfig c;
  c.max_sightings = 6;
  TeamKnowledge k(c);
  const Vec2 beacon{100, 100};
  // A robot driving straight at the beacon, then one sighting from the side.
  for (int t = 1; t <= 30; ++t) {
    SelfObservation o;
    o.position = {90.0 + 0.3 * t, 100.0};
    o.beacon = Bearing{o.position, 0.0};
    k.observe(o, t);
  }
  EXPECT_EQ(k.sightings().size(), 6U);
  EXPECT_FALSE(k.beacon_estimate().ok());  // all parallel
  SelfObservation side;
  side.position = {100, 95};
  side.beacon = Bearing{side.position, Pi / 2};
  k.observe(side, 31);
  EXPECT_EQ(k.sightings().size(), 6U);
  EXPECT_EQ(k.sightings().front().observed_at, 31);
  const auto e = k.beacon_estimate();
  ASSERT_TRUE(e.ok()) << e.error().message();
  EXPECT_LT(distance(e->position, beacon), 1e-6);
  // The five straight-line places kept still span most of the 9 units driven.
  double lo = 1e9;
  double hi = -1e9;
  for (const KnownSighting& s : k.sightings()) {
    if (s.position.y != 100.0) continue;
    lo = std::min(lo, s.position.x);
    hi = std::max(hi, s.position.x);
  }
  EXPECT_GT(hi - lo, 6.0);
}

TEST(TeamKnowledge, ConfigValidation) {
  TeamConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.own_slot = 6;
  EXPECT_FALSE(c.validate().ok());
  c.own_slot = 1;
  c.team_size = 10;
  EXPECT_FALSE(c.validate().ok());
  c.team_size = 5;
  c.ground_report_fresh = 64;
  EXPECT_FALSE(c.validate().ok());
}

}  // namespace
}  // namespace tbots::team
