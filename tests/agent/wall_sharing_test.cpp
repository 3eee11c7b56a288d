// WallSharing: which cells of the own map become runs, what a heard run does to a map, what is said when.
#include "tbots/agent/wall_sharing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "tbots/agent/team_brain.hpp"
#include "tbots/team/team_message.hpp"

namespace tbots::agent {
namespace {

using navigation::CellIndex;
using navigation::CellState;
using navigation::OccupancyGrid;

OccupancyGrid grid_at(Vec2 centre) {
  OccupancyGrid g;  // resolution 0.2
  g.initialise(centre);
  return g;
}

// Marks the cells holding the points from a to b (along x or y) as a lasting wall of the own map.
void own_wall(OccupancyGrid& g, Vec2 a, Vec2 b) {
  const CellIndex lo = *g.cell_of(a);
  const CellIndex hi = *g.cell_of(b);
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) g.set_log_odds({x, y}, 3.0F);
  }
}

std::vector<team::WallRun> said(WallSharing& s, const OccupancyGrid& g) {
  const auto runs = s.next(g);
  return {runs.begin(), runs.end()};
}

TEST(WallSharing, AnLShapedWallIsCutIntoTheLongerRunFirst) {
  OccupancyGrid g = grid_at({500.0, 500.0});
  own_wall(g, {500.1, 500.1}, {501.9, 500.1});  // 10 cells along x
  own_wall(g, {500.1, 500.3}, {500.1, 500.9});  // 4 more cells above its left end
  WallSharing s;
  s.scan(g, 100);
  EXPECT_EQ(s.queued(), 2U);
  const auto runs = said(s, g);
  ASSERT_EQ(runs.size(), 2U);
  const Vec2 first_centre = g.centre(*g.cell_of({500.1, 500.1}));
  EXPECT_EQ(runs[0].start, first_centre);
  EXPECT_FALSE(runs[0].along_y);
  EXPECT_NEAR(runs[0].length, 9 * 0.2, 1e-9);
  EXPECT_EQ(runs[1].start, g.centre(*g.cell_of({500.1, 500.3})));
  EXPECT_TRUE(runs[1].along_y);
  EXPECT_NEAR(runs[1].length, 3 * 0.2, 1e-9);
}

TEST(WallSharing, OnlyLastingOwnWallsAreAnnouncedAndEachOnce) {
  OccupancyGrid g = grid_at({500.0, 500.0});
  // One reading of something 0.5 ahead: Occupied cells, but seen once (not persistent): not a wall yet.
  navigation::IrReadings ir{};
  ir[0] = 2.0;
  for (int k = 0; k < 3; ++k) g.update(navigation::Pose2{{500.0, 500.0}, 0.0}, ir, 5);
  ASSERT_GT(g.occupied_count(), 0);
  WallSharing s;
  s.scan(g, 10);
  EXPECT_EQ(s.queued(), 0U);
  own_wall(g, {500.1, 510.1}, {500.9, 510.1});
  s.scan(g, 15);  // within scan_period of the last scan: not looked at yet
  EXPECT_EQ(s.queued(), 0U);
  s.scan(g, 20);
  EXPECT_EQ(s.queued(), 1U);
  s.scan(g, 30);  // already announced
  EXPECT_EQ(s.queued(), 1U);
}

TEST(WallSharing, WithTheTeamsGridAWallSeenAgainSixCyclesLaterIsAnnounced) {
  const navigation::OccupancyGridConfig config = team_grid_config();
  ASSERT_EQ(config.persistence_span, 6);
  navigation::IrReadings ir{};
  ir[0] = 2.0;  // something 0.5 ahead
  for (const Tick again : {Tick{5}, Tick{6}}) {
    OccupancyGrid g(config);
    g.initialise({500.0, 500.0});
    for (int k = 0; k < 3; ++k) g.update(navigation::Pose2{{500.0, 500.0}, 0.0}, ir, 100);
    for (int k = 0; k < 3; ++k) g.update(navigation::Pose2{{500.0, 500.0}, 0.0}, ir, 100 + again);
    ASSERT_GT(g.occupied_count(), 0);
    WallSharing s;
    s.scan(g, 100 + again);
    EXPECT_EQ(s.queued() > 0, again == 6) << "seen again " << again << " cycles later";
  }
}

TEST(WallSharing, ALongWallGoesOutInRunsTheCodecCanCarry) {
  OccupancyGrid g = grid_at({500.0, 500.0});
  own_wall(g, {495.1, 500.1}, {504.9, 500.1});  // 50 cells: 9.8 units
  WallSharing s;
  s.scan(g, 1);
  const auto runs = said(s, g);
  ASSERT_EQ(runs.size(), 2U);
  EXPECT_LE(runs[0].length, team::MaxWallRunLength);
  EXPECT_NEAR(runs[0].length + 0.2 + runs[1].length, 49 * 0.2, 1e-9);
  EXPECT_NEAR(runs[1].start.x, runs[0].end().x + 0.2, 1e-9);
}

