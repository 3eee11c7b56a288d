#pragma once
// Is the distance to the goal decreasing? The slope of a least-squares line through the last n samples,
// robust to the per-cycle GPS noise that makes a two-sample comparison flip (t-bots paper, sec. 3).
#include <optional>
#include <vector>

#include "tbots/core/result.hpp"

namespace tbots::navigation {

struct DistanceTrendConfig {
  int window = 20;              ///< samples in the regression (the last n since motion-to-goal started)
  double slope_epsilon = 0.04;  ///< "decreasing" iff slope < -epsilon, units per sample
  int min_samples = 6;          ///< below this the trend is assumed decreasing (benefit of the doubt)
  /// window >= 2, 2 <= min_samples <= window, epsilon >= 0.
  [[nodiscard]] Status validate() const;
};

class DistanceTrend {
 public:
  /// Precondition: config.validate() is ok.
  explicit DistanceTrend(DistanceTrendConfig config = {});
  /// Forget all samples (a new motion-to-goal segment starts).
  void reset();
  /// Append one distance sample (one per cycle).
  void add(double distance);
  /// Least-squares slope over the window, units per sample; nullopt with fewer than 2 samples.
  [[nodiscard]] std::optional<double> slope() const;
  /// slope < -epsilon, or true while fewer than min_samples samples are held.
  [[nodiscard]] bool decreasing() const;
  /// Samples currently held (at most window).
  [[nodiscard]] int size() const { return count_; }
  [[nodiscard]] const DistanceTrendConfig& config() const { return config_; }

 private:
  DistanceTrendConfig config_;
  std::vector<double> ring_;
  int next_ = 0;
  int count_ = 0;
};

/// The naive test the regression replaces: the latest sample is smaller than the previous one.
constexpr bool naive_decreasing(double previous, double latest) {
  return latest < previous;
}

}  // namespace tbots::navigation
