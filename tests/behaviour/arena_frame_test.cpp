#include "tbots/behaviour/arena_frame.hpp"

#include <gtest/gtest.h>

namespace tbots::behaviour {
namespace {

TEST(ArenaFrame, NoObservationMeansNoOffsetAndFullUncertainty) {
  const ArenaFrame f({28, 14});
  EXPECT_FALSE(f.extent().has_value());
  EXPECT_EQ(f.offset_uncertainty(), (Vec2{28, 14}));
}

TEST(ArenaFrame, OneCornerPointLeavesTheWholeIntervalOpen) {
  ArenaFrame f({28, 14});
  f.observe(Vec2{840.0, 400.0});
  // offset in [840 - 28, 840] x [400 - 14, 400]
  EXPECT_EQ(f.offset_estimate(), (Vec2{826.0, 393.0}));
  EXPECT_EQ(f.offset_uncertainty(), (Vec2{14.0, 7.0}));
}

TEST(ArenaFrame, OppositeBordersFixTheOffsetExactly) {
  const Vec2 offset{840.19, 394.38};
  ArenaFrame f({28, 14});
  f.observe(offset + Vec2{0.0, 3.0});    // a point of the west border
  f.observe(offset + Vec2{28.0, 10.0});  // a point of the east border
  f.observe(offset + Vec2{5.0, 0.0});    // south
  f.observe(offset + Vec2{9.0, 14.0});   // north
  EXPECT_NEAR(f.offset_estimate().x, offset.x, 1e-9);
  EXPECT_NEAR(f.offset_estimate().y, offset.y, 1e-9);
  EXPECT_NEAR(f.offset_uncertainty().x, 0.0, 1e-9);
  EXPECT_NEAR(f.to_lab(offset + Vec2{3, 4}).x, 3.0, 1e-9);
}

TEST(ArenaFrame, AKnownOffsetIsTheEstimateWithNoUncertainty) {
  ArenaFrame f({28, 14});
  f.observe(Vec2{840.0, 400.0});
  const Vec2 truth{812.5, 391.25};
  f.set_known_offset(truth);
  EXPECT_EQ(f.offset_estimate(), truth);
  EXPECT_EQ(f.offset_uncertainty(), (Vec2{0.0, 0.0}));
  EXPECT_EQ(f.to_gps(Vec2{1.5, 2.0}), (Vec2{814.0, 393.25}));
  f.observe(Vec2{845.0, 402.0});  // later observations change the extent, not the known estimate
  EXPECT_EQ(f.offset_estimate(), truth);
  EXPECT_EQ(f.extent()->max, (Vec2{845.0, 402.0}));
}

TEST(ArenaFrame, TeammateExtentsMerge) {
  ArenaFrame a({28, 14});
  a.observe(Vec2{100, 100});
  ArenaFrame b({28, 14});
  b.observe(Vec2{120, 110});
  a.observe(*b.extent());
  EXPECT_EQ(a.extent()->min, (Vec2{100, 100}));
  EXPECT_EQ(a.extent()->max, (Vec2{120, 110}));
  EXPECT_EQ(a.offset_uncertainty(), (Vec2{4.0, 2.0}));
}

TEST(ArenaFrame, ARobotsBodyIsInside) {
  ArenaFrame f({28, 14});
  f.observe_body(Vec2{100.0, 200.0});
  EXPECT_EQ(f.extent()->min, (Vec2{99.5, 199.5}));
  EXPECT_EQ(f.extent()->max, (Vec2{100.5, 200.5}));
}

// Border hints. The arena's lab origin is at GPS (100, 196): its west border is x = 100, its north y = 210.
// What a robot near the north-west corner has seen: its body at (100.3, 205) and (104, 209.7).
void see_north_west_inside(ArenaFrame& f) {
  f.observe(Vec2{100.3, 205.0});
  f.observe(Vec2{104.0, 209.7});
}
void see_west_border(ArenaFrame& f) {  // faces at x = 100 along y 205..209: 4 units, 9 bins
  for (double y = 205.0; y <= 209.0; y += 0.25) f.observe_wall(Vec2{100.0, y});
}
void see_north_border(ArenaFrame& f) {  // faces at y = 210 along x 100.5..103.5: 3 units, 7 bins
  for (double x = 100.5; x <= 103.5; x += 0.25) f.observe_wall(Vec2{x, 210.0});
}
void see_north_west_corner(ArenaFrame& f) {
  see_north_west_inside(f);
  see_west_border(f);
  see_north_border(f);
  f.settle_hints();
}

TEST(ArenaFrameBorderHints, TwoRunsMeetingAtTheCornerAreTwoBorders) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_corner(f);
  EXPECT_NEAR(f.offset_estimate().x, 100.0, 1e-9);
  EXPECT_NEAR(f.offset_estimate().y, 196.0, 1e-9);
  EXPECT_EQ(f.offset_uncertainty(), (Vec2{0.0, 0.0}));
  EXPECT_NEAR(f.to_lab(Vec2{103.0, 207.0}).x, 3.0, 1e-9);
}

TEST(ArenaFrameBorderHints, ARunWithoutACornerIsNoBorder) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_inside(f);
  see_west_border(f);
  f.settle_hints();
  // x in [104 - 28, 100.3]: the middle.
  EXPECT_NEAR(f.offset_estimate().x, 88.15, 1e-9);
  EXPECT_NEAR(f.offset_uncertainty().x, 12.15, 1e-9);
}

