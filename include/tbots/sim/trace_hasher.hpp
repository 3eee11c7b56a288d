#pragma once
// Deterministic hash over values of a trace (bit patterns of doubles, integers, strings), FNV-1a style but a
// 64-bit word per step (every step of the world hashes ~2 KB of heard messages): equal traces give equal
// hashes on every platform with IEEE doubles (build with -ffp-contract=off); words are assembled little
// endian whatever the machine.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace tbots::sim {

class TraceHasher {
 public:
  /// Starts from an earlier hash (or the FNV offset basis).
  explicit TraceHasher(std::uint64_t start = 0xcbf29ce484222325ULL) : h_(start) {}

  /// Adds the 64 bits of v.
  void add_u64(std::uint64_t v) {
    h_ = (h_ ^ v) * 0x100000001b3ULL;
    h_ ^= h_ >> 29U;  // the multiply alone moves low bits up only
  }
  /// Adds an integer (sign-extended to 64 bits).
  void add(std::int64_t v) { add_u64(static_cast<std::uint64_t>(v)); }
  void add(int v) { add(static_cast<std::int64_t>(v)); }
  void add(long long v) { add(static_cast<std::int64_t>(v)); }
  void add(bool v) { add_u64(v ? 1U : 0U); }
  /// Adds the bit pattern of v (so -0.0 and 0.0 differ; NaNs by payload).
  void add(double v) { add_u64(std::bit_cast<std::uint64_t>(v)); }
  /// Adds the length and the bytes of s (eight at a time, the last word zero-padded).
  void add(std::string_view s) {
    add_u64(s.size());
    for (std::size_t i = 0; i < s.size(); i += 8) {
      std::uint64_t word = 0;
      if (std::endian::native == std::endian::little && i + 8 <= s.size()) {
        std::memcpy(&word, s.data() + i, 8);
      } else {
        for (std::size_t k = 0; k < 8 && i + k < s.size(); ++k) {
          word |= std::uint64_t{static_cast<unsigned char>(s[i + k])} << (8U * k);
        }
      }
      add_u64(word);
    }
  }

  [[nodiscard]] std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_;
};

}  // namespace tbots::sim
