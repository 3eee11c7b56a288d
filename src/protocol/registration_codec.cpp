// Registration at the simulator's registration port (PROTOCOL.md 1.2): Robot, RobotBeacon, View, Panel.
#include <climits>
#include <cmath>

#include "protocol/number_format.hpp"
#include "protocol/xml_access.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {
namespace {

using detail::Locator;

// The official registration socket reads at most 1023 bytes; longer datagrams are cut and then fail to parse.
constexpr std::size_t MaxRegistrationBytes = 1023;

Status decode_ir_angles(pugi::xml_node robot, const Locator& locator, Registration& r) {
  for (pugi::xml_node child : robot.children()) {
    if (child.type() != pugi::node_element) {
      if (detail::is_text(child) && !detail::is_blank_text(child)) {
        return locator.error(robot, {}, "unexpected text");
      }
      continue;
    }
    if (std::string_view(child.name()) != "IRSensor") {
      return locator.error(child, {}, "unknown element (the official simulator refuses the registration)");
    }
    // The official reader skips an IRSensor without Id or Angle and does not bound Id (it writes past its
    // 4-sensor array); both are errors here.
    auto id = detail::required_integer(child, "Id", 0, NumIrSensors - 1, locator);
    if (!id.ok()) return id.error();
    auto angle = detail::required_number(child, "Angle", locator);
    if (!angle.ok()) return angle.error();
    r.ir_angles.push_back(IrAngle{static_cast<int>(*id), *angle});
  }
  return ok_status();
}

Status no_children(pugi::xml_node node, const Locator& locator) {
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_element) {
      return locator.error(child, {}, std::string("not allowed inside ") + node.name());
    }
    if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(node, {}, "unexpected text");
    }
  }
  return ok_status();
}

// Names travel into the viewer's status lines unescaped (the official %s), so keep them plain.
Status check_name(std::string_view name) {
  if (name.empty()) return Error{"Robot@Name", "empty name"};
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte > 0x7E || c == '"' || c == '&' || c == '<' || c == '>') {
      return Error{"Robot@Name", "only printable ASCII without \" & < > is allowed"};
    }
  }
  return ok_status();
}

}  // namespace

Result<Registration> decode_registration(std::string_view datagram) {
  const Locator locator;
  pugi::xml_document doc;
  const Status parsed = detail::parse_document(doc, strip_nuls(datagram.substr(0, MaxRegistrationBytes)),
                                               pugi::parse_default, locator);
  if (!parsed.ok()) return parsed.error();
  const pugi::xml_node root = detail::root_element(doc);
  const std::string_view kind = root.name();
  Registration r;
  if (kind == "View" || kind == "Panel") {
    r.kind = kind == "View" ? ClientKind::View : ClientKind::Panel;
    const Status s = no_children(root, locator);
    if (!s.ok()) return s.error();
    return r;
  }
  if (kind != "Robot" && kind != "RobotBeacon") {
    return locator.error(root, {}, "unknown registration element '" + std::string(kind) + "'");
  }
  r.kind = kind == "Robot" ? ClientKind::Robot : ClientKind::RobotBeacon;
  // Without a Name the official simulator later prints a null pointer; refuse it here.
  auto name = detail::required_string(root, "Name", locator);
  if (!name.ok()) return name.error();
  r.name = std::move(name.value());
  auto id = detail::optional_integer(root, "Id", 0, INT_MAX, locator);
  if (!id.ok()) return id.error();
  r.id = id->has_value() ? static_cast<int>(**id) : 0;
  if (r.kind == ClientKind::RobotBeacon) {
    auto height = detail::optional_number(root, "Height", locator);
    if (!height.ok()) return height.error();
    r.beacon_height = *height;
    // IRSensor is accepted only inside Robot by the official reader.
    const Status s = no_children(root, locator);
    if (!s.ok()) return s.error();
    return r;
  }
  const Status s = decode_ir_angles(root, locator, r);
  if (!s.ok()) return s.error();
  return r;
}

Result<std::string> encode_registration(const Registration& r) {
  switch (r.kind) {
    case ClientKind::View:
      return std::string("<View/>");
    case ClientKind::Panel:
      return std::string("<Panel/>");
    case ClientKind::Robot:
    case ClientKind::RobotBeacon:
      break;
  }
  const Status name = check_name(r.name);
  if (!name.ok()) return name.error();
  if (r.id < 0) return Error{"Robot@Id", "must be >= 0"};
  const bool beacon = r.kind == ClientKind::RobotBeacon;
  std::string out = beacon ? "<RobotBeacon" : "<Robot";
  out += " Name=\"" + r.name + "\" Id=\"" + std::to_string(r.id) + "\"";
  if (beacon && r.beacon_height) {
    if (!std::isfinite(*r.beacon_height)) return Error{"RobotBeacon@Height", "not finite"};
    out += " Height=\"" + detail::format_g(*r.beacon_height) + "\"";
  }
  out += ">";
  if (!r.ir_angles.empty() && beacon) return Error{"RobotBeacon/IRSensor", "IR angles only for a Robot"};
  for (const IrAngle& a : r.ir_angles) {
    if (a.id < 0 || a.id >= NumIrSensors) return Error{"Robot/IRSensor@Id", "must be in [0, 3]"};
    if (!std::isfinite(a.angle_deg)) return Error{"Robot/IRSensor@Angle", "not finite"};
    out += "<IRSensor Id=\"" + std::to_string(a.id) + "\" Angle=\"" + detail::format_g(a.angle_deg) + "\"/>";
  }
  out += beacon ? "</RobotBeacon>" : "</Robot>";
  return out;
}

}  // namespace tbots::protocol
