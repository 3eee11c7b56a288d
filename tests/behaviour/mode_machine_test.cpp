// Timelines of the mode machine: scripted perceptions, the modes and transitions that follow.
#include "tbots/behaviour/mode_machine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tbots/behaviour/target_estimate.hpp"
#include "tbots/core/angles.hpp"

namespace tbots::behaviour {
namespace {

team::TeamConfig team_config() {
  team::TeamConfig c;
  c.own_slot = 1;
  c.team_size = 5;
  return c;
}

class Timeline : public ::testing::Test {
 protected:
  Timeline() : team_(team_config()), arena_({28, 14}), machine_(BehaviourConfig{}, 1) {}

  Decision tick(Vec2 position, std::optional<int> ground = std::nullopt, bool returning = false,
                std::optional<team::Bearing> sighting = std::nullopt) {
    team::SelfObservation self;
    self.position = position;
    self.mode = machine_.mode();
    self.beacon = sighting;
    self.on_ground = ground && *ground == 0;
    team_.observe(self, now_);
    arena_.observe(position);
    streak_ = (ground && *ground == 0) ? streak_ + 1 : (ground ? 0 : streak_);
    Perception p{now_, 1, true, {position, 0.0}, ground, streak_, returning, false, sighting,
                 navigation::NavStatus::Running, false, "", team_, arena_};
    Decision d = machine_.step(p);
    ++now_;
    return d;
  }

  // One cycle on the ground (believed by the robot); the sensor is read this cycle if read_ground.
  void visit(ModeMachine& machine, Vec2 position, bool visiting_led, bool read_ground = true) {
    team::SelfObservation self;
    self.position = position;
    self.mode = machine.mode();
    self.on_ground = true;
    team_.observe(self, now_);
    arena_.observe(position);
    if (read_ground) ++streak_;
    Perception p{now_, 1, true, {position, 0.0}, read_ground ? std::optional<int>(0) : std::nullopt, streak_,
                 false, visiting_led, std::nullopt, navigation::NavStatus::Running, false, "", team_, arena_};
    machine.step(p);
    ++now_;
  }

