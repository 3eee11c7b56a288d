#pragma once
// Per-instance seeded random stream (xoshiro256**, seeded by splitmix64) with our own uniform and normal
// routines: std:: distributions differ between standard libraries, these give the same numbers everywhere.
#include <array>
#include <cstdint>
#include <string_view>

namespace tbots {

class Rng {
 public:
  /// A stream fully determined by seed.
  explicit Rng(std::uint64_t seed);
  /// An independent stream for one purpose (e.g. "motor", robot 3) derived from a run seed.
  static Rng derive(std::uint64_t run_seed, std::string_view purpose, std::uint64_t index = 0);

  std::uint64_t next_u64();
  /// Uniform in [0, 1).
  double uniform01();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Normal N(mean, stddev^2) by the polar Box-Muller method (as the official simulator); stddev 0 -> mean.
  double normal(double mean, double stddev);
  /// True with probability p.
  bool bernoulli(double p) { return uniform01() < p; }

 private:
  std::array<std::uint64_t, 4> s_{};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace tbots
