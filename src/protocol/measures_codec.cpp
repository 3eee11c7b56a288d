// The Measures message (PROTOCOL.md 2): strict decode on the robot side, the official bytes on the simulator
// side.
//
// Strictness: every known element must be where the official simulator puts it, with its attributes typed
// and in range; a known element in the wrong place, a second Sensors/Leds/Buttons/GPS/Score or a repeated
// sensor Id is an Error. Unknown attributes, and unknown elements (a newer simulator's extra sensors) are
// skipped, as libRobSock does.
#include <algorithm>
#include <array>
#include <climits>

#include "protocol/canonical_layout.hpp"
#include "protocol/number_format.hpp"
#include "protocol/xml_access.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {
namespace {

using namespace std::string_view_literals;

using detail::Locator;

constexpr std::array<std::string_view, 9> Vocabulary = {
    "Measures", "Sensors", "IRSensor", "BeaconSensor", "GPS", "Message", "Score", "Leds", "Buttons"};

bool known(std::string_view name) {
  return std::find(Vocabulary.begin(), Vocabulary.end(), name) != Vocabulary.end();
}

Error misplaced(pugi::xml_node node, const Locator& locator) {
  return locator.error(node, {}, "element not allowed here");
}

Status check_text(pugi::xml_node node, const Locator& locator) {
  if (detail::is_text(node) && !detail::is_blank_text(node)) {
    return locator.error(node.parent(), {}, "unexpected text");
  }
  return ok_status();
}

Status decode_ir(pugi::xml_node node, const Locator& locator, Measures& m) {
  auto id = detail::required_integer(node, "Id", 0, NumIrSensors - 1, locator);
  if (!id.ok()) return id.error();
  auto value = detail::required_number(node, "Value", locator);
  if (!value.ok()) return value.error();
  auto& slot = m.ir[static_cast<std::size_t>(*id)];
  if (slot) return locator.error(node, "Id", "IRSensor " + std::to_string(*id) + " given twice");
  slot = *value;
  return ok_status();
}

Status decode_beacon(pugi::xml_node node, const Locator& locator, Measures& m) {
  auto id = detail::required_integer(node, "Id", 0, INT_MAX, locator);
  if (!id.ok()) return id.error();
  BeaconReading reading;
  reading.id = static_cast<int>(*id);
  if (std::any_of(m.beacons.begin(), m.beacons.end(),
                  [&](const BeaconReading& b) { return b.id == reading.id; })) {
    return locator.error(node, "Id", "BeaconSensor " + std::to_string(reading.id) + " given twice");
  }
  const pugi::xml_attribute value = node.attribute("Value");
  if (!value) return locator.error(node, "Value", "missing attribute");
  if (std::string_view(value.value()) != "NotVisible") {
    auto deg = detail::required_number(node, "Value", locator);
    if (!deg.ok()) return deg.error();
    reading.value_deg = *deg;
  }
  m.beacons.push_back(reading);
  return ok_status();
}

Status decode_gps(pugi::xml_node node, const Locator& locator, Measures& m) {
  if (m.gps) return locator.error(node, {}, "GPS given twice");
  auto x = detail::required_number(node, "X", locator);
  if (!x.ok()) return x.error();
  auto y = detail::required_number(node, "Y", locator);
  if (!y.ok()) return y.error();
  auto dir = detail::optional_number(node, "Dir", locator);
  if (!dir.ok()) return dir.error();
  m.gps = Gps{*x, *y, *dir};
  return ok_status();
}

Status decode_message(pugi::xml_node node, const Locator& locator, Measures& m) {
  auto from = detail::required_integer(node, "From", 1, INT_MAX, locator);
  if (!from.ok()) return from.error();
  auto text = detail::text_content(node, locator);
  if (!text.ok()) return text.error();
  m.messages.push_back(HeardMessage{static_cast<int>(*from), std::move(text.value())});
  return ok_status();
}

Status decode_score(pugi::xml_node node, const Locator& locator, Measures& m) {
  if (m.score) return locator.error(node, {}, "Score given twice");
  ScoreReport s;
  const std::pair<const char*, long*> fields[] = {{"Score", &s.score},
                                                  {"ArrivalTime", &s.arrival_time},
                                                  {"ReturningTime", &s.returning_time},
                                                  {"Collisions", &s.collisions}};
  for (const auto& [name, field] : fields) {
    auto v = detail::required_integer(node, name, INT_MIN, INT_MAX, locator);
    if (!v.ok()) return v.error();
    *field = static_cast<long>(*v);
  }
  auto collision = detail::required_flag(node, "Collision", "True", "False", locator);
  if (!collision.ok()) return collision.error();
  s.collision = *collision;
  auto mask = detail::required_string(node, "VisitedMask", locator);
  if (!mask.ok()) return mask.error();
  if (mask->find_first_not_of("01") != std::string::npos) {
    return locator.error(node, "VisitedMask", "expected only 0 and 1, got '" + *mask + "'");
  }
  s.visited_mask = std::move(mask.value());
  m.score = std::move(s);
  return ok_status();
}

Status decode_sensors(pugi::xml_node node, const Locator& locator, Measures& m) {
  auto collision = detail::optional_flag(node, "Collision", "Yes", "No", locator);
  if (!collision.ok()) return collision.error();
  m.collision = *collision;
  auto compass = detail::optional_number(node, "Compass", locator);
  if (!compass.ok()) return compass.error();
  m.compass_deg = *compass;
  auto ground = detail::optional_integer(node, "Ground", -1, INT_MAX, locator);
  if (!ground.ok()) return ground.error();
  if (*ground) m.ground = static_cast<int>(**ground);

  for (pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) {
      Status text = check_text(child, locator);
      if (!text.ok()) return text;
      continue;
    }
    const std::string_view name = child.name();
    Status s = ok_status();
    if (name == "IRSensor") {
      s = decode_ir(child, locator, m);
    } else if (name == "BeaconSensor") {
      s = decode_beacon(child, locator, m);
    } else if (name == "GPS") {
      s = decode_gps(child, locator, m);
    } else if (name == "Message") {
      s = decode_message(child, locator, m);
    } else if (name == "Score") {
      s = decode_score(child, locator, m);
    } else if (known(name)) {
      s = misplaced(child, locator);
    }
    if (!s.ok()) return s;
  }
  return ok_status();
}

