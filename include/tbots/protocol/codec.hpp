#pragma once
// Strict XML codec of the robot <-> simulator messages (PROTOCOL.md 1-3, 7). Decoders never throw: a
// malformed datagram gives an Error naming the element path and attribute ("Measures/Sensors/IRSensor@Value")
// and why ("not a number: 'abc'"); a datagram that is not well-formed XML gives where = "byte N".
// Decoders read up to the first NUL (as the official simulator does). Text bytes are kept as they are on the
// wire (Latin-1 stays Latin-1). Unknown attributes are ignored everywhere.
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
/// <Reply Status="Ok"><Parameters .../></Reply> or Refused. Every attribute the official simulator writes is
/// required, typed and range-checked (validate()); BeaconSensor/CompassSensor (current release only), Lab and
/// Grid are optional.
Result<Reply> decode_reply(std::string_view datagram);
/// <Measures Time=...>...</Measures>. A sensor not sent is nullopt. Known elements must be in their official
/// place (Sensors, Leds, Buttons required, once each; IRSensor Id 0..3 once each); unknown elements are
/// skipped (a newer simulator's extra sensors), as libRobSock does.
Result<Measures> decode_measures(std::string_view datagram);
/// <Robot Name Id>[IRSensor...]</Robot> (no NUL appended; the link adds it).
Result<std::string> encode_registration(const Registration& registration);
/// <Actions ...>[<SensorRequests .../>][<Say><![CDATA[...]]></Say>]</Actions>, Say last; refuses a bad Say.
Result<std::string> encode_actions(const Actions& actions);

// ---- simulator side ---------------------------------------------------------------------------------
/// A datagram at the registration port: Robot (Name required, Id >= 0, IRSensor Id 0..3 + Angle), RobotBeacon,
/// View or Panel; cut at 1023 bytes like the official buffer. Unknown children are an Error.
Result<Registration> decode_registration(std::string_view datagram);
/// A datagram at a robot port: Actions (or a bare SensorRequests / Say root, as the official parser); cut at
/// 1023 bytes like the official buffer. LEDs: exactly "On" is on. SensorRequests: the attributes whose value
/// is exactly "Yes", in order, repeats kept. Say text is returned as sent (length rules are the simulator's).
/// Deviation: a non-numeric motor value is an Error (the official simulator reads it as 0).
Result<Actions> decode_actions(std::string_view datagram);
/// The official Reply text, byte for byte, without the NUL: the 2014 layout, plus the BeaconSensor /
/// CompassSensor lines of the current release when those optionals are set, plus Lab/Grid lines when set.
/// Precondition: parameters present iff Ok.
std::string encode_reply(const Reply& reply);
/// The official Measures text (tabs, newlines, %g numbers, element order), without the NUL. A message text
/// containing "]]>" is split over two CDATA sections so the datagram stays well-formed.
std::string encode_measures(const Measures& measures);

}  // namespace tbots::protocol
