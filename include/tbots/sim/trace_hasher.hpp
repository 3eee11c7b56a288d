#pragma once
// Deterministic FNV-1a hash over values of a trace (bit patterns of doubles, integers, strings): equal traces
// give equal hashes on every platform with IEEE doubles (build with -ffp-contract=off).
#include <bit>
#include <cstdint>
#include <string_view>

namespace tbots::sim {

class TraceHasher {
 public:
  /// Starts from an earlier hash (or the FNV offset basis).
  explicit TraceHasher(std::uint64_t start = 0xcbf29ce484222325ULL) : h_(start) {}

  /// Adds the 8 bytes of v, least significant first.
  void add_u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xFFU;
      h_ *= 0x100000001b3ULL;
    }
  }
  /// Adds an integer (sign-extended to 64 bits).
  void add(std::int64_t v) { add_u64(static_cast<std::uint64_t>(v)); }
  void add(int v) { add(static_cast<std::int64_t>(v)); }
  void add(long long v) { add(static_cast<std::int64_t>(v)); }
  void add(bool v) { add_u64(v ? 1U : 0U); }
  /// Adds the bit pattern of v (so -0.0 and 0.0 differ; NaNs by payload).
  void add(double v) { add_u64(std::bit_cast<std::uint64_t>(v)); }
  /// Adds the length and the bytes of s.
  void add(std::string_view s) {
    add_u64(s.size());
    for (const char c : s) {
      h_ ^= static_cast<unsigned char>(c);
      h_ *= 0x100000001b3ULL;
    }
  }

  [[nodiscard]] std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_;
};

}  // namespace tbots::sim
