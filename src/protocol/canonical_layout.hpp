#pragma once
// Measures and Actions in exactly the layout that the official simulator and our encoders write, read without
// building an XML tree: every agent decodes one Measures a cycle and the simulator five Actions (before the
// step, while the agents wait), and the tree took three quarters of that.
#include <optional>
#include <string_view>

#include "tbots/core/result.hpp"
#include "tbots/protocol/messages.hpp"

namespace tbots::protocol::detail {

/// `text` (NULs already cut) if it is a Measures in exactly the official layout: the elements in the order
/// and with the whitespace the official simulator writes them, attribute values made of letters, digits,
/// '.', '+' and '-', Message texts in one CDATA section of printable ASCII, no Score. Then the result is
/// what the full parser gives for the same text. nullopt for anything else (the full parser decides, also
/// what is wrong with it).
std::optional<Measures> decode_canonical_measures(std::string_view text);

/// The full parser (an XML tree, every rule of decode_measures), for any text (NULs already cut).
Result<Measures> decode_measures_tree(std::string_view text);

/// `text` (cut to 1023 bytes and at the first NUL) if it is an Actions as encode_actions writes it: the
/// attributes LeftMotor, RightMotor, EndLed, ReturningLed, VisitingLed in this order (each optional, LEDs
/// On or Off), then optionally SensorRequests (names of letters and digits, each ="Yes") and a Say in one
/// CDATA section of printable ASCII, nothing between the elements. Then the result is what the full parser
/// gives; nullopt for anything else.
std::optional<Actions> decode_canonical_actions(std::string_view text);

/// The full parser of decode_actions, for any text (cut and NULs already cut).
Result<Actions> decode_actions_tree(std::string_view text);

}  // namespace tbots::protocol::detail
