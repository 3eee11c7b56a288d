#include "tbots/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tbots {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, DerivedStreamsDiffer) {
  Rng a = Rng::derive(7, "motor", 1);
  Rng b = Rng::derive(7, "motor", 2);
  Rng c = Rng::derive(7, "gps", 1);
  const auto x = a.next_u64();
  EXPECT_NE(x, b.next_u64());
  EXPECT_NE(x, c.next_u64());
  EXPECT_EQ(x, Rng::derive(7, "motor", 1).next_u64());
}

TEST(Rng, UniformInRangeWithMeanHalf) {
  Rng r(1);
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.01);
}

TEST(Rng, NormalMomentsMatch) {
  Rng r(3);
  const int n = 200000;
  double sum = 0.0;
  double sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = r.normal(1.0, 2.0);
    sum += v;
    sq += v * v;
  }
  const double mean = sum / n;
  const double var = sq / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(var), 2.0, 0.02);
}

TEST(Rng, ZeroStddevIsExactMean) {
  Rng r(5);
  EXPECT_EQ(r.normal(0.25, 0.0), 0.25);
}

}  // namespace
}  // namespace tbots