  team::TeamKnowledge team_;
  ArenaFrame arena_;
  ModeMachine machine_;
  Tick now_ = 1;
  int streak_ = 0;
};

TEST_F(Timeline, NoBeaconFor50TicksStaysInQuestAndTours) {
  for (int i = 0; i < 50; ++i) {
    const Decision d = tick({100, 100});
    EXPECT_EQ(machine_.mode(), Mode::Quest);
    EXPECT_TRUE(d.want_beacon);
  }
  EXPECT_TRUE(machine_.transitions().empty());
}

// One cycle of slot 1 at `position`: its own observation and extent recorded, then the machine's step with
// the planner's verdict `unreachable` on the goal.
Decision step_at(ModeMachine& machine, team::TeamKnowledge& team, ArenaFrame& arena, Tick now, Vec2 position,
                 bool unreachable = false) {
  team::SelfObservation self;
  self.position = position;
  self.mode = machine.mode();
  team.observe(self, now);
  arena.observe(position);
  Perception p{now, 1, true, {position, 0.0}, std::nullopt, 0, false, false, std::nullopt,
               navigation::NavStatus::Running, false, "", team, arena, unreachable};
  return machine.step(p);
}

// Slot 1 starts the tour at key point 1 (1/6, 3/4 of the arena). The team has seen x in [100, 110] and all
// of y in [100, 114]: the frame is unsure by 9 units in x, exact in y. The goals of `cycles` cycles there.
std::vector<Vec2> first_key_point_goals(const BehaviourConfig& config, int cycles) {
  ModeMachine machine(config, 1);
  team::TeamKnowledge team(team_config());
  ArenaFrame arena({28, 14});
  arena.observe(Vec2{100, 100});
  arena.observe(Vec2{110, 114});
  const Vec2 position{105, 107};
  std::vector<Vec2> goals;
  for (Tick now = 1; now <= cycles; ++now) goals.push_back(step_at(machine, team, arena, now, position).goal);
  return goals;
}

Vec2 first_key_point_goal(double key_point_explore) {
  BehaviourConfig config;
  config.key_point_explore = key_point_explore;
  return first_key_point_goals(config, 1).front();
}

TEST(QuestKeyPoints, UnsureFramePushesAKeyPointOutwardsOnItsSide) {
  // The middle estimate: offset x = ((110 - 28) + 100) / 2 = 91, offset y = 100.
  const Vec2 middle = first_key_point_goal(0.0);
  EXPECT_NEAR(middle.x, 91.0 + 28.0 * BehaviourConfig{}.key_points[0].x, 1e-9);  // key point 1: about 1/6
  EXPECT_NEAR(middle.y, 100.0 + 10.5, 1e-9);
  // Key point 1 is on the left: 2 units further left; y is exact, so no shift there.
  const Vec2 pushed = first_key_point_goal(2.0);
  EXPECT_NEAR(pushed.x, middle.x - 2.0, 1e-9);
  EXPECT_NEAR(pushed.y, middle.y, 1e-9);
  // Never more than the frame's own uncertainty (9 units in x).
  EXPECT_NEAR(first_key_point_goal(20.0).x, middle.x - 9.0, 1e-9);
}

TEST(QuestKeyPoints, AfterTheLateCyclesTheKeyPointIsPushedFarther) {
  // The frame of UnsureFramePushesAKeyPointOutwardsOnItsSide (9 units unsure in x), key point 1 far away
  // (never reached) and no timeouts in the way: 0.75 out for the first 50 cycles, then 5 (the limit).
  BehaviourConfig config;
  config.key_point_explore = 0.75;
  config.key_point_explore_late = 5.0;
  config.key_point_explore_late_after = 50;
  const std::vector<Vec2> goals = first_key_point_goals(config, 60);
  std::vector<double> goal_x;
  for (const Vec2 g : goals) goal_x.push_back(g.x);
  const double middle = 91.0 + 28.0 * config.key_points[0].x;
  EXPECT_NEAR(goal_x[0], middle - 0.75, 1e-9);
  EXPECT_NEAR(goal_x[49], middle - 0.75, 1e-9);  // running for 49 cycles
  EXPECT_NEAR(goal_x[50], middle - 5.0, 1e-9);   // running for 50
  EXPECT_NEAR(goal_x[59], middle - 5.0, 1e-9);
}

TEST(QuestKeyPoints, GoingRoundTheClosedTourVisitsItsFirstAndLastPointOnce) {
  BehaviourConfig config;
  config.quest_sequence = {1, 2, 1};  // a closed tour: 1 - 2 - back to 1
  config.key_point_timeout = 3;
  ModeMachine machine(config, 1);
  team::TeamKnowledge team(team_config());
  ArenaFrame arena({28, 14});
  std::vector<std::pair<std::string, int>> runs;  // key point, consecutive cycles spent on it
  for (Tick now = 1; now <= 40; ++now) {
    // Never reaches a key point: each one times out. The note begins "key point N".
    const std::string point = step_at(machine, team, arena, now, {100, 100}).note.substr(0, 11);
    if (runs.empty() || runs.back().first != point) runs.emplace_back(point, 0);
    ++runs.back().second;
  }
  // 1, 2, 1, 2, ...: one timeout each; the tour's last point and its first are one visit, not two.
  ASSERT_GE(runs.size(), 5U);
  for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
    EXPECT_EQ(runs[i].first, i % 2 == 0 ? "key point 1" : "key point 2") << i;
    EXPECT_LE(runs[i].second, config.key_point_timeout + 1) << i;
  }
}

// The cycle at which a robot leaves its first key point when it moves `step` units per cycle with a teammate
// (slot 2) heard every cycle `mate` from it; 0 = not left within 200 cycles (the timeout is 1000).
Tick cycle_leaving_the_first_key_point(Vec2 mate, double step) {
  BehaviourConfig config;
  config.key_point_timeout = 1000;
  config.key_point_covered = 0.0;  // the robot stands near its first key point: the jam rule alone
  config.quest_start_among_heard = false;  // one teammate of four heard: the configured start
  ModeMachine machine(config, 1);
  team::TeamKnowledge team(team_config());
  ArenaFrame arena({28, 14});
  std::string first;
  for (Tick now = 1; now <= 200; ++now) {
    const Vec2 position{100.0 + step * static_cast<double>(now), 100.0};
    team::TeamMessage heard;
    heard.sender_slot = 2;
    heard.sequence = static_cast<int>(now - 1);
    heard.position = position + mate;
    EXPECT_TRUE(team.hear(2, heard, now).ok());
    const std::string note = step_at(machine, team, arena, now, position).note;
    if (first.empty()) first = note.substr(0, 11);
    if (note.substr(0, 11) != first) {
      EXPECT_NE(note.find("jammed with a teammate"), std::string::npos) << note;
      return now;
    }
  }
  return 0;
}

TEST(QuestKeyPoints, ARobotJammedWithATeammateSkipsItsKeyPoint) {
  ASSERT_EQ(BehaviourConfig{}.key_point_jam_cycles, 40);
  // Still from cycle 1 with a teammate 1 unit away: the 40th cycle after is the last one on the point.
  EXPECT_EQ(cycle_leaving_the_first_key_point({1.0, 0.0}, 0.0), 41);
  // Creeping 0.01 a cycle is still (0.5 units in 50 cycles) ...
  EXPECT_EQ(cycle_leaving_the_first_key_point({0.0, 1.2}, 0.01), 41);
  // ... 0.02 is not (0.5 units in 25 cycles), nor is a teammate 1.6 away.
  EXPECT_EQ(cycle_leaving_the_first_key_point({1.0, 0.0}, 0.02), 0);
  EXPECT_EQ(cycle_leaving_the_first_key_point({1.6, 0.0}, 0.0), 0);
}

// Slot 1 at robot_at(now) in an arena whose frame is exact (the team has seen it from corner to corner: key
// point k is at (100, 100) + its lab position); teammate 2 is heard at mate_at(now) every cycle. The notes of
// the first `cycles` decisions.
std::vector<std::string> quest_notes(const BehaviourConfig& config, const std::function<Vec2(Tick)>& robot_at,
                                     const std::function<Vec2(Tick)>& mate_at, int cycles) {
  ModeMachine machine(config, 1);
  team::TeamKnowledge team(team_config());
  ArenaFrame arena({28, 14});
  arena.observe(Vec2{100, 100});
  arena.observe(Vec2{128, 114});
  std::vector<std::string> notes;
  for (Tick now = 1; now <= cycles; ++now) {
    team::TeamMessage heard;
    heard.sender_slot = 2;
    heard.sequence = static_cast<int>(now - 1);
    heard.position = mate_at(now);
    EXPECT_TRUE(team.hear(2, heard, now).ok());
    notes.push_back(step_at(machine, team, arena, now, robot_at(now)).note);
  }
  return notes;
}

// Slot 1 between key points 1, 2, 4 and 5, 5.7 from the nearest (near none of them).
const Vec2 BetweenKeyPoints{109.5, 107};

// The same with slot 1 there.
std::vector<std::string> notes_with_a_teammate_at(const BehaviourConfig& config,
                                                  const std::function<Vec2(Tick)>& mate_at, int cycles) {
  return quest_notes(config, [](Tick) { return BetweenKeyPoints; }, mate_at, cycles);
}

const Vec2 FrameOrigin{100, 100};  // the GPS offset of the frames above

// A team of `team_size`: slot 1 at `own`, slot 2 heard at `mate` every cycle (its message of the cycle
// before), the others (if any) never heard: out of range. The first key point slot 1 heads for on each of the
// first `cycles` cycles.
std::vector<std::string> first_key_points_hearing_slot_2(const BehaviourConfig& config, int team_size,
                                                         Vec2 own, Vec2 mate, int cycles) {
  team::TeamConfig tc = team_config();
  tc.team_size = team_size;
  ModeMachine machine(config, 1);
  team::TeamKnowledge team(tc);
  ArenaFrame arena({28, 14});
  std::vector<std::string> keys;
  for (Tick now = 1; now <= cycles; ++now) {
    team::TeamMessage heard;
    heard.sender_slot = 2;
    heard.sequence = static_cast<int>(now - 1);
    heard.position = mate;
    EXPECT_TRUE(team.hear(2, heard, now).ok());
    keys.push_back(step_at(machine, team, arena, now, own).note.substr(0, 11));
  }
  return keys;
}

std::vector<std::string> first_key_points_of_two(bool by_position, Vec2 own, Vec2 mate, int cycles) {
  BehaviourConfig config;
  config.quest_start_by_position = by_position;
  return first_key_points_hearing_slot_2(config, 2, own, mate, cycles);
}

TEST(QuestKeyPoints, ByPositionTheRobotBelowTakesTheBottomKeyPointItsSlotWouldGiveTheOther) {
  // Slot 1's configured start is key point 1 (top left), slot 2's key point 5 (bottom middle); slot 1
  // stands 10 units below slot 2.
  const Vec2 below{105, 102};
  const Vec2 above{105, 112};
  const auto by_slot = first_key_points_of_two(false, below, above, 3);
  EXPECT_EQ(by_slot, (std::vector<std::string>{"key point 1", "key point 1", "key point 1"}));
  // Cycle 1: nothing said the cycle before to compare with; from cycle 2 on, the shared-out start.
  const auto by_position = first_key_points_of_two(true, below, above, 3);
  EXPECT_EQ(by_position, (std::vector<std::string>{"key point 1", "key point 5", "key point 5"}));
  // Standing above, slot 1 keeps its own start.
  EXPECT_EQ(first_key_points_of_two(true, above, below, 3).back(), "key point 1");
}

// A team of five of which slot 1 hears only slot 2 (the others out of range).
std::vector<std::string> first_key_points_hearing_one_of_four(bool among_heard, Vec2 own, Vec2 mate,
                                                              int cycles, bool from_team = false) {
  BehaviourConfig config;
  config.quest_start_among_heard = among_heard;
  config.quest_start_part_from_team = from_team;
  return first_key_points_hearing_slot_2(config, 5, own, mate, cycles);
}

TEST(QuestKeyPoints, HearingPartOfTheTeamTheRobotSharesOutThatPartsStarts) {
  // As above, slot 1 (configured key point 1) stands 10 units below slot 2 (key point 5), but three more
  // teammates are out of range: the whole team is never heard in one cycle. Sharing out the two slots'
  // starts between them gives slot 1 the bottom one, a cycle later than the whole team's would come (cycle
  // 2, above: one more for a lost message); without, it keeps its own.
  const Vec2 below{105, 102};
  const Vec2 above{105, 112};
  EXPECT_EQ(first_key_points_hearing_one_of_four(true, below, above, 4),
            (std::vector<std::string>{"key point 1", "key point 1", "key point 5", "key point 5"}));
  EXPECT_EQ(first_key_points_hearing_one_of_four(false, below, above, 4),
            (std::vector<std::string>{"key point 1", "key point 1", "key point 1", "key point 1"}));
  EXPECT_EQ(first_key_points_hearing_one_of_four(true, above, below, 4).back(), "key point 1");
}

TEST(QuestKeyPoints, HearingPartOfTheTeamTheRobotSharesOutTheWholeTeamsStarts) {
  // Slot 1 (configured key point 1, top left) stands 10 units east of slot 2 (key point 5, bottom middle),
  // three teammates out of range. Between the two slots' own starts, the east one takes 5; from the whole
  // team's (1, 5, 3, 6, 4), an east one: 3 (it comes before 6 in the configured order, the two cost the
  // same).
  const Vec2 east{115, 107};
  const Vec2 west{105, 107};
  EXPECT_EQ(first_key_points_hearing_one_of_four(true, east, west, 4, false).back(), "key point 5");
  EXPECT_EQ(first_key_points_hearing_one_of_four(true, east, west, 4, true),
            (std::vector<std::string>{"key point 1", "key point 1", "key point 3", "key point 3"}));
  // West of its teammate, slot 1 keeps a west one: its own, 1 (before 4).
  EXPECT_EQ(first_key_points_hearing_one_of_four(true, west, east, 4, true).back(), "key point 1");
}

// Two robots in an arena whose frame is exact (origin (100, 100)): slot 1 starts at `own` and is at its first
// key point, 1, from cycle 3; slot 2 is heard at `mate`. The key point slot 1 heads for at cycle 3.
std::string key_point_after_the_first(bool away, Vec2 own, Vec2 mate) {
  BehaviourConfig config;
  config.quest_away_from_start = away;
  config.key_point_covered = 0.0;  // no trail: the tour alone
  team::TeamConfig tc = team_config();
  tc.team_size = 2;
  ModeMachine machine(config, 1);
  team::TeamKnowledge team(tc);
  ArenaFrame arena({28, 14});
  arena.observe(Vec2{100, 100});
  arena.observe(Vec2{128, 114});
  std::string note;
  for (Tick now = 1; now <= 3; ++now) {
    team::TeamMessage heard;
    heard.sender_slot = 2;
    heard.sequence = static_cast<int>(now - 1);
    heard.position = mate;
    EXPECT_TRUE(team.hear(2, heard, now).ok());
    note = step_at(machine, team, arena, now, now < 3 ? own : Vec2{100, 100} + config.key_point_lab(1)).note;
    if (now == 2) {
      EXPECT_EQ(note.substr(0, 11), "key point 1");
    }
  }
  return note.substr(0, 11);
}

TEST(QuestKeyPoints, LeavingItsFirstKeyPointTheRobotToursOnAwayFromTheTeamsStart) {
  // The tour 1-2-5-6-3-2-5-4-1 goes on from 1 to 2 (up the sequence) or to 4 (down it). The team started
  // about (110.75, 109): key point 2 lies 3.6 units from there, 4 lies 8.2: down the sequence, to 4.
  EXPECT_EQ(key_point_after_the_first(true, {100.5, 105}, {121, 113}), "key point 4");
  EXPECT_EQ(key_point_after_the_first(false, {100.5, 105}, {121, 113}), "key point 2");
  // About (108.75, 109): 2 at 5.5, 4 at 6.8, not 3 units farther: up, as configured.
  EXPECT_EQ(key_point_after_the_first(true, {100.5, 105}, {117, 113}), "key point 2");
}

TEST(QuestKeyPoints, AKeyPointATeammateHasBeenNearIsSkipped) {
  BehaviourConfig config;
  const double covered = config.key_point_covered;
  ASSERT_DOUBLE_EQ(covered, 4.0);
  // Slot 1's tour starts at key point 1; a teammate 3.9 from it: the robot goes for the tour's next, 2.
  const auto near_one = [&](Tick) { return FrameOrigin + config.key_point_lab(1) + Vec2{covered - 0.1, 0.0}; };
  const auto skipped = notes_with_a_teammate_at(config, near_one, 1);
  EXPECT_EQ(skipped[0].substr(0, 11), "key point 2");
  EXPECT_NE(skipped[0].find("the team has been near the previous"), std::string::npos) << skipped[0];
  // 4.1 away is not near; and with key_point_covered 0 nothing is skipped.
  const auto farther = [&](Tick) { return FrameOrigin + config.key_point_lab(1) + Vec2{covered + 0.1, 0.0}; };
  EXPECT_EQ(notes_with_a_teammate_at(config, farther, 1)[0].substr(0, 11), "key point 1");
  BehaviourConfig off = config;
  off.key_point_covered = 0.0;
  EXPECT_EQ(notes_with_a_teammate_at(off, near_one, 1)[0].substr(0, 11), "key point 1");
}

TEST(QuestKeyPoints, AKeyPointAlreadyOnTheWayIsKept) {
  BehaviourConfig config;
  config.quest_start_among_heard = false;  // one teammate of four heard: the configured start, key point 1
  // The teammate is far from key point 1 in the first cycle, on it from the second on: the robot, on its
  // way there, keeps it.
  const auto later_on_one = [&](Tick now) {
    return now == 1 ? FrameOrigin + config.key_point_lab(6) : FrameOrigin + config.key_point_lab(1);
  };
  for (const std::string& note : notes_with_a_teammate_at(config, later_on_one, 5)) {
    EXPECT_EQ(note.substr(0, 11), "key point 1") << note;
  }
}

// Slot 1 stands between key points for five cycles while the teammate stands on `visits` (one key point a cycle,
// then the last one), and reaches key point 1 in the sixth: the note of that cycle.
std::string next_after_reaching_one(const std::vector<int>& visits) {
  BehaviourConfig config;
  config.quest_start_among_heard = false;  // one teammate of four heard: the configured start, key point 1
  const auto robot_at = [&](Tick now) {
    return now < 6 ? BetweenKeyPoints : FrameOrigin + config.key_point_lab(1);
  };
  const auto mate_at = [&](Tick now) {
    const std::size_t k = std::min(static_cast<std::size_t>(now - 1), visits.size() - 1);
    return FrameOrigin + config.key_point_lab(visits[k]);
  };
  return quest_notes(config, robot_at, mate_at, 6).back();
}

TEST(QuestKeyPoints, TheNextKeyPointSkipsThoseTheTeamHasBeenNear) {
  // After key point 1 the tour goes 2, 5, 6, 3: the teammate has been on 2, 5 and 6.
  const std::string next = next_after_reaching_one({2, 5, 6});
  EXPECT_EQ(next.substr(0, 11), "key point 3") << next;
  EXPECT_NE(next.find("previous reached"), std::string::npos) << next;
  EXPECT_EQ(next_after_reaching_one({4}).substr(0, 11), "key point 2");  // nobody near 2
}

TEST(QuestKeyPoints, WhenTheTeamHasBeenNearEveryKeyPointANewRoundStarts) {
  // The teammate on 2, 5, 6, 3 and 4, the robot on 1: the team has been near all six, the trail starts again
  // and the tour goes on to 2.
  EXPECT_EQ(next_after_reaching_one({2, 5, 6, 3, 4}).substr(0, 11), "key point 2");
}

// Cycles spent on the first key point while the planner calls it unreachable from the start (its region
// enclosed by mapped walls), with key_point_unreachable_cycles = `cycles`; 0 = the point is never left.
int cycles_on_an_unreachable_key_point(int cycles) {
  BehaviourConfig config;
  config.key_point_unreachable_cycles = cycles;
  ModeMachine machine(config, 1);
  team::TeamKnowledge team(team_config());
  ArenaFrame arena({28, 14});
  for (Tick now = 1; now <= 100; ++now) {
    // Unreachable from the first plan on.
    const Decision d = step_at(machine, team, arena, now, {100, 100}, now > 1);
    if (d.note.substr(0, 11) != "key point 1") return static_cast<int>(now - 1);
  }
  return 100;
}

TEST(QuestKeyPoints, AKeyPointThePlannerCallsUnreachableIsSkippedAfterTheSetCycles) {
  // The count reaches 12 on the 13th cycle: the 13th cycle already goes for the next point.
  EXPECT_EQ(cycles_on_an_unreachable_key_point(12), 12);
  EXPECT_EQ(cycles_on_an_unreachable_key_point(30), 30);
  EXPECT_EQ(cycles_on_an_unreachable_key_point(0), 100);  // off: only the timeout (400) would end it
}

BehaviourConfig key_points_enclosed_after(int cycles) {
  BehaviourConfig config;
  config.key_point_unreachable_cycles = cycles;
  return config;
}

// What the team has seen: x from `seen_from_x` to 110, y in [196, 210], and an unbroken 10-unit run of wall
// faces at x = 110, the east edge of it: a border hint (offset 82) that an inner wall may give.
ArenaFrame inner_wall_taken_for_the_east_border(double seen_from_x) {
  ArenaFrame arena({28, 14}, 4.0, 10.0);
  arena.observe(Vec2{seen_from_x, 196.0});
  arena.observe(Vec2{109.8, 210.0});
  for (double y = 199.5; y <= 209.75; y += 0.25) arena.observe_wall(Vec2{110.0, y});
  arena.settle_hints();
  return arena;
}

TEST(QuestKeyPoints, TwoKeyPointsEnclosedBeyondWhatWasSeenRefuteTheBorderHintOnThatAxis) {
  // The team has seen x in [100, 110] and y in [196, 210]; a long inner wall at x = 110 is taken for the east
  // border (an unbroken 10-unit run): the offset is 82, key points 1 and 2 lie at x = 86.7 and 96, beyond
  // x = 100. The planner proves each enclosed: the first only skips it, the second refutes the x hint.
  ModeMachine machine(key_points_enclosed_after(5), 1);
  team::TeamKnowledge team(team_config());
  ArenaFrame arena = inner_wall_taken_for_the_east_border(100.0);
  ASSERT_TRUE(arena.hinted(0));
  ASSERT_NEAR(arena.offset_estimate().x, 82.0, 1e-9);
  std::vector<std::string> notes;
  int refuted_at = 0;
  for (Tick now = 1; now <= 40 && refuted_at == 0; ++now) {
    const Decision d = step_at(machine, team, arena, now, {105, 203}, now > 1);
    notes.push_back(d.note.substr(0, 11));
    EXPECT_FALSE(d.refute_frame[1]);
    if (d.refute_frame[0]) refuted_at = static_cast<int>(now);
  }
  ASSERT_GT(refuted_at, 0) << "never refuted";
  EXPECT_EQ(notes.front(), "key point 1");
  EXPECT_EQ(std::count(notes.begin(), notes.end(), "key point 2"), 5);  // the second one's five cycles
  // With the hint refuted (TeamBrain does it), the next key point comes from the middle estimate.
  ASSERT_TRUE(arena.refute_hint(0));
  EXPECT_FALSE(arena.hinted(0));
}

TEST(QuestKeyPoints, OneKeyPointEnclosedOrOneInsideWhatWasSeenRefutesNothing) {
  // As above, but the team has seen x from 90: of the key points proved enclosed, only 1 (x = 86.7) lies
  // beyond; 2 and 5 (x = 96) do not count (6 and 3, 3.5 from the robot, are skipped as visited), until the
  // tour reaches 4 (x = 86.7 again).
  ModeMachine machine(key_points_enclosed_after(5), 1);
  team::TeamKnowledge team(team_config());
  ArenaFrame arena = inner_wall_taken_for_the_east_border(90.0);
  ASSERT_TRUE(arena.hinted(0));
  std::vector<std::string> toured;
  for (Tick now = 1; now <= 60; ++now) {
    const Decision d = step_at(machine, team, arena, now, {105, 203}, now > 1);
    const std::string key_point = d.note.substr(0, 11);
    if (toured.empty() || toured.back() != key_point) toured.push_back(key_point);
    if (key_point == "key point 4") break;
    EXPECT_FALSE(d.refute_frame[0] || d.refute_frame[1]) << "cycle " << now << ": " << d.note;
  }
  EXPECT_EQ(toured, (std::vector<std::string>{"key point 1", "key point 2", "key point 5", "key point 2",
                                               "key point 5", "key point 4"}));
}

// Slot 1 in GROUND FOUND, 1.7 from the centre of an area known from teammates' on-ground fixes: where the
// final approach aims, given where the teammates inside stand.
struct Approach {
  Vec2 goal;
  Vec2 centre;  ///< the team's estimate of the area's centre
};
// Slot 1 in the final approach for `cycles` cycles at position_at(now), teammates `inside` on the ground:
// the decision of every cycle.
std::vector<Decision> in_final_approach(const std::vector<std::pair<int, Vec2>>& inside, int cycles,
                                        const std::function<Vec2(Tick)>& position_at, Vec2* centre = nullptr,
                                        const BehaviourConfig& config = {}) {
  ModeMachine machine(config, 1);
  team::TeamKnowledge team(team_config());
  ArenaFrame arena({28, 14});
  std::vector<Decision> decisions;
  for (Tick now = 1; now <= cycles; ++now) {
    const Vec2 position = position_at(now);
    for (const auto& [slot, at] : inside) {
      team::TeamConfig mate_config = team_config();
      mate_config.own_slot = slot;
      team::TeamKnowledge mate(mate_config);
      team::SelfObservation mate_self;
      mate_self.position = at;
      mate_self.on_ground = true;
      mate.observe(mate_self, now);
      EXPECT_TRUE(team.hear(slot, mate.outgoing(now), now).ok());
    }
    decisions.push_back(step_at(machine, team, arena, now, position));
  }
  EXPECT_EQ(machine.mode(), Mode::GroundFound);
  const auto target = estimate_target(team, config);
  EXPECT_TRUE(target.has_value());
  if (centre != nullptr && target) *centre = target->centre;
  return decisions;
}

Approach final_approach(const std::vector<std::pair<int, Vec2>>& inside) {
  Vec2 centre;
  const std::vector<Decision> d = in_final_approach(inside, 5, [](Tick) { return Vec2{101.7, 100}; }, &centre);
  return {d.back().goal, centre};
}

TEST(FinalApproach, AimsBesideTheTeammateAtTheCentreOnItsOwnSide) {
  const BehaviourConfig config;
  // The leader at the centre: the spot on the ring at our own bearing.
  const Approach beside = final_approach({{2, {100, 100}}});
  EXPECT_NEAR(distance(beside.centre, {100, 100}), 0.0, 1e-6);
  EXPECT_NEAR(beside.goal.x, 100 + config.ring_radius, 1e-6);
  EXPECT_NEAR(beside.goal.y, 100, 1e-6);
  // A second teammate on that spot: the nearest free spot on the ring, clear of both.
  const Approach moved = final_approach({{2, {100, 100}}, {3, {101.1, 100}}});
  EXPECT_NEAR(distance(moved.goal, moved.centre), config.ring_radius, 1e-6);
  EXPECT_GE(distance(moved.goal, {100, 100}), 1.05);
  EXPECT_GE(distance(moved.goal, {101.1, 100}), 1.05);
}

TEST(FinalApproach, HeldAtTheRimItGoesRoundItOneWayThenTheOther) {
  const BehaviourConfig config;  // rim_blocked_cycles 120
  Vec2 centre;
  const std::vector<Decision> d = in_final_approach({{2, {100, 100}}}, 400, [](Tick) { return Vec2{101.7, 100}; }, &centre);
  const auto rim = [](const Decision& x) { return x.note.find("blocked at the rim") != std::string::npos; };
  std::vector<std::pair<std::size_t, std::size_t>> sidesteps;  // [first, last] cycle index of each
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!rim(d[i])) continue;
    if (sidesteps.empty() || sidesteps.back().second + 1 != i) sidesteps.emplace_back(i, i);
    sidesteps.back().second = i;
  }
  // No progress from the first cycle (index 0): the first sidestep 121 cycles later, 40 cycles long; then a
  // new approach of 121 cycles, and the next one.
  ASSERT_EQ(sidesteps.size(), 2U);
  EXPECT_EQ(sidesteps[0].first, 121U);
  EXPECT_EQ(sidesteps[0].second - sidesteps[0].first + 1, 40U);
  EXPECT_EQ(sidesteps[1].first, sidesteps[0].second + 1 + 121);
  // On the rim, 0.7 rad round from our bearing (0: east of the centre), the other way the second time.
  const Decision& first = d[sidesteps[0].first];
  const Decision& second = d[sidesteps[1].first];
  EXPECT_NEAR(distance(first.goal, centre), config.target_radius, 1e-6);
  EXPECT_NEAR(std::abs(angle_of(first.goal - centre)), 0.7, 1e-2);
  EXPECT_NEAR(angle_of(first.goal - centre), -angle_of(second.goal - centre), 1e-6);
  // Between the sidesteps the robot goes for the free spot beside the leader again.
  EXPECT_NE(d[sidesteps[0].second + 1].note.find("to a free spot"), std::string::npos);
}

