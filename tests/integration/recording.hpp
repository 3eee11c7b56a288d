#pragma once
// Selections from the official recordings (read with the shared JSONL reader of tests/support).
#include <string>
#include <string_view>
#include <vector>

#include "support/jsonl.hpp"

namespace tbots::testing {

using test::RecordedDatagram;

/// Every line of a recording (throws on a bad line, as the shared reader does).
inline std::vector<RecordedDatagram> read_recording(const std::string& path) { return test::read_jsonl(path); }

/// The lines of one robot, in recorded order.
inline std::vector<RecordedDatagram> of_robot(const std::vector<RecordedDatagram>& all, int robot) {
  std::vector<RecordedDatagram> out;
  for (const auto& d : all) {
    if (d.robot == robot) out.push_back(d);
  }
  return out;
}

/// Absolute path of a file of the 2014 cooperative recordings.
inline std::string coop_recording(std::string_view name) {
  return std::string(TBOTS_SHARED_DIR) + "/recordings/official-2014-coop/" + std::string(name);
}

}  // namespace tbots::testing
