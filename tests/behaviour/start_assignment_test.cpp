#include "tbots/behaviour/start_assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace tbots::behaviour {
namespace {

// The default tour 1-2-5-6-3-2-5-4-1 and start indices 0 2 4 3 7: slots 1..5 first head for key points
// 1, 5, 3, 6, 4 (top left, bottom middle, top right, bottom right, bottom left).
int first_key_point(const BehaviourConfig& c, int index) {
  return c.quest_sequence[static_cast<std::size_t>(index)];
}

TEST(StartAssignment, TopRobotsTakeTheTopKeyPointsAndEastRobotsTheEastOnes) {
  const BehaviourConfig c;
  // A column of five robots by the west border (GPS frame: any offset), slot 1 at the bottom.
  const Vec2 o{700.0, 400.0};
  const std::vector<Vec2> starts{o + Vec2{2, 1}, o + Vec2{2, 3}, o + Vec2{2, 5}, o + Vec2{2, 7},
                                 o + Vec2{2, 9}};
  const std::vector<int> idx = start_indices_by_position(starts, c);
  ASSERT_EQ(idx.size(), 5U);
  std::vector<int> keys;
  for (const int i : idx) keys.push_back(first_key_point(c, i));
  // The two top robots take the top key points (1, 3), the three below the bottom ones (4, 5, 6).
  EXPECT_TRUE((keys[3] == 1 || keys[3] == 3) && (keys[4] == 1 || keys[4] == 3)) << keys[3] << " " << keys[4];
  for (int k = 0; k < 3; ++k) EXPECT_GE(keys[static_cast<std::size_t>(k)], 4) << "slot " << k + 1;
  // The same set of start indices, each once.
  std::vector<int> sorted = idx;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{0, 2, 3, 4, 7}));
}

TEST(StartAssignment, AMirroredTeamGetsTheMirroredKeyPoints) {
  const BehaviourConfig c;
  const std::vector<Vec2> starts{
      {3.4, 7.0}, {3.5, 4.0}, {2.0, 8.5}, {3.5, 10.0}, {2.0, 5.5}};  // a contest grid
  std::vector<Vec2> mirrored;
  for (const Vec2 s : starts) mirrored.push_back({28.0 - s.x, s.y});  // the set 1 3 4 5 6 is symmetric in x
  const std::vector<int> a = start_indices_by_position(starts, c);
  const std::vector<int> b = start_indices_by_position(mirrored, c);
  ASSERT_EQ(a.size(), 5U);
  ASSERT_EQ(b.size(), 5U);
  const auto flip = [](int key) { return key == 1 ? 3 : key == 3 ? 1 : key == 4 ? 6 : key == 6 ? 4 : key; };
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(first_key_point(c, b[k]), flip(first_key_point(c, a[k]))) << "slot " << k + 1;
  }
}

TEST(StartAssignment, ATieKeepsTheConfiguredOrderAndTheResultDoesNotDependOnTheOffset) {
  const BehaviourConfig c;
  // All five on one spot: every permutation costs the same, so the configured order stays.
  const std::vector<Vec2> same(5, Vec2{10.0, 7.0});
  EXPECT_EQ(start_indices_by_position(same, c), (std::vector<int>{0, 2, 4, 3, 7}));
  const std::vector<Vec2> starts{{3.4, 7.0}, {3.5, 4.0}, {2.0, 8.5}, {3.5, 10.0}, {2.0, 5.5}};
  std::vector<Vec2> shifted;
  for (const Vec2 s : starts) shifted.push_back(s + Vec2{812.0, 391.0});
  EXPECT_EQ(start_indices_by_position(starts, c), start_indices_by_position(shifted, c));
}

TEST(StartAssignment, APartOfTheTeamSharesOutTheStartsOfItsOwnSlots) {
  const BehaviourConfig c;
  // Slots 1 and 2 (configured key points 1, top left, and 5, bottom middle), slot 1 below slot 2: swapped.
  const std::vector<Vec2> below_above{{5, 2}, {5, 12}};
  EXPECT_EQ(start_indices_by_position(below_above, std::vector<int>{1, 2}, c), (std::vector<int>{2, 0}));
  // Slots 2 and 4 (key points 5 and 6): only their indices, 2 and 3, whoever stands where.
  for (const std::vector<Vec2>& starts :
       {std::vector<Vec2>{{5, 2}, {20, 2}}, std::vector<Vec2>{{20, 2}, {5, 2}},
        std::vector<Vec2>{{5, 12}, {5, 2}}}) {
    std::vector<int> idx = start_indices_by_position(starts, std::vector<int>{2, 4}, c);
    std::sort(idx.begin(), idx.end());
    EXPECT_EQ(idx, (std::vector<int>{2, 3}));
  }
  // East of its teammate, slot 4 takes the east one (key point 6, index 3), slot 2 the middle one.
  EXPECT_EQ(start_indices_by_position(std::vector<Vec2>{{5, 2}, {20, 2}}, std::vector<int>{2, 4}, c),
            (std::vector<int>{2, 3}));
  EXPECT_EQ(start_indices_by_position(std::vector<Vec2>{{20, 2}, {5, 2}}, std::vector<int>{2, 4}, c),
            (std::vector<int>{3, 2}));
  // The whole team by slot order is the plain call.
  const std::vector<Vec2> grid{{3.4, 7.0}, {3.5, 4.0}, {2.0, 8.5}, {3.5, 10.0}, {2.0, 5.5}};
  EXPECT_EQ(start_indices_by_position(grid, std::vector<int>{1, 2, 3, 4, 5}, c),
            start_indices_by_position(grid, c));
  EXPECT_TRUE(start_indices_by_position(grid, std::vector<int>{1, 2}, c).empty());  // sizes differ
}

