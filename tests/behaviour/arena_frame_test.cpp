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

}  // namespace
}  // namespace tbots::behaviour
