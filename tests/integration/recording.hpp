#pragma once
// Reads the official recordings (*.jsonl, one datagram per line; see recordings/*/README.txt). Only the
// fields the link tests need; the JSON of these files is flat, so a small string scanner is enough.
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tbots::testing {

struct RecordedDatagram {
  std::string dir;  ///< "sim->robot" or "robot->sim"
  int robot = 0;
  int port = 0;      ///< simulator-side port
  std::string data;  ///< raw bytes, trailing NUL included
};

/// Decodes the JSON string that starts at text[pos] (the opening quote); latin-1 \uXXXX become bytes.
inline std::optional<std::string> json_string_at(std::string_view text, std::size_t pos) {
  if (pos >= text.size() || text[pos] != '"') return std::nullopt;
  std::string out;
  for (std::size_t i = pos + 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') return out;
    if (c != '\\') {
      out.push_back(c);
      continue;
    }
    if (++i >= text.size()) return std::nullopt;
    switch (text[i]) {
      case 'n':
        out.push_back('\n');
        break;
      case 't':
        out.push_back('\t');
        break;
      case 'r':
        out.push_back('\r');
        break;
      case 'b':
        out.push_back('\b');
        break;
      case 'f':
        out.push_back('\f');
        break;
      case 'u': {
        if (i + 4 >= text.size()) return std::nullopt;
        const unsigned long code = std::stoul(std::string(text.substr(i + 1, 4)), nullptr, 16);
        if (code > 0xFF) return std::nullopt;
        out.push_back(static_cast<char>(code));
        i += 4;
        break;
      }
      default:
        out.push_back(text[i]);
        break;
    }
  }
  return std::nullopt;
}

/// Position of the value of "key" in a flat JSON object line, or npos.
inline std::size_t json_value_pos(std::string_view line, std::string_view key) {
  const std::string needle = "\"" + std::string(key) + "\":";
  std::size_t pos = line.find(needle);
  if (pos == std::string_view::npos) return pos;
  pos += needle.size();
  while (pos < line.size() && line[pos] == ' ') ++pos;
  return pos;
}

/// Every line of a recording; empty if the file cannot be read or a line is not understood.
inline std::vector<RecordedDatagram> read_recording(const std::string& path) {
  std::vector<RecordedDatagram> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    RecordedDatagram d;
    const auto dir = json_string_at(line, json_value_pos(line, "dir"));
    const auto data = json_string_at(line, json_value_pos(line, "data"));
    const auto robot_pos = json_value_pos(line, "robot");
    const auto port_pos = json_value_pos(line, "port");
    if (!dir || !data || robot_pos == std::string::npos || port_pos == std::string::npos) return {};
    d.dir = *dir;
    d.data = *data;
    d.robot = std::stoi(line.substr(robot_pos));
    d.port = std::stoi(line.substr(port_pos));
    out.push_back(std::move(d));
  }
  return out;
}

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
