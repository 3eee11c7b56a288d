#pragma once
// Summary statistics of a competition (pure).
#include <optional>
#include <vector>

namespace tbots::compete {

/// Arithmetic mean; nullopt for no values.
std::optional<double> mean(const std::vector<double>& values);

/// The p-th percentile (p in [0, 100]) with linear interpolation between closest ranks (the "type 7"
/// definition of R and NumPy's default): sorted x, h = (n - 1) p / 100, x[floor h] + (h - floor h) (x[floor h
/// + 1] - x[floor h]). nullopt for no values. Precondition: 0 <= p <= 100.
std::optional<double> percentile(std::vector<double> values, double p);

/// percentile(values, 50): the middle value, or the mean of the two middle values.
std::optional<double> median(std::vector<double> values);

/// a / b; nullopt if either is missing or b <= 0.
std::optional<double> ratio(std::optional<double> a, std::optional<double> b);

}  // namespace tbots::compete
