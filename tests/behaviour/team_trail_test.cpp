#include "tbots/behaviour/team_trail.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace tbots::behaviour {
namespace {

TEST(TeamTrail, NearMeansARecordedPositionWithinTheRadius) {
  // Quarter units: exact in binary, so "exactly the radius away" is exact.
  TeamTrail trail;
  EXPECT_FALSE(trail.near({0.0, 0.0}, 100.0));  // nothing recorded
  trail.record({840.25, 394.5});
  EXPECT_TRUE(trail.near({843.25, 394.5}, 3.0));  // exactly 3 away
  EXPECT_FALSE(trail.near({843.5, 394.5}, 3.0));  // beyond
  EXPECT_TRUE(trail.near({843.25, 398.5}, 5.0));  // 5 along a diagonal (3, 4)
  EXPECT_FALSE(trail.near({843.25, 398.75}, 5.0));
  EXPECT_TRUE(trail.near({840.25, 394.5}, 0.0));
  EXPECT_FALSE(trail.near({840.25, 394.5}, -1.0));
}

TEST(TeamTrail, KeepsOneSamplePerHalfUnitCell) {
  TeamTrail trail;
  EXPECT_TRUE(trail.record({10.0, 10.0}));
  EXPECT_FALSE(trail.record({10.25, 10.25}));  // the same half-unit cell: the first sample stays
  EXPECT_EQ(trail.size(), 1U);
  EXPECT_TRUE(trail.near({13.0, 10.0}, 3.0));
  EXPECT_FALSE(trail.near({13.25, 10.25}, 3.0));  // 3.0 from the second, farther from the kept one
  trail.record({10.5, 10.0});  // the next cell
  EXPECT_EQ(trail.size(), 2U);
  EXPECT_TRUE(trail.near({13.5, 10.0}, 3.0));
  // Negative coordinates fall into their own cells (floor, not truncation).
  trail.record({-0.25, -0.25});
  trail.record({0.25, 0.25});
  EXPECT_EQ(trail.size(), 4U);
  trail.clear();
  EXPECT_EQ(trail.size(), 0U);
  EXPECT_FALSE(trail.near({10.0, 10.0}, 1.0));
}

TEST(TeamTrail, WideRadiiAndBadNumbers) {
  TeamTrail trail;
  trail.record({5.0, 5.0});
  EXPECT_FALSE(trail.record({std::numeric_limits<double>::quiet_NaN(), 1.0}));  // ignored
  trail.record({std::numeric_limits<double>::infinity(), 1.0});
  EXPECT_EQ(trail.size(), 1U);
  EXPECT_TRUE(trail.near({905.0, 5.0}, 900.0));  // wider than the trail: the samples are looked at
  EXPECT_FALSE(trail.near({906.0, 5.0}, 900.0));
  EXPECT_FALSE(trail.near({std::numeric_limits<double>::quiet_NaN(), 5.0}, 3.0));
}

}  // namespace
}  // namespace tbots::behaviour