TEST(FinalApproach, SlowProgressTowardsTheCentreOrTheSwitchOffIsNoSidestep) {
  const auto rim = [](const Decision& x) { return x.note.find("blocked at the rim") != std::string::npos; };
  // 0.06 closer every 100 cycles (more than the 0.05 that counts as progress): never blocked.
  const auto creeping = in_final_approach({{2, {100, 100}}}, 400, [](Tick now) {
    return Vec2{101.7 - 0.06 * static_cast<double>(now / 100), 100};
  });
  EXPECT_TRUE(std::none_of(creeping.begin(), creeping.end(), rim));
  // Held still with rim_blocked_cycles = 0: never either.
  BehaviourConfig off;
  off.rim_blocked_cycles = 0;
  const auto held = in_final_approach({{2, {100, 100}}}, 400, [](Tick) { return Vec2{101.7, 100}; }, nullptr, off);
  EXPECT_TRUE(std::none_of(held.begin(), held.end(), rim));
}

TEST_F(Timeline, SightingLeadsToBeaconFoundWithAGoalAlongIt) {
  for (int i = 0; i < 10; ++i) tick({100, 100});
  const team::Bearing b{{100, 100}, 0.0};
  const Decision d = tick({100, 100}, std::nullopt, false, b);
  EXPECT_EQ(machine_.mode(), Mode::BeaconFound);
  ASSERT_EQ(machine_.transitions().size(), 1U);
  EXPECT_EQ(machine_.transitions()[0].from, Mode::Quest);
  EXPECT_EQ(machine_.transitions()[0].to, Mode::BeaconFound);
  EXPECT_FALSE(machine_.transitions()[0].reason.empty());
  EXPECT_EQ(d.motion, Motion::GoTo);
  EXPECT_NEAR(d.goal.x, 100 + BehaviourConfig{}.beacon_goal_distance, 0.1);
  EXPECT_NEAR(d.goal.y, 100, 0.1);
}

