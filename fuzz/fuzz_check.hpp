#pragma once
// How a fuzz target reports a broken property: the property and the texts involved on stderr, then abort(),
// which libFuzzer turns into a crash artifact. Not assert(): a fuzz target's checks are its whole point and
// must not depend on NDEBUG.
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace tbots::fuzz {

/// The bytes of a fuzz input as text.
inline std::string_view as_text(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Aborts with a message unless holds; first/second are the texts worth seeing (e.g. two encodings).
inline void require(bool holds, const char* property, std::string_view first = {},
                    std::string_view second = {}) {
  if (holds) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", property);
  if (!first.empty()) std::fprintf(stderr, "--- first:\n%.*s\n", static_cast<int>(first.size()), first.data());
  if (!second.empty()) {
    std::fprintf(stderr, "--- second:\n%.*s\n", static_cast<int>(second.size()), second.data());
  }
  std::abort();
}

}  // namespace tbots::fuzz
