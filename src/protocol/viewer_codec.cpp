// Viewer commands, robot status lines and the Lab / Grid answers (PROTOCOL.md 1.7, 8.5).
#include <climits>

#include "protocol/number_format.hpp"
#include "protocol/xml_access.hpp"
#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/viewer.hpp"

namespace tbots::protocol {
namespace {

using detail::format_g;
using detail::Locator;

// The official viewer socket reads into a 64-byte buffer.
constexpr std::size_t MaxViewerCommandBytes = 63;

Status no_content(pugi::xml_node node, const Locator& locator) {
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_element) return locator.error(child, {}, "not allowed here");
    if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(node, {}, "unexpected text");
    }
  }
  return ok_status();
}

std::string quote(const std::string& v) {
  return "\"" + v + "\"";
}

}  // namespace

Result<ViewerCommand> decode_viewer_command(std::string_view datagram) {
  const Locator locator;
  pugi::xml_document doc;
  const Status parsed = detail::parse_document(doc, strip_nuls(datagram.substr(0, MaxViewerCommandBytes)),
                                               pugi::parse_default, locator);
  if (!parsed.ok()) return parsed.error();
  const pugi::xml_node root = detail::root_element(doc);
  const Status empty = no_content(root, locator);
  if (!empty.ok()) return empty.error();
  const std::string_view name = root.name();
  ViewerCommand c;
  if (name == "Start") {
    c.kind = ViewerCommandKind::Start;
  } else if (name == "Stop") {
    c.kind = ViewerCommandKind::Stop;
  } else if (name == "LabReq") {
    c.kind = ViewerCommandKind::LabRequest;
  } else if (name == "GridReq") {
    c.kind = ViewerCommandKind::GridRequest;
  } else if (name == "Robot") {
    auto removed = detail::required_string(root, "Removed", locator);
    if (!removed.ok()) return removed.error();
    if (*removed != "Yes") return locator.error(root, "Removed", "expected Yes, got '" + *removed + "'");
    auto id = detail::required_integer(root, "Id", 1, INT_MAX, locator);
    if (!id.ok()) return id.error();
    c.kind = ViewerCommandKind::RemoveRobot;
    c.robot_id = static_cast<int>(*id);
  } else {
    return locator.error(root, {}, "unknown viewer command '" + std::string(name) + "'");
  }
  return c;
}

std::string encode_viewer_command(const ViewerCommand& command) {
  switch (command.kind) {
    case ViewerCommandKind::Start:
      return "<Start/>";
    case ViewerCommandKind::Stop:
      return "<Stop/>";
    case ViewerCommandKind::LabRequest:
      return "<LabReq/>";
    case ViewerCommandKind::GridRequest:
      return "<GridReq/>";
    case ViewerCommandKind::RemoveRobot:
      return "<Robot Id=\"" + std::to_string(command.robot_id) + "\" Removed=\"Yes\"/>";
  }
  return {};
}

std::string encode_robot_status(const RobotStatus& s) {
  std::string out = "<Robot";
  out += " Name=" + quote(detail::escape_attribute(s.name));
  out += " Id=" + quote(std::to_string(s.id));
  out += " Time=" + quote(std::to_string(s.time));
  out += " Score=" + quote(std::to_string(s.score));
  out += " ArrivalTime=" + quote(std::to_string(s.arrival_time));
  out += " ReturningTime=" + quote(std::to_string(s.returning_time));
  out += " Collisions=" + quote(std::to_string(s.collisions));
  out += " Collision=" + quote(s.collision ? "True" : "False");
  out += " VisitedMask=" + quote(s.visited_mask);
  out += " State=" + quote(detail::escape_attribute(s.state)) + ">\n";
  out += "\t<Position X=" + quote(format_g(s.x)) + " Y=" + quote(format_g(s.y)) +
         " Dir=" + quote(format_g(s.dir_deg)) + "/>\n";
  out += "</Robot>\n";
  return out;
}

