#pragma once
// The lab files of ../shared/labs (every official maze), for the tests that compare geometry on all of them.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

namespace tbots::sim::testing {

/// Every *lab*.xml under ../shared/labs, sorted; empty if the folder is missing.
inline std::vector<std::filesystem::path> official_lab_files() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = std::filesystem::path(TBOTS_SHARED_DIR) / "labs";
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    std::string file = entry.path().filename().string();
    std::transform(file.begin(), file.end(), file.begin(), [](unsigned char c) { return std::tolower(c); });
    if (entry.is_regular_file() && entry.path().extension() == ".xml" &&
        file.find("lab") != std::string::npos) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace tbots::sim::testing
