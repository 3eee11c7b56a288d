// The Actions message (PROTOCOL.md 3, 7): decode on the simulator side, encode on the robot side.
//
// Deviation from the official reader, on purpose: a motor value that is not a number ("abc") is an Error
// here, while the official simulator reads it as 0 and applies it. The simulator built on this codec
// decides what to do with that Error (drop the datagram, or emulate the official 0).
#include <cmath>

#include "protocol/canonical_layout.hpp"
#include "protocol/number_format.hpp"
#include "protocol/xml_access.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {
namespace {

using detail::Locator;

// The official robot socket reads at most 1023 bytes; a longer datagram is cut and then fails to parse.
constexpr std::size_t MaxActionBytes = 1023;

Status decode_sensor_requests(pugi::xml_node node, const Locator& locator, Actions& a) {
  // Every attribute whose value is exactly "Yes" requests the sensor it names, in attribute order;
  // repeated names count again (the official reader takes duplicate attributes).
  for (pugi::xml_attribute attr : node.attributes()) {
    if (std::string_view(attr.value()) == "Yes") a.sensor_requests.emplace_back(attr.name());
  }
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_element) {
      return locator.error(child, {}, "not allowed inside SensorRequests");
    }
    if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(node, {}, "unexpected text");
    }
  }
  return ok_status();
}

Status decode_say(pugi::xml_node node, const Locator& locator, Actions& a) {
  auto text = detail::text_content(node, locator);
  if (!text.ok()) return text.error();
  // Several Say elements concatenate, as in the official reader.
  a.say = a.say.value_or(std::string()) + text.value();
  return ok_status();
}

Status decode_motor(pugi::xml_node node, const char* name, const Locator& locator,
                    std::optional<double>& motor) {
  auto v = detail::optional_number(node, name, locator);
  if (!v.ok()) return v.error();
  motor = *v;
  return ok_status();
}

// LEDs: exactly "On" is on, any other value is off (official semantics).
std::optional<bool> led(pugi::xml_node node, const char* name) {
  const pugi::xml_attribute attr = node.attribute(name);
  if (!attr) return std::nullopt;
  return std::string_view(attr.value()) == "On";
}

Status decode_child(pugi::xml_node child, const Locator& locator, Actions& a) {
  const std::string_view name = child.name();
  if (name == "SensorRequests") return decode_sensor_requests(child, locator, a);
  if (name == "Say") return decode_say(child, locator, a);
  return locator.error(child, {}, "unknown element (the official simulator drops the datagram)");
}

bool is_xml_name(std::string_view s) {
  if (s.empty()) return false;
  const auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (!alpha(s.front())) return false;
  for (const char c : s) {
    if (!alpha(c) && !(c >= '0' && c <= '9') && c != '-' && c != '.') return false;
  }
  return true;
}

void append_led(std::string& out, const char* name, const std::optional<bool>& v) {
  if (!v) return;
  out += ' ';
  out += name;
  out += *v ? "=\"On\"" : "=\"Off\"";
}

}  // namespace

Result<Actions> decode_actions(std::string_view datagram) {
  const std::string_view text = strip_nuls(datagram.substr(0, MaxActionBytes));
  if (std::optional<Actions> a = detail::decode_canonical_actions(text)) return std::move(*a);
  return detail::decode_actions_tree(text);
}

Result<Actions> detail::decode_actions_tree(std::string_view datagram_text) {
  const Locator locator;
  pugi::xml_document doc;
  const Status parsed =
      detail::parse_document(doc, datagram_text, pugi::parse_default | pugi::parse_ws_pcdata, locator);
  if (!parsed.ok()) return parsed.error();
  const pugi::xml_node root = detail::root_element(doc);
  const std::string_view kind = root.name();
  Actions a;
  if (kind == "SensorRequests" || kind == "Say") {
    // The official parser checks only end tags, so a bare SensorRequests or Say root is an action too.
    const Status s = decode_child(root, locator, a);
    if (!s.ok()) return s.error();
    return a;
  }
  if (kind != "Actions") return locator.error(root, {}, "unknown element '" + std::string(kind) + "'");

  Status s = decode_motor(root, "LeftMotor", locator, a.left_motor);
  if (s.ok()) s = decode_motor(root, "RightMotor", locator, a.right_motor);
  if (!s.ok()) return s.error();
  a.end_led = led(root, "EndLed");
  a.returning_led = led(root, "ReturningLed");
  a.visiting_led = led(root, "VisitingLed");
  for (pugi::xml_node child : root.children()) {
    if (child.type() == pugi::node_element) {
      s = decode_child(child, locator, a);
      if (!s.ok()) return s.error();
    } else if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(root, {}, "unexpected text (only Say carries text)");
    }
  }
  return a;
}

Result<std::string> encode_actions(const Actions& a) {
  std::string out;
  out.reserve(256);  // every part is appended in place: one allocation per datagram
  out += "<Actions";
  const std::pair<const char*, const std::optional<double>*> motors[] = {{"LeftMotor", &a.left_motor},
                                                                         {"RightMotor", &a.right_motor}};
  for (const auto& [name, motor] : motors) {
    if (!*motor) continue;
    if (!std::isfinite(**motor)) return Error{std::string("Actions@") + name, "not finite"};
    out += ' ';
    out += name;
    out += "=\"";
    detail::append_g(out, **motor);
    out += '"';
  }
  append_led(out, "EndLed", a.end_led);
  append_led(out, "ReturningLed", a.returning_led);
  append_led(out, "VisitingLed", a.visiting_led);
  if (a.sensor_requests.empty() && !a.say) {
    out += "/>";
  } else {
    out += ">";
    if (!a.sensor_requests.empty()) {
      out += "<SensorRequests";
      for (const SensorName& name : a.sensor_requests) {
        if (!is_xml_name(name)) return Error{"Actions/SensorRequests", "not a sensor name: '" + name + "'"};
        out += ' ';
        out += name;
        out += "=\"Yes\"";
      }
      out += "/>";
    }
    if (a.say) {
      const Status say = validate_say(*a.say);
      if (!say.ok()) return Error{"Actions/Say", say.error().what};
      // Say last and "</Say></Actions>" back to back: the official reader may add any character data that
      // follows </Say> to the message.
      out += "<Say><![CDATA[";
      out += *a.say;
      out += "]]></Say>";
    }
    out += "</Actions>";
  }
  if (out.size() > MaxActionBytes) {
    return Error{"Actions",
                 "longer than " + std::to_string(MaxActionBytes) + " bytes: the simulator would cut it"};
  }
  return out;
}

}  // namespace tbots::protocol
