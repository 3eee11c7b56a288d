#include "tbots/navigation/distance_trend.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "tbots/core/rng.hpp"

namespace tbots::navigation {
namespace {

TEST(DistanceTrend, ExactSlopeOfALine) {
  DistanceTrend t({10, 0.01, 3});
  EXPECT_FALSE(t.slope().has_value());
  EXPECT_TRUE(t.decreasing());  // benefit of the doubt while empty
  for (int i = 0; i < 25; ++i) t.add(30.0 - 0.1 * i);
  ASSERT_TRUE(t.slope().has_value());
  EXPECT_NEAR(*t.slope(), -0.1, 1e-12);
  EXPECT_EQ(t.size(), 10);
  EXPECT_TRUE(t.decreasing());
  for (int i = 0; i < 10; ++i) t.add(5.0);
  EXPECT_NEAR(*t.slope(), 0.0, 1e-12);
  EXPECT_FALSE(t.decreasing());
  t.reset();
  EXPECT_EQ(t.size(), 0);
  EXPECT_TRUE(t.decreasing());
}

TEST(DistanceTrend, ConfigValidation) {
  EXPECT_FALSE((DistanceTrendConfig{1, 0.01, 2}).validate().ok());
  EXPECT_FALSE((DistanceTrendConfig{10, 0.01, 11}).validate().ok());
  EXPECT_FALSE((DistanceTrendConfig{10, -1.0, 3}).validate().ok());
  EXPECT_TRUE(DistanceTrendConfig{}.validate().ok());
}

struct Rates {
  double naive_wrong = 0;  // fraction of cycles with the wrong answer
  double regression_wrong = 0;
  int naive_flips = 0;  // answer changes
  int regression_flips = 0;
};

// approach: distance falls 0.1/cycle (truth "decreasing"); else constant distance (truth "not decreasing").
Rates measure(bool approach, int window, double epsilon, std::uint64_t seed) {
  Rng rng(seed);
  DistanceTrend trend({window, epsilon, std::min(6, window)});
  const int cycles = 2000;
  int naive_wrong = 0, reg_wrong = 0, scored = 0;
  Rates r;
  bool last_naive = true, last_reg = true;
  double previous = 0.0;
  for (int t = 0; t < cycles; ++t) {
    const double d = (approach ? 250.0 - 0.1 * t : 20.0) + rng.normal(0.0, 0.5);
    trend.add(d);
    if (t >= window) {
      const bool naive = naive_decreasing(previous, d);
      const bool reg = trend.decreasing();
      naive_wrong += naive != approach;
      reg_wrong += reg != approach;
      r.naive_flips += naive != last_naive;
      r.regression_flips += reg != last_reg;
      last_naive = naive;
      last_reg = reg;
      ++scored;
    }
    previous = d;
  }
  r.naive_wrong = static_cast<double>(naive_wrong) / scored;
  r.regression_wrong = static_cast<double>(reg_wrong) / scored;
  return r;
}

TEST(DistanceTrend, RegressionIsStableWhereTwoSampleComparisonFlips) {
  std::printf("\n  noisy distance (sigma 0.5), 2000 cycles: fraction of wrong answers and answer flips\n");
  std::printf("  %-12s %6s %8s %12s %12s %12s %12s\n", "motion", "n", "eps", "naive wrong", "regr wrong",
              "naive flips", "regr flips");
  for (const bool approach : {true, false}) {
    for (const int n : {10, 15, 20}) {
      const Rates r = measure(approach, n, 0.04, 7);
      std::printf("  %-12s %6d %8.2f %12.3f %12.3f %12d %12d\n", approach ? "approach" : "tangential", n,
                  0.04, r.naive_wrong, r.regression_wrong, r.naive_flips, r.regression_flips);
      EXPECT_GT(r.naive_wrong, 0.3);
      EXPECT_GT(r.naive_flips, 500);
      if (n >= 20) {
        EXPECT_LT(r.regression_wrong, 0.05) << n;
        EXPECT_LT(r.regression_flips, r.naive_flips / 20) << n;
      } else if (n >= 15) {
        EXPECT_LT(r.regression_wrong, 0.10) << n;
        EXPECT_LT(r.regression_flips, r.naive_flips / 5) << n;
      } else {
        EXPECT_LT(r.regression_wrong, 0.25) << n;
      }
    }
  }
}

// Cycles from a real stop (after a long approach) until decreasing() turns false, median over trials.
double stop_latency(int window, double epsilon, double sigma) {
  std::vector<int> latencies;
  for (std::uint64_t trial = 0; trial < 201; ++trial) {
    Rng rng(1000 + trial);
    DistanceTrend trend({window, epsilon, std::min(6, window)});
    for (int t = 0; t < 60; ++t) trend.add(50.0 - 0.1 * t + rng.normal(0.0, sigma));
    int k = 0;
    while (k < 500) {
      trend.add(50.0 - 0.1 * 60 + rng.normal(0.0, sigma));
      ++k;
      if (!trend.decreasing()) break;
    }
    latencies.push_back(k);
  }
  std::nth_element(latencies.begin(), latencies.begin() + 100, latencies.end());
  return latencies[100];
}

TEST(DistanceTrend, StopDetectionLatencyGrowsWithWindow) {
  std::printf(
      "\n  latency (median of 201 trials, cycles) from a stop after approaching at 0.1/cycle, eps 0.04\n");
  std::printf("  %6s %14s %14s %14s\n", "n", "sigma 0", "sigma 0.1", "sigma 0.5");
  std::vector<double> noisy;
  for (const int n : {3, 5, 10, 15, 20, 30}) {
    const double l0 = stop_latency(n, 0.04, 0.0);
    const double l1 = stop_latency(n, 0.04, 0.1);
    const double l5 = stop_latency(n, 0.04, 0.5);
    std::printf("  %6d %14.0f %14.0f %14.0f\n", n, l0, l1, l5);
    noisy.push_back(l1);
  }
  // Monotone up to one cycle of noise, and clearly growing from the shortest to the longest window.
  for (std::size_t i = 1; i < noisy.size(); ++i) EXPECT_GE(noisy[i] + 1.0, noisy[i - 1]);
  EXPECT_GT(noisy.back(), 3.0 * noisy.front());
}

}  // namespace
}  // namespace tbots::navigation
