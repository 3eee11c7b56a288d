#include "protocol/canonical_layout.hpp"

#include <array>
#include <climits>

#include "protocol/number_format.hpp"

namespace tbots::protocol::detail {
namespace {

/// Reads the text front to back; a read that does not match returns false or nullopt, and the caller gives
/// up.
class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  /// Consumes `s` if the text continues with it.
  bool take(std::string_view s) {
    if (text_.substr(pos_, s.size()) != s) return false;
    pos_ += s.size();
    return true;
  }
  /// The rest of an attribute value up to its closing quote (consumed), if every character is one the full
  /// parser keeps as it is (no entity, no blank: those it would rewrite).
  std::optional<std::string_view> value() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && plain(text_[pos_])) ++pos_;
    if (pos_ >= text_.size() || text_[pos_] != '"') return std::nullopt;
    return text_.substr(start, pos_++ - start);
  }
  /// A CDATA section's content up to "]]>" (consumed), if it is printable ASCII (a CR would be rewritten).
  std::optional<std::string_view> cdata() {
    const std::size_t end = text_.find("]]>", pos_);
    if (end == std::string_view::npos) return std::nullopt;
    for (std::size_t i = pos_; i < end; ++i) {
      if (text_[i] < ' ' || text_[i] > '~') return std::nullopt;
    }
    const std::string_view content = text_.substr(pos_, end - pos_);
    pos_ = end + 3;
    return content;
  }
  /// An attribute name (a letter, then letters and digits) followed by `="` (consumed).
  std::optional<std::string_view> name() {
    const std::size_t start = pos_;
    if (pos_ >= text_.size() || !letter(text_[pos_])) return std::nullopt;
    while (pos_ < text_.size() && (letter(text_[pos_]) || digit(text_[pos_]))) ++pos_;
    if (!take("=\"")) {
      pos_ = start;
      return std::nullopt;
    }
    return text_.substr(start, pos_ - 2 - start);
  }
  [[nodiscard]] bool at_end() const { return pos_ == text_.size(); }

 private:
  static bool letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
  static bool digit(char c) { return c >= '0' && c <= '9'; }
  static bool plain(char c) { return letter(c) || digit(c) || c == '.' || c == '+' || c == '-'; }
  std::string_view text_;
  std::size_t pos_ = 0;
};

std::optional<long long> integer_in(std::optional<std::string_view> v, long long min, long long max) {
  if (!v) return std::nullopt;
  const std::optional<long long> n = parse_integer(*v);
  if (!n || *n < min || *n > max) return std::nullopt;
  return n;
}

std::optional<double> number(std::optional<std::string_view> v) {
  return v ? parse_number(*v) : std::nullopt;
}

std::optional<bool> flag(std::optional<std::string_view> v, std::string_view yes, std::string_view no) {
  if (v == yes) return true;
  if (v == no) return false;
  return std::nullopt;
}

}  // namespace