TEST_F(Timeline, GroundEntersGroundAccessAndVisitingWaitsUntilDeepInside) {
  tick({100, 100}, std::nullopt, false, team::Bearing{{100, 100}, 0.0});
  Decision d = tick({103, 100}, 0);
  EXPECT_EQ(machine_.mode(), Mode::GroundAccess);
  EXPECT_FALSE(d.visiting_led) << "one Ground=0 reading at the border must not light VisitingLed";
  EXPECT_EQ(d.motion == Motion::Track || d.motion == Motion::Stop, true);
  // Several readings inside: now it is safe.
  for (int i = 0; i < 12; ++i) d = tick({103, 100}, 0);
  EXPECT_TRUE(d.visiting_led);
}

// The simulator judges VisitingLed after the move that follows it: a robot lights it only after three cycles
// standing still (its speed then down to an eighth, and to a sixteenth in that move; two were not enough at
// the rim: 2013 m1 seed 98, Finished 0.004 outside).
TEST_F(Timeline, VisitingLedWaitsUntilTheRobotHasStoodStill) {
  const auto still = [](const Decision& d) {
    return d.motion == Motion::Stop && d.note.find("standing still to record the visit") != std::string::npos;
  };
  tick({100, 100}, std::nullopt, false, team::Bearing{{100, 100}, 0.0});
  std::vector<Decision> inside;
  for (int i = 0; i < 7; ++i) inside.push_back(tick({103, 100}, 0));
  // The first reading inside is not enough (visit_ground_streak 2); from the second on the robot stops, and
  // the fourth cycle stopped lights the LED.
  EXPECT_FALSE(inside[0].visiting_led);
  EXPECT_FALSE(still(inside[0])) << inside[0].note;
  for (int i = 1; i <= 3; ++i) {
    EXPECT_TRUE(still(inside[i])) << i << ": " << inside[i].note;
    EXPECT_FALSE(inside[i].visiting_led) << i;
  }
  EXPECT_TRUE(still(inside[4])) << inside[4].note;
  EXPECT_TRUE(inside[4].visiting_led);
  // Recorded: it stays lit and the robot holds its spot as before.
  EXPECT_TRUE(inside[6].visiting_led);
  EXPECT_FALSE(still(inside[6])) << inside[6].note;
}