void append_flag(std::string& out, std::string_view name, bool v, std::string_view yes, std::string_view no) {
  out += ' ';
  out += name;
  out += "=\""sv;
  out += v ? yes : no;
  out += '"';
}

// CDATA cannot hold "]]>"; the official simulator would write it raw and break every listener's Measures.
// Nor can it keep a CR: a reader turns CR and CRLF into LF, inside CDATA too (found by measures_fuzz: a
// Message "&#13;" came back as "\n"). "]]>" is split over two sections and a CR becomes a character
// reference between two sections, so the text arrives intact (no change for valid Say texts).
void append_cdata(std::string& out, std::string_view text) {
  out += "<![CDATA["sv;
  // Plain runs in one append each (found with memchr): only a CR or a "]]>" (which starts at a ']') needs
  // escaping.
  std::size_t next_cr = text.find('\r');
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t j = std::min(text.find(']', i), next_cr);
    out.append(text.substr(i, j - i));
    if (j >= text.size()) break;
    if (text[j] == '\r') {
      out += "]]>&#13;<![CDATA["sv;
      next_cr = text.find('\r', j + 1);
      i = j + 1;
    } else if (text.compare(j, 3, "]]>") == 0) {
      out += "]]]]><![CDATA[>"sv;
      i = j + 3;
    } else {
      out += ']';
      i = j + 1;
    }
  }
  out += "]]>"sv;
}

}  // namespace

Result<Measures> decode_measures(std::string_view datagram) {
  const std::string_view text = strip_nuls(datagram);
  if (std::optional<Measures> m = detail::decode_canonical_measures(text)) return std::move(*m);
  return detail::decode_measures_tree(text);
}