TEST(ArenaFrameBorderHints, RunsShorterThanBorderRunAreNoBorder) {
  ArenaFrame f({28, 14}, 3.5);  // the north run has 7 bins of 0.5: 3.5 units, just enough
  see_north_west_corner(f);
  EXPECT_NEAR(f.offset_estimate().x, 100.0, 1e-9);
  ArenaFrame g({28, 14}, 4.0);  // 7 bins are 3.5 units: too short
  see_north_west_corner(g);
  EXPECT_NEAR(g.offset_estimate().x, 88.15, 1e-9);
  EXPECT_NEAR(g.offset_estimate().y, (209.7 - 14.0 + 205.0) / 2.0, 1e-9);
}

TEST(ArenaFrameBorderHints, ARunThatGrowsAtTheSameEdgeIsMeasuredAgain) {
  ArenaFrame f({28, 14}, 4.0);
  see_north_west_corner(f);  // the north run is 3.5 units: no hint yet
  EXPECT_NEAR(f.offset_estimate().x, 88.15, 1e-9);
  f.settle_hints();  // nothing new: the same answer
  EXPECT_NEAR(f.offset_estimate().x, 88.15, 1e-9);
  // Two more faces along the north border, inside what was seen (the extent and its edges stay): 4 units.
  f.observe_wall(Vec2{103.75, 210.0});
  f.observe_wall(Vec2{104.0, 210.0});
  f.settle_hints();
  EXPECT_NEAR(f.offset_estimate().x, 100.0, 1e-9);
  EXPECT_NEAR(f.offset_estimate().y, 196.0, 1e-9);
}

TEST(ArenaFrameBorderHints, OffWhenBorderRunIsZero) {
  ArenaFrame f({28, 14});
  see_north_west_corner(f);
  EXPECT_NEAR(f.offset_estimate().x, 88.15, 1e-9);
}

TEST(ArenaFrameBorderHints, APointBeyondARunUndoesItsHint) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_corner(f);
  f.observe(Vec2{98.0, 206.0});  // the "west border" was an inner wall: someone is beyond it
  f.settle_hints();
  EXPECT_NEAR(f.offset_estimate().x, (104.0 - 28.0 + 98.0) / 2.0, 1e-9);
  // The north run is still at the edge of what was seen: its hint stays although the corner has moved.
  EXPECT_NEAR(f.offset_estimate().y, 196.0, 1e-9);
  EXPECT_NEAR(f.offset_uncertainty().y, 0.0, 1e-9);
}