TEST_F(Timeline, AReadingOffTheGroundWhileStandingStillStartsTheWaitAgain) {
  tick({100, 100}, std::nullopt, false, team::Bearing{{100, 100}, 0.0});
  tick({103, 100}, 0);
  tick({103, 100}, 0);  // deep: the first cycle still
  tick({103, 100}, 0);  // the second
  tick({103, 100}, 0);  // the third
  const Decision off = tick({103, 100}, -1);
  EXPECT_FALSE(off.visiting_led);
  std::vector<Decision> again;
  for (int i = 0; i < 5; ++i) again.push_back(tick({103, 100}, 0));
  // One reading to rebuild the streak, three still cycles, lit in the fourth.
  EXPECT_FALSE(again[3].visiting_led);
  EXPECT_TRUE(again[4].visiting_led);
}

// Inside, its visit recorded, alone in the area: teammate 3 (heard every cycle, touring at (90, 100)) does
// not know the target. After messenger_wait_cycles the robot goes out to it, and comes back once 3 knows.
TEST_F(Timeline, MessengerGoesToTheTeammateThatDoesNotKnowAndComesBack) {
  const BehaviourConfig config;  // messenger_wait_cycles 50
  team::TeamConfig mate_config = team_config();
  mate_config.own_slot = 3;
  team::TeamKnowledge mate(mate_config);
  bool mate_told = false;
  const auto cycle = [&](std::optional<team::Bearing> sighting = std::nullopt) {
    team::SelfObservation mate_self;
    mate_self.position = {90, 100};
    mate.observe(mate_self, now_);
    if (mate_told) {
      EXPECT_TRUE(mate.hear(1, team_.outgoing(now_), now_).ok());
    }
    EXPECT_TRUE(team_.hear(3, mate.outgoing(now_), now_).ok());
    return tick({103, 100}, sighting ? std::nullopt : std::optional<int>(0), false, sighting);
  };
  cycle(team::Bearing{{100, 100}, 0.0});
  std::vector<Decision> inside;
  for (int i = 0; i < config.messenger_wait_cycles + 20; ++i) inside.push_back(cycle());
  ASSERT_EQ(machine_.mode(), Mode::GroundAccess);
  const auto errand = [](const Decision& d) { return d.note.rfind("messenger:", 0) == 0; };
  const auto first = std::find_if(inside.begin(), inside.end(), errand);
  ASSERT_NE(first, inside.end()) << "no errand within messenger_wait_cycles + 20 cycles";
  // Not before the wait (the visit is recorded after a few cycles, the wait counts from the entry).
  EXPECT_GE(first - inside.begin(), config.messenger_wait_cycles - 1);
  EXPECT_EQ(first->note, "messenger: to robot 3 where it was heard");
  EXPECT_EQ(first->motion, Motion::GoTo);
  EXPECT_NEAR(distance(first->goal, {90, 100}), 0.0, 1e-9);
  EXPECT_TRUE(first->visiting_led) << "the visit stays recorded while it is out";
  // 3 hears us (it is told) and says so: the errand is over; back inside, the robot holds again.
  mate_told = true;
  std::vector<Decision> after;
  for (int i = 0; i < 5; ++i) after.push_back(cycle());
  EXPECT_TRUE(std::none_of(after.begin() + 2, after.end(), errand)) << after.back().note;
  EXPECT_NE(after.back().motion, Motion::GoTo);
}

