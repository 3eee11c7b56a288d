#include "tbots/behaviour/ground_fixes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tbots/core/angles.hpp"
#include "tbots/core/rng.hpp"

namespace tbots::behaviour {
namespace {

constexpr double Tol = 1e-9;

TEST(GroundFixes, NoFixesOrAgreeingFixesKeepTheEstimate) {
  GroundFixes fixes;
  const Vec2 estimate{10.0, 5.0};
  EXPECT_TRUE(fixes.correct(estimate) == estimate);
  fixes.add({10.5, 5.0}, true);   // inside, 0.5 from the estimate
  fixes.add({12.0, 5.0}, false);  // outside, 2.0 from it
  EXPECT_TRUE(fixes.correct(estimate) == estimate);
}

TEST(GroundFixes, AnOutsideReadingPushesTheCentreAway) {
  GroundFixes fixes;  // inside radius 1.5, margin 0.1
  const Vec2 estimate{10.0, 5.0};
  fixes.add({9.0, 5.0}, false);  // outside, yet 1.0 from the estimate: the centre is at least 1.4 from it
  const Vec2 c = fixes.correct(estimate);
  EXPECT_NEAR(c.x, 10.4, Tol);
  EXPECT_NEAR(c.y, 5.0, Tol);
}

TEST(GroundFixes, AnInsideReadingPullsTheCentreNear) {
  GroundFixes fixes;
  fixes.add({12.0, 5.0}, true);  // inside, 2.0 from the estimate: the centre is within 1.6 of it
  const Vec2 c = fixes.correct({10.0, 5.0});
  EXPECT_NEAR(c.x, 10.4, Tol);
  EXPECT_NEAR(c.y, 5.0, Tol);
}

TEST(GroundFixes, TheCorrectionIsCapped) {
  GroundFixes fixes(GroundFixesConfig{.max_correction = 0.25});
  fixes.add({9.0, 5.0}, false);
  const Vec2 c = fixes.correct({10.0, 5.0});
  EXPECT_NEAR(c.x, 10.25, Tol);
  EXPECT_NEAR(c.y, 5.0, Tol);
}

// The team's readings round a true centre, exact positions: a centre estimate 0.4 off comes back to about
// the margin (0.1) from the truth, where the fixes stop telling the two apart.
TEST(GroundFixes, ReadingsRoundTheAreaRecoverAnOffEstimate) {
  const Vec2 truth{20.0, 7.0};
  GroundFixes fixes;
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const Vec2 at = truth + unit(rng.uniform(-Pi, Pi)) * rng.uniform(0.5, 2.5);
    fixes.add(at, distance(at, truth) <= 1.5);
  }
  const Vec2 c = fixes.correct({19.72, 6.72});
  EXPECT_LT(distance(c, truth), 0.15);
}

TEST(GroundFixes, CloseFixesMergeAndTheOldestGo) {
  GroundFixes fixes(GroundFixesConfig{.max_fixes = 3});
  fixes.add({0.0, 0.0}, false);
  fixes.add({0.01, 0.0}, false);  // merges with the first
  EXPECT_EQ(fixes.outside_count(), 1U);
  fixes.add({1.0, 0.0}, false);
  fixes.add({2.0, 0.0}, false);
  fixes.add({3.0, 0.0}, false);  // the oldest, at 0.01, goes
  EXPECT_EQ(fixes.outside_count(), 3U);
  EXPECT_EQ(fixes.inside_count(), 0U);
  // Those kept push the centre 1.4 from (1, 0); the dropped one would have pushed it 1.4 from (0.01, 0).
  const Vec2 c = fixes.correct({0.5, 1.0});
  EXPECT_NEAR(distance(c, {1.0, 0.0}), 1.4, Tol);
  EXPECT_LT(distance(c, {0.01, 0.0}), 1.35);
  fixes.clear();
  EXPECT_EQ(fixes.outside_count(), 0U);
}

}  // namespace
}  // namespace tbots::behaviour