Result<RobotStatus> decode_robot_status(std::string_view datagram) {
  const Locator locator;
  pugi::xml_document doc;
  const Status parsed = detail::parse_document(doc, strip_nuls(datagram), pugi::parse_default, locator);
  if (!parsed.ok()) return parsed.error();
  const pugi::xml_node root = detail::root_element(doc);
  if (std::string_view(root.name()) != "Robot") {
    return locator.error(root, {}, "expected a Robot element, got '" + std::string(root.name()) + "'");
  }
  RobotStatus s;
  auto name = detail::required_string(root, "Name", locator);
  if (!name.ok()) return name.error();
  s.name = std::move(name.value());
  auto id = detail::required_integer(root, "Id", 0, INT_MAX, locator);
  if (!id.ok()) return id.error();
  s.id = static_cast<int>(*id);
  auto time = detail::required_integer(root, "Time", 0, LLONG_MAX, locator);
  if (!time.ok()) return time.error();
  s.time = static_cast<Tick>(*time);
  const std::pair<const char*, long*> counters[] = {{"Score", &s.score},
                                                    {"ArrivalTime", &s.arrival_time},
                                                    {"ReturningTime", &s.returning_time},
                                                    {"Collisions", &s.collisions}};
  for (const auto& [attr, field] : counters) {
    auto v = detail::required_integer(root, attr, LONG_MIN, LONG_MAX, locator);
    if (!v.ok()) return v.error();
    *field = static_cast<long>(*v);
  }
  auto collision = detail::required_flag(root, "Collision", "True", "False", locator);
  if (!collision.ok()) return collision.error();
  s.collision = *collision;
  auto mask = detail::required_string(root, "VisitedMask", locator);
  if (!mask.ok()) return mask.error();
  if (mask->find_first_not_of("01") != std::string::npos) {
    return locator.error(root, "VisitedMask", "expected only 0 and 1, got '" + *mask + "'");
  }
  s.visited_mask = std::move(mask.value());
  auto state = detail::required_string(root, "State", locator);
  if (!state.ok()) return state.error();
  s.state = std::move(state.value());

  pugi::xml_node position;
  for (pugi::xml_node child : root.children()) {
    if (child.type() == pugi::node_element) {
      if (std::string_view(child.name()) != "Position" || position) {
        return locator.error(child, {}, "not allowed here");
      }
      position = child;
    } else if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(root, {}, "unexpected text");
    }
  }
  if (!position) return locator.error(root, {}, "missing Position element");
  const std::pair<const char*, double*> coords[] = {{"X", &s.x}, {"Y", &s.y}, {"Dir", &s.dir_deg}};
  for (const auto& [attr, field] : coords) {
    auto v = detail::required_number(position, attr, locator);
    if (!v.ok()) return v.error();
    *field = *v;
  }
  return s;
}

std::string encode_lab(const Lab& lab) {
  std::string out = "<Lab Name=" + quote(detail::escape_attribute(lab.name)) +
                    " Height=" + quote(format_g(lab.height)) + " Width=" + quote(format_g(lab.width)) + ">\n";
  for (const Beacon& b : lab.beacons) {
    out += "\t<Beacon X=" + quote(format_g(b.position.x)) + " Y=" + quote(format_g(b.position.y)) +
           " Height=" + quote(format_g(b.height)) + "/>\n";
  }
  for (const Target& t : lab.targets) {
    out += "\t<Target X=" + quote(format_g(t.position.x)) + " Y=" + quote(format_g(t.position.y)) +
           " Radius=" + quote(format_g(t.radius)) + "/>\n";
  }
  for (const Wall& w : lab.walls) {
    out += "\t<Wall Height=" + quote(format_g(w.height)) + ">\n";
    for (const Vec2& c : w.corners) {
      out += "\t\t<Corner X=" + quote(format_g(c.x)) + " Y=" + quote(format_g(c.y)) + "/>\n";
    }
    out += "\t</Wall>\n";
  }
  out += "</Lab>\n";
  return out;
}

std::string encode_grid(const Grid& grid) {
  std::string out = "<Grid>\n";
  for (const GridPosition& p : grid.positions) {
    out += "\t<Position X=" + quote(format_g(p.position.x)) + " Y=" + quote(format_g(p.position.y)) +
           " Dir=" + quote(format_g(p.dir_deg)) + "/>\n";
  }
  out += "</Grid>\n";
  return out;
}

}  // namespace tbots::protocol
