#include "sim_server/outputs.hpp"

#include <array>
#include <ctime>
#include <stdexcept>
#include <utility>

#include "tbots/core/angles.hpp"
#include "tbots/sim_server/json_writer.hpp"

namespace tbots::sim_server::detail {
namespace {

const char* on_off(bool b) { return b ? "On" : "Off"; }

const char* event_kind(sim::EventKind kind) {
  switch (kind) {
    case sim::EventKind::CollisionStarted: return "CollisionStarted";
    case sim::EventKind::StateChanged: return "StateChanged";
    case sim::EventKind::SimStateChanged: return "SimStateChanged";
    case sim::EventKind::Said: return "Said";
    case sim::EventKind::RequestRefused: return "RequestRefused";
    case sim::EventKind::UnknownSensor: return "UnknownSensor";
  }
  return "?";
}

// The official log's Measures: every sensor the frame holds, Sensors attributes in the order Compass,
// Collision, Ground (cbrobot.cpp Log), no messages, no score.
void append_log_measures(std::string& out, const sim::SensorFrame& f, const sim::Leds& leds, sim::Buttons buttons) {
  out += "<Measures Time=\"" + std::to_string(f.time) + "\">\n\t<Sensors";
  if (f.compass_deg) out += " Compass=\"" + format_g(*f.compass_deg) + "\"";
  if (f.collision) out += std::string(" Collision=\"") + (*f.collision ? "Yes" : "No") + "\"";
  if (f.ground) out += " Ground=\"" + std::to_string(*f.ground) + "\"";
  out += ">\n";
  for (std::size_t i = 0; i < f.ir.size(); ++i) {
    if (f.ir[i]) out += "\t\t<IRSensor Id=\"" + std::to_string(i) + "\" Value=\"" + format_g(*f.ir[i]) + "\"/>\n";
  }
  for (const sim::BeaconFrame& b : f.beacons) {
    out += "\t\t<BeaconSensor Id=\"" + std::to_string(b.id) + "\" Value=\"" +
           (b.value_deg ? format_g(*b.value_deg) : std::string("NotVisible")) + "\"/>\n";
  }
  if (f.gps) out += "\t\t<GPS X=\"" + format_g(f.gps->x) + "\" Y=\"" + format_g(f.gps->y) + "\" />\n";
  out += "\t</Sensors>\n";
  out += std::string("\t<Leds EndLed=\"") + on_off(leds.end) + "\" ReturningLed=\"" + on_off(leds.returning) +
         "\" VisitingLed=\"" + on_off(leds.visiting) + "\"/>\n";
  out += std::string("\t<Buttons Start=\"") + on_off(buttons.start) + "\" Stop=\"" + on_off(buttons.stop) + "\"/>\n";
  out += "</Measures>\n";
}

}  // namespace

std::string format_g(double v) {
  std::array<char, 64> buf{};
  const int n = std::snprintf(buf.data(), buf.size(), "%g", v);
  return std::string(buf.data(), n > 0 ? static_cast<std::size_t>(n) : 0U);
}

std::string log_header(std::string_view date, std::string_view reply_text, std::string_view lab_xml,
                       std::string_view grid_xml) {
  std::string out = "<Log Date=\"" + std::string(date) + "\" >\n";
  // The log holds the Reply's Parameters element as it is (its first line without the Reply's indent).
  const std::size_t begin = reply_text.find("<Parameters");
  const std::size_t end = begin == std::string_view::npos ? begin : reply_text.find("/>", begin);
  if (end != std::string_view::npos) {
    out += reply_text.substr(begin, end + 2 - begin);
    out += "\n";
  }
  out += lab_xml;
  if (!lab_xml.empty() && lab_xml.back() != '\n') out += "\n";
  out += grid_xml;
  if (!grid_xml.empty() && grid_xml.back() != '\n') out += "\n";
  return out;
}

std::string log_record(Tick time, const std::vector<LogRobot>& robots, sim::Buttons buttons) {
  std::string out = "<LogInfo Time=\"" + std::to_string(time) + "\">\n";
  for (const LogRobot& r : robots) {
    const sim::RobotStatus& s = r.status;
    out += "\t<Robot Name=\"" + s.name + "\" Id=\"" + std::to_string(s.slot) + "\" State=\"" +
           sim::to_string(s.state) + "\">\n";
    out += "\t\t<Pos X=\"" + format_g(s.pose.position.x) + "\" Y=\"" + format_g(s.pose.position.y) + "\" Dir=\"" +
           format_g(rad_to_deg(s.pose.heading_rad)) + "\"/>\n";
    out += "\t\t<Scores Score=\"" + std::to_string(s.score.score) + "\" ArrivalTime=\"" +
           std::to_string(s.score.arrival_time) + "\" ReturningTime=\"" + std::to_string(s.score.returning_time) +
           "\" Collisions=\"" + std::to_string(s.score.collisions) + "\" Collision=\"" +
           (s.score.collision ? "True" : "False") + "\" VisitedMask=\"" + s.score.visited_mask + "\"/>\n";
    if (r.action && r.action->any()) {
      const ActionRecord& a = *r.action;
      out += "\t\t<Action";
      if (a.left) out += " LeftMotor=\"" + format_g(*a.left) + "\"";
      if (a.right) out += " RightMotor=\"" + format_g(*a.right) + "\"";
      if (a.end_led) out += std::string(" EndLed=\"") + on_off(*a.end_led) + "\"";
      if (a.returning_led) out += std::string(" ReturningLed=\"") + on_off(*a.returning_led) + "\"";
      if (a.visiting_led) out += std::string(" VisitingLed=\"") + on_off(*a.visiting_led) + "\"";
      out += " />\n";
    }
    if (r.frame) append_log_measures(out, *r.frame, r.leds, buttons);
    out += "\t</Robot>\n";
  }
  out += "</LogInfo>\n";
  return out;
}

std::string log_date_now() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  std::array<char, 64> buf{};
  const std::size_t n = std::strftime(buf.data(), buf.size(), "%a %b %e %H:%M:%S %Y", &local);
  return std::string(buf.data(), n);
}