TEST(ArenaFrameBorderHints, WhereTeammatesHaveBeenUndoesAHintButNotTheMiddle) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_corner(f);
  // A teammate's extent reaches 1.8 west of the robot's own (1.5 west of the "west border"): an inner wall.
  f.observe_team(Extent{{98.5, 204.0}, {101.0, 206.0}});
  f.settle_hints();
  // The x estimate is the middle of the robot's own interval: its extent is unchanged.
  EXPECT_EQ(f.extent()->min, (Vec2{100.3, 205.0}));
  EXPECT_NEAR(f.offset_estimate().x, (104.0 - 28.0 + 100.3) / 2.0, 1e-9);
  // The north run is still at the edge of what the team has seen (206 < 209.7): its hint stays.
  EXPECT_NEAR(f.offset_estimate().y, 196.0, 1e-9);
  // What the robot passes on is both.
  ASSERT_TRUE(f.team_extent().has_value());
  EXPECT_EQ(f.team_extent()->min, (Vec2{98.5, 204.0}));
  EXPECT_EQ(f.team_extent()->max, (Vec2{104.0, 209.7}));
}

TEST(ArenaFrameBorderHints, ATeammateWithinOneUnitBeyondARunLeavesItsHint) {
  // Pose errors reach a little past a border: 0.9 beyond the robot's own edge (100.3) proves no inner wall.
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_corner(f);
  f.observe_team(Extent{{99.4, 204.0}, {101.0, 206.0}});
  f.settle_hints();
  EXPECT_NEAR(f.offset_estimate().x, 100.0, 1e-9);
  EXPECT_NEAR(f.offset_uncertainty().x, 0.0, 1e-9);
  // With nothing heard the team extent is the robot's own.
  ArenaFrame alone({28, 14}, 2.0);
  see_north_west_corner(alone);
  EXPECT_EQ(alone.team_extent(), alone.extent());
}

TEST(ArenaFrameBorderHints, OfTwoOppositeHintsThatDisagreeTheOlderStays) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_corner(f);
  // Later, an inner wall at x = 110 meets the north border at the east edge of what was seen: it would put the
  // west border at 82.
  f.observe(Vec2{109.8, 209.7});
  for (double y = 205.0; y <= 209.5; y += 0.25) f.observe_wall(Vec2{110.0, y});
  for (double x = 103.5; x <= 109.5; x += 0.25) f.observe_wall(Vec2{x, 210.0});
  f.settle_hints();
  EXPECT_NEAR(f.offset_estimate().x, 100.0, 1e-9);
}

TEST(ArenaFrameBorderHints, TwoOppositeHintsBegunTogetherGiveNoneUntilOneIsUndone) {
  // The west border (x = 100) and an inner wall at x = 110 seen in the same cycle, both meeting the north
  // border: west says offset 100, east 110 - 28 = 82.
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_inside(f);
  f.observe(Vec2{109.8, 209.7});
  see_west_border(f);
  for (double y = 205.0; y <= 209.5; y += 0.25) f.observe_wall(Vec2{110.0, y});
  for (double x = 100.5; x <= 109.5; x += 0.25) f.observe_wall(Vec2{x, 210.0});
  f.settle_hints();
  EXPECT_FALSE(f.hinted(0));  // neither side wins the tie: the middle of x in [109.8 - 28, 100.3]
  EXPECT_NEAR(f.offset_estimate().x, (109.8 - 28.0 + 100.3) / 2.0, 1e-9);
  EXPECT_GT(f.offset_uncertainty().x, 0.0);
  EXPECT_TRUE(f.hinted(1));  // y keeps the north border's
  EXPECT_NEAR(f.offset_estimate().y, 196.0, 1e-9);
  // Mirrored (the team by the east border, the inner wall to its west): no side is preferred, so the same.
  ArenaFrame m({28, 14}, 2.0);
  m.observe(Vec2{127.7, 205.0});
  m.observe(Vec2{124.0, 209.7});
  m.observe(Vec2{118.2, 209.7});
  for (double y = 205.0; y <= 209.0; y += 0.25) m.observe_wall(Vec2{128.0, y});
  for (double y = 205.0; y <= 209.5; y += 0.25) m.observe_wall(Vec2{118.0, y});
  for (double x = 118.5; x <= 127.5; x += 0.25) m.observe_wall(Vec2{x, 210.0});
  m.settle_hints();
  EXPECT_FALSE(m.hinted(0));
  // Something seen beyond the inner wall undoes its hint; the border's stays and gives the estimate.
  f.observe(Vec2{112.0, 207.0});
  f.settle_hints();
  EXPECT_TRUE(f.hinted(0));
  EXPECT_NEAR(f.offset_estimate().x, 100.0, 1e-9);
  m.observe(Vec2{116.0, 207.0});
  m.settle_hints();
  EXPECT_TRUE(m.hinted(0));
  EXPECT_NEAR(m.offset_estimate().x, 100.0, 1e-9);  // the east border at 128: 128 - 28
}