std::optional<Measures> decode_canonical_measures(std::string_view text) {
  Reader r(text);
  Measures m;
  if (!r.take("<Measures Time=\"")) return std::nullopt;
  const auto time = integer_in(r.value(), 0, LLONG_MAX);
  if (!time || !r.take(">\n\t<Sensors")) return std::nullopt;
  m.time = *time;
  if (r.take(" Collision=\"")) {
    m.collision = flag(r.value(), "Yes", "No");
    if (!m.collision) return std::nullopt;
  }
  if (r.take(" Compass=\"")) {
    m.compass_deg = number(r.value());
    if (!m.compass_deg) return std::nullopt;
  }
  if (r.take(" Ground=\"")) {
    const auto ground = integer_in(r.value(), -1, INT_MAX);
    if (!ground) return std::nullopt;
    m.ground = static_cast<int>(*ground);
  }
  if (!r.take(">\n")) return std::nullopt;
  while (r.take("\t\t<IRSensor Id=\"")) {
    const auto id = integer_in(r.value(), 0, NumIrSensors - 1);
    if (!id || !r.take(" Value=\"")) return std::nullopt;
    auto& slot = m.ir[static_cast<std::size_t>(*id)];
    if (slot) return std::nullopt;  // given twice: the full parser says so
    slot = number(r.value());
    if (!slot || !r.take("/>\n")) return std::nullopt;
  }
  while (r.take("\t\t<BeaconSensor Id=\"")) {
    BeaconReading b;
    const auto id = integer_in(r.value(), 0, INT_MAX);
    if (!id || !r.take(" Value=\"")) return std::nullopt;
    b.id = static_cast<int>(*id);
    for (const BeaconReading& seen : m.beacons) {
      if (seen.id == b.id) return std::nullopt;
    }
    const auto value = r.value();
    if (value != "NotVisible") {
      b.value_deg = number(value);
      if (!b.value_deg) return std::nullopt;
    }
    if (!r.take("/>\n")) return std::nullopt;
    m.beacons.push_back(b);
  }
  if (r.take("\t\t<GPS X=\"")) {
    Gps g;
    const auto x = number(r.value());
    if (!x || !r.take(" Y=\"")) return std::nullopt;
    const auto y = number(r.value());
    if (!y || !r.take(" ")) return std::nullopt;
    g.x = *x;
    g.y = *y;
    if (r.take(" Dir=\"")) {  // the official layout: two blanks before Dir, one after
      g.dir_deg = number(r.value());
      if (!g.dir_deg || !r.take(" ")) return std::nullopt;
    }
    if (!r.take("/>\n")) return std::nullopt;
    m.gps = g;
  }
  while (r.take("\t\t<Message From=\"")) {
    const auto from = integer_in(r.value(), 1, INT_MAX);
    if (!from || !r.take("><![CDATA[")) return std::nullopt;
    const auto content = r.cdata();
    if (!content || !r.take("</Message>\n")) return std::nullopt;
    m.messages.push_back(HeardMessage{static_cast<int>(*from), std::string(*content)});
  }
  if (!r.take("\t</Sensors>\n\t<Leds EndLed=\"")) return std::nullopt;
  const auto end = flag(r.value(), "On", "Off");
  if (!end || !r.take(" ReturningLed=\"")) return std::nullopt;
  const auto returning = flag(r.value(), "On", "Off");
  if (!returning || !r.take(" VisitingLed=\"")) return std::nullopt;
  const auto visiting = flag(r.value(), "On", "Off");
  if (!visiting || !r.take("/>\n\t<Buttons Start=\"")) return std::nullopt;
  const auto start = flag(r.value(), "On", "Off");
  if (!start || !r.take(" Stop=\"")) return std::nullopt;
  const auto stop = flag(r.value(), "On", "Off");
  if (!stop || !r.take("/>\n</Measures>\n") || !r.at_end()) return std::nullopt;
  m.leds = Leds{*end, *returning, *visiting};
  m.buttons = Buttons{*start, *stop};
  return m;
}

std::optional<Actions> decode_canonical_actions(std::string_view text) {
  Reader r(text);
  Actions a;
  if (!r.take("<Actions")) return std::nullopt;
  const std::array<std::pair<std::string_view, std::optional<double>*>, 2> motors = {
      {{" LeftMotor=\"", &a.left_motor}, {" RightMotor=\"", &a.right_motor}}};
  for (const auto& [attribute, motor] : motors) {
    if (!r.take(attribute)) continue;
    *motor = number(r.value());
    if (!*motor) return std::nullopt;
  }
  const std::array<std::pair<std::string_view, std::optional<bool>*>, 3> leds = {
      {{" EndLed=\"", &a.end_led},
       {" ReturningLed=\"", &a.returning_led},
       {" VisitingLed=\"", &a.visiting_led}}};
  for (const auto& [attribute, led] : leds) {
    if (!r.take(attribute)) continue;
    *led = flag(r.value(), "On", "Off");
    if (!*led) return std::nullopt;
  }
  if (r.take("/>")) return r.at_end() ? std::optional<Actions>(std::move(a)) : std::nullopt;
  if (!r.take(">")) return std::nullopt;
  if (r.take("<SensorRequests")) {
    while (r.take(" ")) {
      const auto sensor = r.name();
      if (!sensor || r.value() != "Yes") return std::nullopt;
      a.sensor_requests.emplace_back(*sensor);
    }
    if (a.sensor_requests.empty() || !r.take("/>")) return std::nullopt;
  }
  if (r.take("<Say><![CDATA[")) {
    const auto say = r.cdata();
    if (!say || !r.take("</Say>")) return std::nullopt;
    a.say = std::string(*say);
  }
  if (!r.take("</Actions>") || !r.at_end()) return std::nullopt;
  return a;
}

}  // namespace tbots::protocol::detail