TEST(WallSharing, NewRunsFirstThenOlderOnesStillOnTheMapInTurn) {
  OccupancyGrid g = grid_at({500.0, 500.0});
  for (int k = 0; k < 4; ++k) own_wall(g, {500.1, 500.1 + k}, {500.5, 500.1 + k});  // 4 separate runs
  WallSharing s;
  s.scan(g, 1);
  const auto first = said(s, g);
  ASSERT_EQ(first.size(), 3U);
  const auto second = said(s, g);  // the fourth, then two repeats
  ASSERT_EQ(second.size(), 3U);
  EXPECT_NEAR(second[0].start.y, first[0].start.y + 3.0, 1e-9);
  EXPECT_EQ(second[1], first[0]);
  EXPECT_EQ(second[2], first[1]);
  EXPECT_EQ(s.history(), 4U);
  // Our readings cleared the second run: it is dropped when its turn comes, and never said again.
  const CellIndex gone = *g.cell_of(first[1].start);
  for (int x = 0; x < 3; ++x) g.set_log_odds({gone.x + x, gone.y}, -1.0F);
  for (int round = 0; round < 3; ++round) {
    const auto later = said(s, g);
    EXPECT_EQ(later.size(), 3U);
    EXPECT_EQ(std::count(later.begin(), later.end(), first[1]), 0);
  }
  EXPECT_EQ(s.history(), 3U);
}

TEST(WallSharing, AHeardRunMarksEveryCellItCrossesOnAnotherLattice) {
  OccupancyGrid a = grid_at({500.0, 500.0});
  OccupancyGrid b = grid_at({500.07, 499.93});  // another robot: its cells are shifted
  own_wall(a, {500.1, 501.1}, {502.5, 501.1});
  WallSharing sa;
  sa.scan(a, 1);
  const auto runs = said(sa, a);
  ASSERT_EQ(runs.size(), 1U);
  team::TeamMessage m;
  m.walls = runs;
  const auto heard = team::decode(team::encode(m));
  ASSERT_TRUE(heard.ok());
  WallSharing sb;
  sb.apply(b, heard->walls[0]);
  const team::WallRun& run = heard->walls[0];
  for (double s = 0.0; s <= run.length; s += 0.05) {
    EXPECT_EQ(b.state_at(run.start + Vec2{s, 0.0}), CellState::Occupied) << "at " << s;
  }
  EXPECT_EQ(b.occupied_count(), 13);  // 2.4 units of run, shifted 0.07: 13 cells of 0.2
  // What b heard is not b's to announce, though it is Occupied and persistent on b's map now.
  sb.scan(b, 1);
  EXPECT_EQ(sb.queued(), 0U);
}

TEST(WallSharing, OurOwnFreeReadingsOutweighAHeardRun) {
  OccupancyGrid g = grid_at({500.0, 500.0});
  const CellIndex free_cell = *g.cell_of({500.3, 500.1});
  g.set_log_odds(free_cell, -2.0F);
  WallSharing s;
  s.apply(g, team::WallRun{{500.1, 500.1}, false, 0.4});
  EXPECT_EQ(g.state_at({500.1, 500.1}), CellState::Occupied);
  EXPECT_EQ(g.state(free_cell), CellState::Unknown);  // -2 + 2: no longer Free, not a wall
  EXPECT_EQ(g.state_at({500.5, 500.1}), CellState::Occupied);
  EXPECT_FLOAT_EQ(g.log_odds(*g.cell_of({500.1, 500.1})), 1.5F);
  // Our readings then clear a cell; the teammate repeats the run: it is not marked again.
  g.set_log_odds(*g.cell_of({500.1, 500.1}), -1.0F);
  s.apply(g, team::WallRun{{500.1, 500.1}, false, 0.4});
  EXPECT_EQ(g.state_at({500.1, 500.1}), CellState::Free);
  s.apply(g, team::WallRun{{500.1, 500.1}, true, 0.4});  // another run over the same cell is news
  EXPECT_FLOAT_EQ(g.log_odds(*g.cell_of({500.1, 500.1})), 1.0F);  // -1 + 2
}

TEST(WallSharing, OffItSaysNothingAndMarksNothing) {
  OccupancyGrid g = grid_at({500.0, 500.0});
  own_wall(g, {500.1, 500.1}, {500.9, 500.1});
  WallSharingConfig off;
  off.enabled = false;
  WallSharing s(off);
  s.scan(g, 1);
  EXPECT_TRUE(s.next(g).empty());
  const int before = g.occupied_count();
  s.apply(g, team::WallRun{{498.1, 498.1}, true, 2.0});
  EXPECT_EQ(g.occupied_count(), before);
}

TEST(WallSharing, ConfigRanges) {
  EXPECT_TRUE(WallSharingConfig{}.validate().ok());
  WallSharingConfig c;
  c.scan_period = 0;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.heard_level = 0.0F;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.heard_step = -1.0F;
  EXPECT_FALSE(c.validate().ok());
}

}  // namespace
}  // namespace tbots::agent