TEST(ArenaFrameBorderHints, ARefutedHintGivesWayToTheOtherSidesOrTheMiddle) {
  ArenaFrame f({28, 14}, 2.0);
  EXPECT_FALSE(f.refute_hint(0));  // no hint: nothing to refute
  see_north_west_corner(f);
  f.observe(Vec2{109.8, 209.7});
  for (double y = 205.0; y <= 209.5; y += 0.25) f.observe_wall(Vec2{110.0, y});
  for (double x = 103.5; x <= 109.5; x += 0.25) f.observe_wall(Vec2{x, 210.0});
  f.settle_hints();
  ASSERT_NEAR(f.offset_estimate().x, 100.0, 1e-9);  // the older (west) hint
  // Say the west one is wrong: the east one (x = 110 as the east border, offset 82) stands.
  EXPECT_TRUE(f.hinted(0));
  EXPECT_TRUE(f.refute_hint(0));
  EXPECT_NEAR(f.offset_estimate().x, 82.0, 1e-9);
  EXPECT_EQ(f.offset_uncertainty().x, 0.0);
  f.settle_hints();  // the west run is still seen: its hint stays refuted
  EXPECT_NEAR(f.offset_estimate().x, 82.0, 1e-9);
  // Refuted too: the middle of x in [109.8 + 0.2 - 28, 100.3], and y keeps its hint.
  EXPECT_TRUE(f.refute_hint(0));
  EXPECT_FALSE(f.hinted(0));
  EXPECT_NEAR(f.offset_estimate().x, (110.0 - 28.0 + 100.0) / 2.0, 0.2);
  EXPECT_GT(f.offset_uncertainty().x, 0.0);
  EXPECT_NEAR(f.offset_estimate().y, 196.0, 1e-9);
  EXPECT_FALSE(f.refute_hint(0));
}

// A robot that has run down the west border (x = 100) from y = 209.5 to 199.5: its body 0.3 off it.
void see_long_west_border(ArenaFrame& f, double door_from, double door_to) {
  for (double y = 199.5; y <= 209.5; y += 0.25) {
    f.observe(Vec2{100.3, y});
    if (y < door_from || y > door_to) f.observe_wall(Vec2{100.0, y});
  }
  f.observe(Vec2{103.0, 205.0});
  f.settle_hints();
}

TEST(ArenaFrameBorderHints, AnUnbrokenStretchOfSingleRunAtOneEdgeIsABorderWithNoCorner) {
  ArenaFrame f({28, 14}, 4.0, 10.0);
  see_long_west_border(f, 0.0, 0.0);  // 10 units of faces, 21 bins
  EXPECT_NEAR(f.offset_estimate().x, 100.0, 1e-9);
  EXPECT_NEAR(f.offset_uncertainty().x, 0.0, 1e-9);
  // No corner, so the other axis keeps the middle: y in [209.5 - 14, 199.5].
  EXPECT_NEAR(f.offset_estimate().y, (209.5 - 14.0 + 199.5) / 2.0, 1e-9);
  // single_run 0 (corners only), or longer than the stretch: the middle, as before.
  ArenaFrame corners_only({28, 14}, 4.0);
  see_long_west_border(corners_only, 0.0, 0.0);
  EXPECT_NEAR(corners_only.offset_estimate().x, (103.0 - 28.0 + 100.3) / 2.0, 1e-9);
  ArenaFrame longer({28, 14}, 4.0, 11.0);
  see_long_west_border(longer, 0.0, 0.0);
  EXPECT_NEAR(longer.offset_estimate().x, (103.0 - 28.0 + 100.3) / 2.0, 1e-9);
}