OutputFile::OutputFile(const std::string& path) : file_(std::fopen(path.c_str(), "wb")) {
  if (file_ == nullptr) throw std::runtime_error("cannot open " + path + " for writing");
}

OutputFile::~OutputFile() { close(); }

OutputFile::OutputFile(OutputFile&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)), failed_(other.failed_) {}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    close();
    file_ = std::exchange(other.file_, nullptr);
    failed_ = other.failed_;
  }
  return *this;
}

void OutputFile::write(std::string_view text) {
  if (file_ == nullptr) return;
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) failed_ = true;
}

bool OutputFile::close() {
  if (file_ == nullptr) return !failed_;
  if (std::fclose(file_) != 0) failed_ = true;
  file_ = nullptr;
  return !failed_;
}

std::string trace_line(std::uint64_t cycle, Tick time, sim::SimState sim_state,
                       const std::vector<TraceRobot>& robots, const std::vector<sim::Event>& events,
                       const std::vector<ServerEvent>& server_events) {
  JsonWriter w;
  w.begin_object();
  w.key("cycle").value(static_cast<unsigned long long>(cycle));
  w.key("time").value(time);
  w.key("sim_state").value(sim::to_string(sim_state));
  w.key("robots").begin_array();
  for (const TraceRobot& r : robots) {
    const sim::RobotStatus& s = r.status;
    w.begin_object();
    w.key("slot").value(s.slot);
    w.key("name").value(s.name);
    w.key("x").value(s.pose.position.x);
    w.key("y").value(s.pose.position.y);
    w.key("dir_deg").value(rad_to_deg(s.pose.heading_rad));
    w.key("state").value(sim::to_string(s.state));
    w.key("leds").begin_object();
    w.key("end").value(s.leds.end);
    w.key("returning").value(s.leds.returning);
    w.key("visiting").value(s.leds.visiting);
    w.end_object();
    w.key("collision").value(s.score.collision);
    w.key("collisions").value(s.score.collisions);
    w.key("score").value(s.score.score);
    w.key("said").value(r.said);
    w.key("ground").value(r.ground);
    w.end_object();
  }
  w.end_array();
  w.key("events").begin_array();
  for (const sim::Event& e : events) {
    w.begin_object();
    w.key("kind").value(event_kind(e.kind));
    switch (e.kind) {
      case sim::EventKind::CollisionStarted:
        w.key("slot").value(e.slot);
        w.key("wall").value(e.wall);
        w.key("robot").value(e.robot);
        break;
      case sim::EventKind::StateChanged:
        w.key("slot").value(e.slot);
        w.key("from").value(sim::to_string(e.from));
        w.key("to").value(sim::to_string(e.to));
        break;
      case sim::EventKind::SimStateChanged:
        w.key("from").value(sim::to_string(e.sim_from));
        w.key("to").value(sim::to_string(e.sim_to));
        break;
      case sim::EventKind::Said:
        w.key("slot").value(e.slot);
        w.key("text").value(e.text);
        break;
      case sim::EventKind::RequestRefused:
      case sim::EventKind::UnknownSensor:
        w.key("slot").value(e.slot);
        w.key("sensor").value(e.text);
        break;
    }
    w.end_object();
  }
  for (const ServerEvent& e : server_events) {
    w.begin_object();
    w.key("kind").value(e.kind);
    w.key("slot").value(e.slot);
    w.key("text").value(e.text);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.take() + "\n";
}

}  // namespace tbots::sim_server::detail