TEST_F(Timeline, AnErrandForATeammateWithNoNewsEndsWhenItIsTakenAsGone) {
  // Teammate 3 heard once at the start and never again (gone after absent_teammate_cycles), nobody else:
  // the robot inside only holds, whatever the wait.
  const BehaviourConfig config;
  team::TeamConfig mate_config = team_config();
  mate_config.own_slot = 3;
  team::TeamKnowledge mate(mate_config);
  team::SelfObservation mate_self;
  mate_self.position = {90, 100};
  mate.observe(mate_self, now_);
  EXPECT_TRUE(team_.hear(3, mate.outgoing(now_), now_).ok());
  tick({103, 100}, std::nullopt, false, team::Bearing{{100, 100}, 0.0});
  const Tick until = now_ + config.absent_teammate_cycles + config.messenger_wait_cycles + 50;
  int errands = 0;
  while (now_ < until) {
    const Decision d = tick({103, 100}, 0);
    // Until it is gone (absent_teammate_cycles after its news), teammate 3 is looked for ...
    if (d.note.rfind("messenger:", 0) == 0) ++errands;
  }
  // ... from messenger_wait_cycles on: then it is gone and the errand ends.
  EXPECT_GT(errands, 0);
  EXPECT_LE(errands, config.absent_teammate_cycles - config.messenger_wait_cycles + 2);
  const Decision last = tick({103, 100}, 0);
  EXPECT_EQ(last.note.rfind("messenger:", 0), std::string::npos);
}