TEST(ArenaFrameBorderHints, AWallWithADoorIsNoSingleRunBorder) {
  // The same 10 units with no faces from y 203.6 to 205.4 (a door of 2 units): two stretches of about 4.
  ArenaFrame door({28, 14}, 4.0, 10.0);
  see_long_west_border(door, 203.6, 205.4);
  EXPECT_NEAR(door.offset_estimate().x, (103.0 - 28.0 + 100.3) / 2.0, 1e-9);
  // Two missing bins (one unit) break it ...
  ArenaFrame two({28, 14}, 4.0, 10.0);
  see_long_west_border(two, 203.9, 204.9);
  EXPECT_NEAR(two.offset_estimate().x, (103.0 - 28.0 + 100.3) / 2.0, 1e-9);
  // ... one (a face not seen, 0.5 units) does not.
  ArenaFrame gap({28, 14}, 4.0, 10.0);
  see_long_west_border(gap, 203.9, 204.4);  // bin [204, 204.5) holds no face
  EXPECT_NEAR(gap.offset_estimate().x, 100.0, 1e-9);
}

// The team stood at start_x in its first cycle (five robots along y), then saw the west border in four
// clumps of 1.5 units (what robots a unit or two off it see), spread from y 200 to 212 at x = 100.
void see_clumps_from_start(ArenaFrame& f, double start_x) {
  for (double y = 200.5; y <= 211.5; y += 2.75) f.observe_body(Vec2{start_x, y});
  f.settle_hints();
  for (const double from : {200.0, 203.5, 207.0, 210.5}) {
    for (double y = from; y < from + 1.5; y += 0.25) {
      f.observe(Vec2{100.3, y});
      f.observe_wall(Vec2{100.0, y});
    }
  }
  f.settle_hints();
}

TEST(ArenaFrameBorderHints, FacesSpreadAlongTheTeamsStartAreABorderWithNoUnbrokenStretch) {
  ArenaFrame f({28, 14}, 4.0, 7.0, 11.0, 1.5);
  see_clumps_from_start(f, 101.2);  // the start 1.2 from the faces
  EXPECT_NEAR(f.offset_estimate().x, 100.0, 1e-9);
  EXPECT_NEAR(f.offset_uncertainty().x, 0.0, 1e-9);
  EXPECT_TRUE(f.hinted(0));
  EXPECT_FALSE(f.hinted(1));
  // Off (span 0, the old rule alone): no stretch of 7 and no corner, the middle of [101.7 - 28, 100.3].
  ArenaFrame off({28, 14}, 4.0, 7.0);
  see_clumps_from_start(off, 101.2);
  EXPECT_NEAR(off.offset_estimate().x, (101.7 - 28.0 + 100.3) / 2.0, 1e-9);
  // A spread shorter than span_run (bins 200.25 to 211.75: 11.5 < 12): the middle.
  ArenaFrame shorter({28, 14}, 4.0, 7.0, 12.0, 1.5);
  see_clumps_from_start(shorter, 101.2);
  EXPECT_FALSE(shorter.hinted(0));
}

TEST(ArenaFrameBorderHints, FacesSpreadFartherFromTheStartThanTheReachAreNoBorder) {
  // An inner wall with doors three units ahead of the team's start column (our default maze's west room).
  ArenaFrame f({28, 14}, 4.0, 7.0, 11.0, 1.5);
  see_clumps_from_start(f, 103.5);
  EXPECT_FALSE(f.hinted(0));
  EXPECT_NEAR(f.offset_estimate().x, (104.0 - 28.0 + 100.3) / 2.0, 1e-9);
  // The start is what the team stood on in its first cycles: bodies observed later do not move it.
  ArenaFrame later({28, 14}, 4.0, 7.0, 11.0, 1.5);
  for (int k = 0; k < 3; ++k) {
    later.observe_body(Vec2{103.5, 205.0});
    later.settle_hints();
  }
  later.observe_body(Vec2{101.2, 205.0});
  see_clumps_from_start(later, 103.5);
  EXPECT_FALSE(later.hinted(0));
}