TEST(StartAssignment, APartSharesOutTheWholeTeamsStartsAndLeavesTheRestToTheRobotsNotHeard) {
  const BehaviourConfig c;
  // 2014 m1 mirrored north to south: the north robot (slot 2) hears slots 1 (middle) and 5 (north, west of
  // it). Their own starts are key points 1, 5 and 4: slot 2 took one of them and nobody key point 3.
  const Vec2 o{500.0, 300.0};
  const std::vector<Vec2> team{o + Vec2{3.4, 7.0}, o + Vec2{3.5, 12.48}, o + Vec2{2.0, 3.0},
                               o + Vec2{3.5, 1.5}, o + Vec2{2.0, 11.0}};
  const std::vector<Vec2> part{team[0], team[1], team[4]};
  const std::vector<int> slots{1, 2, 5};
  EXPECT_EQ(start_indices_by_position(part, slots, c), (std::vector<int>{2, 0, 7}));
  // From the whole team's: the north pair takes the north key points, 3 to the east one, 1 to the west one.
  Extent where{team[0], team[0]};
  for (const Vec2 s : team) where.include(s);
  const std::vector<int> idx = start_indices_from_team(part, slots, 5, where, c);
  EXPECT_EQ(idx, (std::vector<int>{2, 4, 0}));
  EXPECT_EQ(first_key_point(c, idx[1]), 3);
  EXPECT_EQ(first_key_point(c, idx[2]), 1);
}

TEST(StartAssignment, APartLaysTheKeyPointsOutAroundWhereTheTeamIsKnownToBe) {
  const BehaviourConfig c;
  // Two robots of five at the south end of a team standing from y 1.5 to 12.5: around their own middle
  // (y 3) the one at y 4.5 is north and takes key point 1; around the team's, both take south key points.
  const std::vector<Vec2> part{{3.5, 1.5}, {2.0, 4.5}};
  const std::vector<int> slots{1, 3};
  std::vector<int> keys;
  for (const int i : start_indices_from_team(part, slots, 5, std::nullopt, c))
    keys.push_back(first_key_point(c, i));
  EXPECT_EQ(keys, (std::vector<int>{5, 1}));
  keys.clear();
  const Extent team{{2.0, 1.5}, {3.5, 12.5}};
  for (const int i : start_indices_from_team(part, slots, 5, team, c)) keys.push_back(first_key_point(c, i));
  EXPECT_EQ(keys, (std::vector<int>{5, 4}));
}

TEST(StartAssignment, TheWholeTeamFromTheTeamIsThePlainCallAndBadSizesGiveNothing) {
  const BehaviourConfig c;
  const std::vector<Vec2> grid{{3.4, 7.0}, {3.5, 4.0}, {2.0, 8.5}, {3.5, 10.0}, {2.0, 5.5}};
  const std::vector<int> all{1, 2, 3, 4, 5};
  EXPECT_EQ(start_indices_from_team(grid, all, 5, std::nullopt, c), start_indices_by_position(grid, c));
  const std::vector<Vec2> two{{3.4, 7.0}, {3.5, 4.0}};
  EXPECT_TRUE(
      start_indices_from_team(two, std::vector<int>{1, 2}, 1, std::nullopt, c).empty());  // team < part
  EXPECT_TRUE(start_indices_from_team(two, std::vector<int>{1, 2}, 9, std::nullopt, c).empty());  // over 8
  EXPECT_TRUE(start_indices_from_team(two, std::vector<int>{1}, 5, std::nullopt, c).empty());  // sizes differ
  // Each index once, from the team's.
  std::vector<int> idx = start_indices_from_team(two, std::vector<int>{4, 5}, 5, std::nullopt, c);
  ASSERT_EQ(idx.size(), 2U);
  EXPECT_NE(idx[0], idx[1]);
}

TEST(StartAssignment, TooFewOrTooManyRobotsGiveNothing) {
  const BehaviourConfig c;
  EXPECT_TRUE(start_indices_by_position(std::vector<Vec2>{{1, 1}}, c).empty());
  EXPECT_TRUE(start_indices_by_position(std::vector<Vec2>(9, Vec2{1, 1}), c).empty());
  EXPECT_EQ(start_indices_by_position(std::vector<Vec2>{{1, 1}, {1, 13}}, c).size(), 2U);
}

}  // namespace
}  // namespace tbots::behaviour
