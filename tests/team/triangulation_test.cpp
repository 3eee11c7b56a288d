#include "tbots/team/triangulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tbots/core/angles.hpp"
#include "tbots/core/rng.hpp"

namespace tbots::team {
namespace {

Bearing toward(Vec2 from, Vec2 target, double noise_rad = 0.0) {
  return Bearing{from, angle_of(target - from) + noise_rad};
}

TEST(Triangulation, ExactBearingsGiveTheExactPoint) {
  const Vec2 beacon{512.25, 733.5};
  const std::vector<Bearing> lines{toward({508, 730}, beacon), toward({515, 729}, beacon),
                                   toward({511, 737}, beacon)};
  const auto e = triangulate(lines);
  ASSERT_TRUE(e.ok()) << e.error().message();
  EXPECT_NEAR(e->position.x, beacon.x, 1e-9);
  EXPECT_NEAR(e->position.y, beacon.y, 1e-9);
  EXPECT_NEAR(e->rms_residual, 0.0, 1e-9);
  EXPECT_EQ(e->lines, 3);
  EXPECT_GT(e->spread, 0.3);
}

TEST(Triangulation, PerpendicularPairHasFullSpread) {
  const std::vector<Bearing> lines{{{0, 0}, 0.0}, {{5, -5}, Pi / 2}};
  const auto e = triangulate(lines);
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR(e->position.x, 5.0, 1e-12);
  EXPECT_NEAR(e->position.y, 0.0, 1e-12);
  EXPECT_NEAR(e->spread, 1.0, 1e-12);
}

TEST(Triangulation, RejectsTooFewNearParallelAndBehind) {
  EXPECT_FALSE(triangulate(std::vector<Bearing>{}).ok());
  EXPECT_FALSE(triangulate(std::vector<Bearing>{{{0, 0}, 0.3}}).ok());
  // Two lines 5 degrees apart: below the 15-degree default.
  const Vec2 b{100, 100};
  EXPECT_FALSE(triangulate(std::vector<Bearing>{toward({90, 100}, b), toward({90, 100.9}, b)}).ok());
  // The same pair passes a looser threshold.
  TriangulationConfig loose;
  loose.min_spread = 1e-4;
  EXPECT_TRUE(triangulate(std::vector<Bearing>{toward({90, 100}, b), toward({90, 100.9}, b)}, loose).ok());
  // Exactly parallel.
  EXPECT_FALSE(triangulate(std::vector<Bearing>{{{0, 0}, 0.0}, {{0, 1}, 0.0}}).ok());
  // Lines that cross behind one robot: it looks away from the crossing.
  EXPECT_FALSE(triangulate(std::vector<Bearing>{{{0, 0}, 0.0}, {{10, -5}, Pi / 2 + Pi}}).ok());
}

TEST(Triangulation, NoisyBearingsLandNearTheBeacon) {
  // Beacon sensor noise 2 deg (V22 default) + compass noise 2 deg => about 2.8 deg on an absolute bearing.
  Rng rng(2024);
  const double sigma = deg_to_rad(2.0 * std::sqrt(2.0));
  std::vector<double> errors;
  int rejected = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Vec2 beacon{rng.uniform(20, 1000), rng.uniform(20, 1000)};
    std::vector<Bearing> lines;
    const int n = 2 + trial % 5;
    const double start = rng.uniform(-Pi, Pi);
    for (int i = 0; i < n; ++i) {
      // Places spread around the beacon (a quarter circle for a pair: from opposite sides two bearings
      // lie on one line), 1.5..5 units away (V22 beacon range 5).
      const double span = n == 2 ? Pi / 2 : Pi;
      const double around = start + span * i / (n - 1) + rng.uniform(-0.2, 0.2);
      const Vec2 from = beacon + unit(around) * rng.uniform(1.5, 5.0);
      lines.push_back(toward(from, beacon, rng.normal(0.0, sigma)));
    }
    const auto e = triangulate(lines);
    if (!e) {
      ++rejected;
      continue;
    }
    errors.push_back(distance(e->position, beacon));
  }
  ASSERT_GT(errors.size(), 400U);
  std::sort(errors.begin(), errors.end());
  double mean = 0.0;
  for (const double x : errors) mean += x;
  mean /= static_cast<double>(errors.size());
  const double p95 = errors[errors.size() * 95 / 100];
  RecordProperty("mean_error_x1000", static_cast<int>(mean * 1000));
  RecordProperty("p95_error_x1000", static_cast<int>(p95 * 1000));
  EXPECT_LT(mean, 0.2);
  EXPECT_LT(p95, 0.5);
  EXPECT_EQ(rejected, 0);
}

}  // namespace
}  // namespace tbots::team
