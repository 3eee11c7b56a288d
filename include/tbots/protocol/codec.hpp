#pragma once
// Strict XML codec of the robot <-> simulator messages (PROTOCOL.md 1-3, 7). Decoders never throw: a
// malformed datagram gives an Error naming the element, the attribute and why. Trailing NULs are stripped.
#include <string>
#include <string_view>

#include "tbots/core/result.hpp"
#include "tbots/protocol/messages.hpp"

namespace tbots::protocol {

/// The text up to the first NUL (the official simulator parses only that far), trailing NULs removed.
std::string_view strip_nuls(std::string_view datagram);

/// Say rules: <= 100 characters, printable ASCII (0x20-0x7E), no "]]>".
Status validate_say(std::string_view text);

// ---- robot side -------------------------------------------------------------------------------------
/// <Reply Status="Ok"><Parameters .../></Reply> (every attribute typed and range-checked) or Refused.
Result<Reply> decode_reply(std::string_view datagram);
/// <Measures Time=...>...</Measures>.
Result<Measures> decode_measures(std::string_view datagram);
/// <Robot Name Id>[IRSensor...]</Robot> (no NUL appended; the link adds it).
Result<std::string> encode_registration(const Registration& registration);
/// <Actions ...>[<SensorRequests .../>][<Say><![CDATA[...]]></Say>]</Actions>, Say last; refuses a bad Say.
Result<std::string> encode_actions(const Actions& actions);

// ---- simulator side ---------------------------------------------------------------------------------
/// A datagram at the registration port: Robot, RobotBeacon, View or Panel.
Result<Registration> decode_registration(std::string_view datagram);
/// A datagram at a robot port: Actions (or a bare SensorRequests / Say root, as the official parser).
Result<Actions> decode_actions(std::string_view datagram);
/// The official Reply text, byte for byte (Parameters layout of the V22 simulator), without the NUL.
std::string encode_reply(const Reply& reply);
/// The official Measures text (tabs, newlines, %g numbers, element order), without the NUL.
std::string encode_measures(const Measures& measures);

}  // namespace tbots::protocol
