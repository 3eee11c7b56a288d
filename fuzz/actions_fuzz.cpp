// Simulator side of the link: the decoders of what tbots-sim reads from the network (Actions at a robot
// port, a registration at the registration port, a viewer command at a viewer port).
// Properties, for every datagram that decodes:
// - Actions and registrations: the encoder either refuses the value for a documented reason (a Say or a name
//   the rules forbid, a sensor name that is not an XML name, a text too long) or writes a datagram that
//   decodes to the same value, whose encoding is then the same bytes (numbers may round once, as %g).
//   A decoded motor or angle is always finite: the encoder refusing one as "not finite" is a decoder bug.
// - Viewer commands: encode gives a command that fits the official 64-byte buffer and decodes to the same.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/viewer.hpp"

namespace {

using tbots::fuzz::require;
using namespace tbots::protocol;

bool same_unrounded_fields(const Actions& a, const Actions& b) {
  return a.left_motor.has_value() == b.left_motor.has_value() &&
         a.right_motor.has_value() == b.right_motor.has_value() && a.end_led == b.end_led &&
         a.returning_led == b.returning_led && a.visiting_led == b.visiting_led &&
         a.sensor_requests == b.sensor_requests && a.say == b.say;
}

void check_actions(std::string_view datagram) {
  const auto first = decode_actions(datagram);
  if (!first.ok()) return;
  const auto text = encode_actions(*first);
  if (!text.ok()) {
    require(text.error().what != "not finite", "decoded motors are finite", text.error().message());
    return;
  }
  const auto second = decode_actions(*text);
  require(second.ok(), "encode_actions(decode_actions(x)) decodes", *text,
          second.ok() ? std::string() : second.error().message());
  require(same_unrounded_fields(*first, *second), "Actions round trip keeps LEDs, requests and Say", *text);
  const auto again = encode_actions(*second);
  require(again.ok() && *again == *text, "Actions encoding is stable after one round trip", *text,
          again.ok() ? *again : again.error().message());
}

bool same_unrounded_fields(const Registration& a, const Registration& b) {
  if (a.kind != b.kind || a.name != b.name || a.id != b.id) return false;
  if (a.beacon_height.has_value() != b.beacon_height.has_value()) return false;
  if (a.ir_angles.size() != b.ir_angles.size()) return false;
  for (std::size_t i = 0; i < a.ir_angles.size(); ++i) {
    if (a.ir_angles[i].id != b.ir_angles[i].id) return false;
  }
  return true;
}

void check_registration(std::string_view datagram) {
  const auto first = decode_registration(datagram);
  if (!first.ok()) return;
  const auto text = encode_registration(*first);
  if (!text.ok()) {
    require(text.error().what != "not finite", "decoded heights and angles are finite", text.error().message());
    return;
  }
  const auto second = decode_registration(*text);
  require(second.ok(), "encode_registration(decode_registration(x)) decodes", *text,
          second.ok() ? std::string() : second.error().message());
  require(same_unrounded_fields(*first, *second), "registration round trip keeps kind, name, ids", *text);
  const auto again = encode_registration(*second);
  require(again.ok() && *again == *text, "registration encoding is stable after one round trip", *text,
          again.ok() ? *again : again.error().message());
}

void check_viewer_command(std::string_view datagram) {
  const auto first = decode_viewer_command(datagram);
  if (!first.ok()) return;
  const std::string text = encode_viewer_command(*first);
  // The official viewer socket buffer is 64 bytes including the NUL the link adds.
  require(text.size() <= 63, "a viewer command fits the official buffer", text);
  const auto second = decode_viewer_command(text);
  require(second.ok(), "encode_viewer_command(decode_viewer_command(x)) decodes", text,
          second.ok() ? std::string() : second.error().message());
  require(second->kind == first->kind && second->robot_id == first->robot_id,
          "viewer command round trip keeps the command", text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view datagram = tbots::fuzz::as_text(data, size);
  check_actions(datagram);
  check_registration(datagram);
  check_viewer_command(datagram);
  return 0;
}
