#pragma once
// Where the shared fact files are (TBOTS_SHARED_DIR), and a skip when they are absent.
#include <filesystem>
#include <string>

namespace tbots::protocol::test {

inline std::filesystem::path shared_dir() {
  return std::filesystem::path(TBOTS_SHARED_DIR);
}
inline std::filesystem::path recordings_dir() {
  return shared_dir() / "recordings";
}
inline std::filesystem::path labs_dir() {
  return shared_dir() / "labs";
}

}  // namespace tbots::protocol::test

/// Skips the current test when a shared folder is missing (the checkout has no ../shared).
#define TBOTS_SKIP_IF_MISSING(path)                                                   \
  do {                                                                                \
    if (!std::filesystem::is_directory(path)) {                                       \
      GTEST_SKIP() << "shared folder " << (path).string() << " is missing; skipping"; \
    }                                                                                 \
  } while (false)