TEST(Messenger, SwitchedOffTheRobotInsideOnlyHolds) {
  BehaviourConfig off;
  off.messenger_wait_cycles = 0;
  ModeMachine machine(off, 1);
  team::TeamKnowledge team(team_config());
  team::TeamConfig mate_config = team_config();
  mate_config.own_slot = 3;
  team::TeamKnowledge mate(mate_config);
  ArenaFrame arena({28, 14});
  int streak = 0;
  for (Tick now = 1; now <= 400; ++now) {
    team::SelfObservation mate_self;
    mate_self.position = {90, 100};
    mate.observe(mate_self, now);
    ASSERT_TRUE(team.hear(3, mate.outgoing(now), now).ok());
    const std::optional<team::Bearing> sighting =
        now == 1 ? std::optional<team::Bearing>(team::Bearing{{100, 100}, 0.0}) : std::nullopt;
    const std::optional<int> ground = now == 1 ? std::nullopt : std::optional<int>(0);
    streak = ground ? streak + 1 : 0;
    team::SelfObservation self;
    self.position = {103, 100};
    self.mode = machine.mode();
    self.beacon = sighting;
    self.on_ground = ground.has_value();
    team.observe(self, now);
    arena.observe(self.position);
    Perception p{now, 1, true, {self.position, 0.0}, ground, streak, false, false, sighting,
                 navigation::NavStatus::Running, false, "", team, arena};
    const Decision d = machine.step(p);
    EXPECT_EQ(d.note.rfind("messenger:", 0), std::string::npos) << "cycle " << now;
  }
  EXPECT_EQ(machine.mode(), Mode::GroundAccess);
}

