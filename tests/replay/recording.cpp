#include "recording.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tbots::replay {
namespace {

// The value of attribute `name` in the first element `<tag ...>` at or after `from`.
std::optional<std::string> attribute(const std::string& xml, const std::string& tag, const std::string& name,
                                     std::size_t from = 0) {
  const std::size_t start = xml.find("<" + tag + " ", from);
  if (start == std::string::npos) return std::nullopt;
  const std::size_t end = xml.find('>', start);
  const std::string element = xml.substr(start, end - start);
  const std::string key = " " + name + "=\"";
  const std::size_t at = element.find(key);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t value_start = at + key.size();
  return element.substr(value_start, element.find('"', value_start) - value_start);
}

bool on(const std::optional<std::string>& v) {
  return v && *v == "On";
}

}  // namespace

std::optional<std::string> json_string_field(const std::string& line, const std::string& key) {
  const std::string pattern = "\"" + key + "\": \"";
  std::size_t i = line.find(pattern);
  if (i == std::string::npos) return std::nullopt;
  i += pattern.size();
  std::string out;
  while (i < line.size() && line[i] != '"') {
    char c = line[i++];
    if (c != '\\') {
      out.push_back(c);
      continue;
    }
    const char e = line[i++];
    switch (e) {
      case 'n':
        out.push_back('\n');
        break;
      case 't':
        out.push_back('\t');
        break;
      case 'r':
        out.push_back('\r');
        break;
      case 'u': {
        const unsigned code = static_cast<unsigned>(std::stoul(line.substr(i, 4), nullptr, 16));
        i += 4;
        out.push_back(static_cast<char>(code & 0xFFU));
        break;
      }
      default:
        out.push_back(e);
        break;  // \" \\ \/
    }
  }
  return out;
}

std::optional<std::string> json_raw_field(const std::string& line, const std::string& key) {
  const std::string pattern = "\"" + key + "\": ";
  std::size_t i = line.find(pattern);
  if (i == std::string::npos) return std::nullopt;
  i += pattern.size();
  const std::size_t end = line.find_first_of(",}", i);
  return line.substr(i, end - i);
}

RecordedMeasures parse_measures(const std::string& xml) {
  RecordedMeasures m;
  m.time = std::stol(attribute(xml, "Measures", "Time").value());
  if (const auto v = attribute(xml, "Sensors", "Collision")) m.collision = (*v == "Yes");
  if (const auto v = attribute(xml, "Sensors", "Compass")) m.compass = std::stoi(*v);
  if (const auto v = attribute(xml, "Sensors", "Ground")) m.ground = std::stoi(*v);
  std::size_t from = 0;
  while ((from = xml.find("<IRSensor ", from)) != std::string::npos) {
    const int id = std::stoi(attribute(xml, "IRSensor", "Id", from).value());
    m.ir.at(static_cast<std::size_t>(id)) = std::stod(attribute(xml, "IRSensor", "Value", from).value());
    ++from;
  }
  if (const auto v = attribute(xml, "BeaconSensor", "Value")) {
    m.beacon_present = true;
    if (*v != "NotVisible") m.beacon = std::stoi(*v);
  }
  if (const auto v = attribute(xml, "GPS", "X")) m.gps_x = std::stod(*v);
  if (const auto v = attribute(xml, "GPS", "Y")) m.gps_y = std::stod(*v);
  m.end_led = on(attribute(xml, "Leds", "EndLed"));
  m.returning_led = on(attribute(xml, "Leds", "ReturningLed"));
  m.visiting_led = on(attribute(xml, "Leds", "VisitingLed"));
  m.start = on(attribute(xml, "Buttons", "Start"));
  m.stop = on(attribute(xml, "Buttons", "Stop"));
  return m;
}

MeasuresByRobot read_measures(const std::string& jsonl_path) {
  std::ifstream in(jsonl_path);
  if (!in) throw std::runtime_error("cannot open " + jsonl_path);
  MeasuresByRobot out;
  std::string line;
  while (std::getline(in, line)) {
    if (json_string_field(line, "dir") != "sim->robot") continue;
    const auto data = json_string_field(line, "data");
    if (!data || data->rfind("<Measures", 0) != 0) continue;
    const int robot = std::stoi(json_raw_field(line, "robot").value());
    out[robot].push_back(parse_measures(*data));
  }
  return out;
}

std::vector<MotorCommand> read_commands(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::runtime_error("cannot open " + csv_path);
  std::vector<MotorCommand> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string robot, step, left, right;
    std::getline(ss, robot, ',');
    std::getline(ss, step, ',');
    std::getline(ss, left, ',');
    std::getline(ss, right, ',');
    out.push_back(MotorCommand{std::stoi(robot), std::stoi(step), std::stod(left), std::stod(right)});
  }
  return out;
}

}  // namespace tbots::replay