// seen_border: where a side's own hint puts its border, if that side's stretch of faces is long enough.
TEST(ArenaFrameBorderHints, ASeenBorderIsTheHintsOwnSideWithALongEnoughStretch) {
  ArenaFrame f({28, 14}, 4.0, 10.0);
  EXPECT_FALSE(f.seen_border(0, true, 0.0));  // nothing seen yet
  see_long_west_border(f, 0.0, 0.0);          // a 10-unit stretch at x = 100
  ASSERT_TRUE(f.seen_border(0, true, 8.0));
  EXPECT_NEAR(*f.seen_border(0, true, 8.0), 100.0, 1e-9);
  EXPECT_NEAR(*f.seen_border(0, true, 10.0), 100.0, 1e-9);
  EXPECT_FALSE(f.seen_border(0, true, 11.0));  // longer than the stretch (21 bins: 10.5)
  EXPECT_FALSE(f.seen_border(0, false, 0.0));  // the east side holds no hint of its own
  EXPECT_FALSE(f.seen_border(1, true, 0.0));   // nor does y (no corner: the middle)
  EXPECT_FALSE(f.seen_border(1, false, 0.0));
  // A refuted hint places no border.
  EXPECT_TRUE(f.refute_hint(0));
  EXPECT_FALSE(f.seen_border(0, true, 0.0));
}

TEST(ArenaFrameBorderHints, ACornersSidesAreSeenBordersOnlyAsLongAsTheirStretches) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_corner(f);  // west faces 4 units long, north 3 units
  ASSERT_TRUE(f.seen_border(0, true, 4.0));
  EXPECT_NEAR(*f.seen_border(0, true, 4.0), 100.0, 1e-9);
  ASSERT_TRUE(f.seen_border(1, false, 3.0));
  EXPECT_NEAR(*f.seen_border(1, false, 3.0), 210.0, 1e-9);  // the offset 196 + the arena's height
  EXPECT_FALSE(f.seen_border(1, false, 4.0));
  EXPECT_FALSE(f.seen_border(0, false, 0.0));
  EXPECT_FALSE(f.seen_border(1, true, 0.0));
  // The diagnostic's true offset places the border where the offset says, on the hint's side.
  f.set_known_offset({99.5, 196.0});
  EXPECT_NEAR(*f.seen_border(0, true, 4.0), 99.5, 1e-9);
}

// A teammate's own hint (share_frame). The robot's own extent: x in [104 - 28, 100.3] = [76, 100.3].
TEST(ArenaFrameTeamHints, ATeammatesHintGivesTheEstimateWhereTheRobotHasNone) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_inside(f);
  f.settle_hints();
  ASSERT_FALSE(f.hinted(0));
  f.adopt_team_hint(0, 99.0);
  EXPECT_TRUE(f.hinted(0));
  EXPECT_NEAR(f.offset_estimate().x, 99.0, 1e-9);
  EXPECT_EQ(f.offset_uncertainty().x, 0.0);
  EXPECT_FALSE(f.own_hint(0)) << "a teammate's hint is not passed on as the robot's own";
  EXPECT_FALSE(f.seen_border(0, true, 0.0)) << "nor does it bound plans: no side of the robot's own";
  EXPECT_FALSE(f.hinted(1));  // only the axis it was given for
  f.adopt_team_hint(0, std::nullopt);
  EXPECT_FALSE(f.hinted(0));
  EXPECT_NEAR(f.offset_estimate().x, (76.0 + 100.3) / 2.0, 1e-9);
}