Result<Measures> detail::decode_measures_tree(std::string_view datagram_text) {
  const Locator locator;
  pugi::xml_document doc;
  const Status parsed =
      detail::parse_document(doc, datagram_text, pugi::parse_default | pugi::parse_ws_pcdata, locator);
  if (!parsed.ok()) return parsed.error();
  const pugi::xml_node root = detail::root_element(doc);
  if (std::string_view(root.name()) != "Measures") {
    return locator.error(root, {}, "expected a Measures element, got '" + std::string(root.name()) + "'");
  }
  Measures m;
  auto time = detail::required_integer(root, "Time", 0, LLONG_MAX, locator);
  if (!time.ok()) return time.error();
  m.time = static_cast<Tick>(*time);

  bool have_sensors = false;
  bool have_leds = false;
  bool have_buttons = false;
  for (pugi::xml_node child : root.children()) {
    if (child.type() != pugi::node_element) {
      Status text = check_text(child, locator);
      if (!text.ok()) return text.error();
      continue;
    }
    const std::string_view name = child.name();
    if (name == "Sensors") {
      if (have_sensors) return locator.error(child, {}, "Sensors given twice");
      have_sensors = true;
      const Status s = decode_sensors(child, locator, m);
      if (!s.ok()) return s.error();
    } else if (name == "Leds") {
      if (have_leds) return locator.error(child, {}, "Leds given twice");
      have_leds = true;
      auto end = detail::required_flag(child, "EndLed", "On", "Off", locator);
      if (!end.ok()) return end.error();
      auto returning = detail::required_flag(child, "ReturningLed", "On", "Off", locator);
      if (!returning.ok()) return returning.error();
      auto visiting = detail::required_flag(child, "VisitingLed", "On", "Off", locator);
      if (!visiting.ok()) return visiting.error();
      m.leds = Leds{*end, *returning, *visiting};
    } else if (name == "Buttons") {
      if (have_buttons) return locator.error(child, {}, "Buttons given twice");
      have_buttons = true;
      auto start = detail::required_flag(child, "Start", "On", "Off", locator);
      if (!start.ok()) return start.error();
      auto stop = detail::required_flag(child, "Stop", "On", "Off", locator);
      if (!stop.ok()) return stop.error();
      m.buttons = Buttons{*start, *stop};
    } else if (known(name)) {
      return misplaced(child, locator);
    }
  }
  if (!have_sensors) return locator.error(root, {}, "missing Sensors element");
  if (!have_leds) return locator.error(root, {}, "missing Leds element");
  if (!have_buttons) return locator.error(root, {}, "missing Buttons element");
  return m;
}

std::string encode_measures(const Measures& m) {
  // Appends piece by piece: this runs for every robot every cycle, and each temporary string costs a malloc.
  std::string out;
  out.reserve(1024);  // four heard messages make a Measures of 600-800 bytes
  const auto number = [&out](std::string_view before, double v, std::string_view after) {
    out += before;
    detail::append_g(out, v);
    out += after;
  };
  out += "<Measures Time=\""sv;
  out += std::to_string(m.time);
  out += "\">\n\t<Sensors"sv;
  if (m.collision) append_flag(out, "Collision", *m.collision, "Yes", "No");
  if (m.compass_deg) number(" Compass=\"", *m.compass_deg, "\"");
  if (m.ground) {
    out += " Ground=\""sv;
    out += std::to_string(*m.ground);
    out += '"';
  }
  out += ">\n"sv;
  for (std::size_t i = 0; i < m.ir.size(); ++i) {
    if (!m.ir[i]) continue;
    out += "\t\t<IRSensor Id=\""sv;
    out += std::to_string(i);
    number("\" Value=\"", *m.ir[i], "\"/>\n");
  }
  for (const BeaconReading& b : m.beacons) {
    out += "\t\t<BeaconSensor Id=\""sv;
    out += std::to_string(b.id);
    if (b.value_deg) {
      number("\" Value=\"", *b.value_deg, "\"/>\n");
    } else {
      out += "\" Value=\"NotVisible\"/>\n"sv;
    }
  }
  if (m.gps) {
    number("\t\t<GPS X=\"", m.gps->x, "\"");
    number(" Y=\"", m.gps->y, "\" ");
    // The official layout for the (never enabled) GPS heading: two blanks before Dir, one after.
    if (m.gps->dir_deg) number(" Dir=\"", *m.gps->dir_deg, "\" ");
    out += "/>\n"sv;
  }
  for (const HeardMessage& msg : m.messages) {
    out += "\t\t<Message From=\""sv;
    out += std::to_string(msg.from);
    out += "\">"sv;
    append_cdata(out, msg.text);
    out += "</Message>\n"sv;
  }
  if (m.score) {
    const ScoreReport& s = *m.score;
    out += "\t\t<Score Score=\"" + std::to_string(s.score) + "\" ArrivalTime=\"" +
           std::to_string(s.arrival_time) + "\" ReturningTime=\"" + std::to_string(s.returning_time) +
           "\" Collisions=\"" + std::to_string(s.collisions) + "\" Collision=\"" +
           (s.collision ? "True" : "False") + "\" VisitedMask=\"" + s.visited_mask + "\" />\n";
  }
  out += "\t</Sensors>\n"sv;
  out += "\t<Leds"sv;
  append_flag(out, "EndLed", m.leds.end, "On", "Off");
  append_flag(out, "ReturningLed", m.leds.returning, "On", "Off");
  append_flag(out, "VisitingLed", m.leds.visiting, "On", "Off");
  out += "/>\n"sv;
  out += "\t<Buttons"sv;
  append_flag(out, "Start", m.buttons.start, "On", "Off");
  append_flag(out, "Stop", m.buttons.stop, "On", "Off");
  out += "/>\n"sv;
  out += "</Measures>\n"sv;
  return out;
}

}  // namespace tbots::protocol