// A follower holds its ring spot (ring_radius 1.15, within hold_tolerance 0.15) farther from the centre than
// visit_max_centre_distance (1.15): with a teammate gone, it must still finish there, but not at the edge.
TEST_F(Timeline, FollowerOnItsRingSpotFinishesForAGoneTeammate) {
  const BehaviourConfig config;
  // Long on the ground at the centre without VisitingLed (its own fixes say where the centre is); no
  // teammate has been heard for longer than absent_teammate_cycles.
  for (int i = 0; i < config.absent_teammate_cycles + 50; ++i) visit(machine_, {100, 100}, false);
  ASSERT_EQ(machine_.mode(), Mode::GroundAccess);
  // Deep means within ring_radius + 2 hold tolerances (1.45): 1.48 is the area's edge (whole body inside up to
  // 1.5), not a ring spot.
  for (int i = 0; i < 5; ++i) visit(machine_, {101.48, 100}, true);
  EXPECT_EQ(machine_.mode(), Mode::GroundAccess) << "1.48 from the centre is the area's edge, not a ring spot";
  for (int i = 0; i < 5 && machine_.mode() != Mode::Done; ++i) {
    visit(machine_, {100 + config.ring_radius + 0.15, 100}, true);
  }
  EXPECT_EQ(machine_.mode(), Mode::Done);
}

// The last one in may find the ring spots taken by teammates that have finished and no longer move: on the
// ground at the area's edge for 100 cycles (the ground read every other cycle), it finishes there for a gone
// teammate.
TEST_F(Timeline, RobotKeptAtTheEdgeFinishesForAGoneTeammateAfterAWhile) {
  // Ring spots at 0.8 (deep within 1.15 of the centre): 1.45 from the centre is the edge even when the robot's
  // own fixes there drag the estimated centre towards it.
  BehaviourConfig config;
  config.ring_radius = 0.8;
  config.hold_tolerance = 0.1;
  ModeMachine machine(config, 1);
  // Its own fixes put the centre at (100, 100); no teammate heard for longer than absent_teammate_cycles.
  for (int i = 0; i < config.absent_teammate_cycles + 50; ++i) visit(machine, {100, 100}, false);
  ASSERT_EQ(machine.mode(), Mode::GroundAccess);
  for (int i = 0; i < 99; ++i) visit(machine, {101.45, 100}, true, i % 2 == 0);
  EXPECT_EQ(machine.mode(), Mode::GroundAccess) << "99 cycles at the edge: still trying to get deeper";
  for (int i = 0; i < 3; ++i) visit(machine, {101.45, 100}, true);
  EXPECT_EQ(machine.mode(), Mode::Done);
}

TEST_F(Timeline, LeaderWithTheCentreFromItsOwnFixesHomesOnTheBeaconBearing) {
  // In at the area's edge: the only ground fixes are ours, the single sighting cannot be triangulated.
  Decision d = tick({100, 100}, 0);
  ASSERT_EQ(machine_.mode(), Mode::GroundAccess);
  EXPECT_EQ(d.goal, (Vec2{100, 100})) << "no sighting yet: the centre from the fixes";
  const double north_east = Pi / 4.0;
  d = tick({100, 100}, 0, false, team::Bearing{{100, 100}, north_east});
  EXPECT_GT(distance(d.goal, {100, 100}), 0.3);
  EXPECT_NEAR(angle_of(d.goal - Vec2{100, 100}), north_east, 1e-9) << "the goal lies along the bearing";
  // The sighting is kept for the cycles without one (the beacon is requested every third cycle).
  d = tick({100.1, 100.1}, 0);
  EXPECT_NEAR(angle_of(d.goal - Vec2{100, 100}), north_east, 1e-9);
}

TEST_F(Timeline, ReturningLedStopsEverybodyWithEndLed) {
  tick({103, 100}, 0);
  const Decision d = tick({103, 100}, 0, true);
  EXPECT_EQ(machine_.mode(), Mode::Done);
  EXPECT_TRUE(d.end_led);
  EXPECT_EQ(d.motion, Motion::Stop);
}

TEST_F(Timeline, NoPathInBeaconFoundFallsBackToQuestAndCoolsDown) {
  tick({100, 100}, std::nullopt, false, team::Bearing{{100, 100}, 0.0});
  ASSERT_EQ(machine_.mode(), Mode::BeaconFound);
  // Two cycles of NoPath for the same goal.
  for (int i = 0; i < 2; ++i) {
    team::SelfObservation self;
    self.position = {100, 100};
    self.mode = machine_.mode();
    team_.observe(self, now_);
    Perception p{now_, 1, true, {{100, 100}, 0.0}, std::nullopt, 0, false, false, std::nullopt,
                 navigation::NavStatus::NoPath, false, "circled the obstacle", team_, arena_};
    machine_.step(p);
    ++now_;
  }
  EXPECT_EQ(machine_.mode(), Mode::Quest);
  ASSERT_GE(machine_.transitions().size(), 2U);
  EXPECT_NE(machine_.transitions().back().reason.find("circled the obstacle"), std::string::npos);
  // Still cooling a few cycles later even though the sighting is known.
  tick({100, 100});
  EXPECT_EQ(machine_.mode(), Mode::Quest);
}

}  // namespace
}  // namespace tbots::behaviour
