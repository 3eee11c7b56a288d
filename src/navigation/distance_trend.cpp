#include "tbots/navigation/distance_trend.hpp"

#include <cassert>

namespace tbots::navigation {

Status DistanceTrendConfig::validate() const {
  if (window < 2) return Error{"DistanceTrendConfig", "window must be >= 2"};
  if (min_samples < 2 || min_samples > window)
    return Error{"DistanceTrendConfig", "min_samples must be in [2, window]"};
  if (!(slope_epsilon >= 0.0)) return Error{"DistanceTrendConfig", "slope_epsilon must be >= 0"};
  return ok_status();
}

DistanceTrend::DistanceTrend(DistanceTrendConfig config)
    : config_(config), ring_(static_cast<std::size_t>(config.window), 0.0) {
  assert(config_.validate().ok() && "DistanceTrendConfig invalid");
}

void DistanceTrend::reset() {
  next_ = 0;
  count_ = 0;
}

void DistanceTrend::add(double distance) {
  ring_[static_cast<std::size_t>(next_)] = distance;
  next_ = (next_ + 1) % config_.window;
  if (count_ < config_.window) ++count_;
}

std::optional<double> DistanceTrend::slope() const {
  if (count_ < 2) return std::nullopt;
  // Oldest sample first: index i = 0 .. count-1 is the abscissa.
  const int start = (next_ - count_ + config_.window) % config_.window;
  const double mean_i = 0.5 * (count_ - 1);
  double mean_d = 0.0;
  for (int i = 0; i < count_; ++i) mean_d += ring_[static_cast<std::size_t>((start + i) % config_.window)];
  mean_d /= count_;
  double sxy = 0.0;
  double sxx = 0.0;
  for (int i = 0; i < count_; ++i) {
    const double di = i - mean_i;
    sxy += di * (ring_[static_cast<std::size_t>((start + i) % config_.window)] - mean_d);
    sxx += di * di;
  }
  return sxy / sxx;
}

bool DistanceTrend::decreasing() const {
  if (count_ < config_.min_samples) return true;
  return *slope() < -config_.slope_epsilon;
}

}  // namespace tbots::navigation
