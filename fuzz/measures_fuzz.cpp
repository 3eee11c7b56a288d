// Robot side of the link: the Measures and Reply decoders (what tbot reads from the simulator).
// Property, for every datagram that decodes: its official encoding decodes again, and encoding that second
// value gives the same bytes. Numbers travel as %g (6 significant digits), so the first encoding may round;
// from then on decode and encode must agree exactly: "decodes again to an equal value" as the wire sees it.
// The fields that never round (time, ids, texts, flags) are also compared directly, for a clearer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "tbots/protocol/codec.hpp"

namespace {

using tbots::fuzz::require;
using namespace tbots::protocol;

bool same_unrounded_fields(const Measures& a, const Measures& b) {
  if (a.time != b.time || a.collision != b.collision || a.ground != b.ground) return false;
  if (a.compass_deg.has_value() != b.compass_deg.has_value()) return false;
  for (std::size_t i = 0; i < a.ir.size(); ++i) {
    if (a.ir[i].has_value() != b.ir[i].has_value()) return false;
  }
  if (a.beacons.size() != b.beacons.size()) return false;
  for (std::size_t i = 0; i < a.beacons.size(); ++i) {
    if (a.beacons[i].id != b.beacons[i].id) return false;
    if (a.beacons[i].value_deg.has_value() != b.beacons[i].value_deg.has_value()) return false;
  }
  if (a.gps.has_value() != b.gps.has_value()) return false;
  if (a.gps && a.gps->dir_deg.has_value() != b.gps->dir_deg.has_value()) return false;
  if (a.messages.size() != b.messages.size()) return false;
  for (std::size_t i = 0; i < a.messages.size(); ++i) {
    if (a.messages[i].from != b.messages[i].from || a.messages[i].text != b.messages[i].text) return false;
  }
  if (a.score.has_value() != b.score.has_value()) return false;
  if (a.score) {
    const ScoreReport& s = *a.score;
    const ScoreReport& t = *b.score;
    if (s.score != t.score || s.arrival_time != t.arrival_time || s.returning_time != t.returning_time ||
        s.collisions != t.collisions || s.collision != t.collision || s.visited_mask != t.visited_mask) {
      return false;
    }
  }
  return a.leds == b.leds && a.buttons.start == b.buttons.start && a.buttons.stop == b.buttons.stop;
}

void check_measures(std::string_view datagram) {
  const auto first = decode_measures(datagram);
  if (!first.ok()) return;
  const std::string text = encode_measures(*first);
  const auto second = decode_measures(text);
  require(second.ok(), "encode_measures(decode_measures(x)) decodes", text,
          second.ok() ? std::string() : second.error().message());
  require(same_unrounded_fields(*first, *second), "Measures round trip keeps time, ids, texts and flags", text);
  require(encode_measures(*second) == text, "Measures encoding is stable after one round trip", text,
          encode_measures(*second));
}

void check_reply(std::string_view datagram) {
  const auto first = decode_reply(datagram);
  if (!first.ok()) return;
  require(first->parameters.has_value() == (first->status == ReplyStatus::Ok),
          "a decoded Reply has Parameters iff Ok");
  const std::string text = encode_reply(*first);
  const auto second = decode_reply(text);
  require(second.ok(), "encode_reply(decode_reply(x)) decodes", text,
          second.ok() ? std::string() : second.error().message());
  require(second->status == first->status, "Reply round trip keeps the status", text);
  require(encode_reply(*second) == text, "Reply encoding is stable after one round trip", text,
          encode_reply(*second));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view datagram = tbots::fuzz::as_text(data, size);
  check_measures(datagram);
  check_reply(datagram);
  return 0;
}