TEST(ArenaFrameTeamHints, TheRobotsOwnHintComesFirst) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_corner(f);  // its own hints: x 100, y 196
  f.adopt_team_hint(0, 90.0);
  f.adopt_team_hint(1, 195.0);
  EXPECT_NEAR(f.offset_estimate().x, 100.0, 1e-9);
  EXPECT_NEAR(f.offset_estimate().y, 196.0, 1e-9);
  ASSERT_TRUE(f.own_hint(0));
  EXPECT_NEAR(*f.own_hint(0), 100.0, 1e-9);
}

TEST(ArenaFrameTeamHints, AHintTheRobotsOwnViewRulesOutIsIgnoredAndANearOneClamped) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_inside(f);     // x offset feasible in [76, 100.3]
  f.adopt_team_hint(0, 101.0);  // 0.7 beyond what the robot has seen: clamped
  ASSERT_TRUE(f.hinted(0));
  EXPECT_NEAR(f.offset_estimate().x, 100.3, 1e-9);
  f.adopt_team_hint(0, 101.5);  // more than a unit beyond: the robot's body was west of that border
  EXPECT_FALSE(f.hinted(0));
  f.adopt_team_hint(0, 74.5);  // more than a unit below: the arena would not reach x = 104
  EXPECT_FALSE(f.hinted(0));
}

TEST(ArenaFrameTeamHints, ARefutedTeammatesHintIsIgnoredFromThenOn) {
  ArenaFrame f({28, 14}, 2.0);
  see_north_west_inside(f);
  f.adopt_team_hint(0, 90.0);
  EXPECT_TRUE(f.refute_hint(0));
  EXPECT_FALSE(f.hinted(0));
  f.adopt_team_hint(0, 90.6);  // the same border heard again (within a unit)
  EXPECT_FALSE(f.hinted(0));
  f.adopt_team_hint(0, 95.0);  // another one stands
  EXPECT_TRUE(f.hinted(0));
  EXPECT_NEAR(f.offset_estimate().x, 95.0, 1e-9);
}

// An inner wall by the robot's north-east: faces at x = 104.2 (y 205..209) and y = 210 (x 101..104), a corner
// of what it has seen, so its own hints put the east border at 104.2 (x offset 76.2) and the north at 210.
void see_north_east_inner_corner(ArenaFrame& f) {
  for (double y = 205.0; y <= 209.0; y += 0.25) f.observe_wall(Vec2{104.2, y});
  for (double x = 101.0; x <= 104.0; x += 0.25) f.observe_wall(Vec2{x, 210.0});
  f.settle_hints();
}

TEST(ArenaFrameTeamHints, OfATeammatesHintAndTheRobotsOwnThatDisagreeTheOlderHolds) {
  ArenaFrame later_own({28, 14}, 2.0);
  see_north_west_inside(later_own);
  later_own.settle_hints();
  later_own.adopt_team_hint(0, 100.0);  // the west border, heard first
  see_north_east_inner_corner(later_own);
  later_own.adopt_team_hint(0, 100.2);  // heard again: the same border, still the older
  EXPECT_NEAR(later_own.offset_estimate().x, 100.2, 1e-9);
  EXPECT_FALSE(later_own.own_hint(0)) << "its own x hint is not in use: it does not pass it on";
  ASSERT_TRUE(later_own.own_hint(1));
  EXPECT_NEAR(*later_own.own_hint(1), 196.0, 1e-9);
  EXPECT_FALSE(later_own.seen_border(0, false, 0.0)) << "no plan bound from a side not in use";
  // Refuting the teammate's hint leaves the robot's own.
  EXPECT_TRUE(later_own.refute_hint(0));
  EXPECT_NEAR(later_own.offset_estimate().x, 76.2, 1e-9);

  ArenaFrame earlier_own({28, 14}, 2.0);
  see_north_west_inside(earlier_own);
  see_north_east_inner_corner(earlier_own);
  earlier_own.adopt_team_hint(0, 100.0);  // heard after its own began
  EXPECT_NEAR(earlier_own.offset_estimate().x, 76.2, 1e-9);
  ASSERT_TRUE(earlier_own.own_hint(0));
  EXPECT_NEAR(*earlier_own.own_hint(0), 76.2, 1e-9);
}

}  // namespace
}  // namespace tbots::behaviour
