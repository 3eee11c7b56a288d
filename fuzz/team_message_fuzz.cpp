// The team message codec: what every robot decodes from every teammate's Say, and what it Says itself.
// Two kinds of input, told apart by the codec's magic:
// - Text starting with "T1" is a heard Say. If it decodes, its encoding is the same text (the codec is
//   canonical), so also at most 100 characters and a valid Say, and it decodes to the same message.
// - Anything else describes a message (slots, sequence, arbitrary finite numbers, optional parts). Its
//   encoding is a valid Say of MinEncodedLength..MaxEncodedLength characters that decodes to
//   quantised(message) and re-encodes to itself, and every single-character change of it is refused (the
//   CRC-16 claim in team_message.cpp). Random text almost never passes the checksum, so this is how the
//   fuzzer reaches the decoder's field checks with valid texts.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "tbots/core/angles.hpp"
#include "tbots/protocol/codec.hpp"
#include "tbots/team/team_message.hpp"

namespace {

using tbots::fuzz::require;
using namespace tbots::team;

// The character set team_message.hpp promises after the magic ([0-9A-Za-z_-]); order is irrelevant here.
constexpr std::string_view Printable = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz-_";

void check_text_properties(const std::string& text) {
  require(text.size() >= MinEncodedLength && text.size() <= MaxEncodedLength && text.size() <= 100,
          "encoded length within MinEncodedLength..MaxEncodedLength (<= 100)", text);
  require(tbots::protocol::validate_say(text).ok(), "an encoded team message is a valid Say", text);
  require(text.compare(0, 2, "T1") == 0, "an encoded team message starts with the magic", text);
  require(text.find_first_not_of(Printable, 2) == std::string::npos,
          "an encoded team message uses only [0-9A-Za-z_-] after the magic", text);
}

void check_heard(std::string_view heard) {
  const auto first = decode(heard);
  if (!first.ok()) return;
  const std::string text = encode(*first);
  check_text_properties(text);
  require(text == heard, "the team message codec is canonical: encode(decode(x)) == x", text, heard);
  const auto second = decode(text);
  require(second.ok() && *second == *first, "decode(encode(decode(x))) == decode(x)", text);
}

// Mostly plausible values (the GPS frame, a few turns), sometimes anything finite.
double coordinate(FuzzedDataProvider& in) {
  return in.ConsumeBool() ? in.ConsumeFloatingPointInRange(-200.0, 2200.0) : in.ConsumeFloatingPoint<double>();
}
double angle(FuzzedDataProvider& in) {
  return in.ConsumeBool() ? in.ConsumeFloatingPointInRange(-4.0 * tbots::Pi, 4.0 * tbots::Pi)
                          : in.ConsumeFloatingPoint<double>();
}
int slot(FuzzedDataProvider& in) {
  return in.ConsumeIntegralInRange(1, MaxSlot);
}

TeamMessage message_from(FuzzedDataProvider& in) {
  TeamMessage m;
  m.sender_slot = slot(in);
  m.sequence = in.ConsumeIntegral<int>();
  m.mode = static_cast<TeamMode>(in.ConsumeIntegralInRange(0, TeamModeCount - 1));
  m.on_ground = in.ConsumeBool();
  m.all_on_ground = in.ConsumeBool();
  m.position = {coordinate(in), coordinate(in)};
  if (in.ConsumeBool()) m.heading_rad = angle(in);
  const int sightings = in.ConsumeIntegralInRange(0, MaxSightingsPerMessage);
  for (int i = 0; i < sightings; ++i) {
    BeaconSighting s;
    s.position = {coordinate(in), coordinate(in)};
    s.dir_rad = angle(in);
    s.age_cycles = in.ConsumeIntegral<int>();
    s.source_slot = slot(in);
    m.sightings.push_back(s);
  }
  if (in.ConsumeBool()) {
    m.ground = GroundFix{{coordinate(in), coordinate(in)}, in.ConsumeIntegral<int>(), slot(in),
                         in.ConsumeIntegral<int>()};
  }
  if (in.ConsumeBool()) m.beacon_dir_rad = angle(in);
  if (in.ConsumeBool()) m.leader = LeaderClaim{slot(in), in.ConsumeIntegral<int>()};
  m.knows_beacon_mask = in.ConsumeIntegral<std::uint16_t>();
  m.knows_ground_mask = in.ConsumeIntegral<std::uint16_t>();
  for (auto& report : m.ground_table) {
    if (in.ConsumeBool()) report = GroundReport{in.ConsumeBool(), in.ConsumeIntegral<int>()};
  }
  const int walls = in.ConsumeIntegralInRange(0, MaxWallRunsPerMessage);
  for (int i = 0; i < walls; ++i) {
    WallRun run;
    run.start = {coordinate(in), coordinate(in)};
    run.along_y = in.ConsumeBool();
    // Mostly what a grid gives (0..6.3), sometimes any finite length (negative and huge ones saturate).
    run.length = in.ConsumeBool() ? in.ConsumeFloatingPointInRange(0.0, 8.0) : in.ConsumeFloatingPoint<double>();
    m.walls.push_back(run);
  }
  if (in.ConsumeBool()) {
    const tbots::Vec2 a{coordinate(in), coordinate(in)};
    const tbots::Vec2 b{coordinate(in), coordinate(in)};
    m.seen = SeenBox{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
  }
  return m;
}

void check_built(FuzzedDataProvider& in) {
  const TeamMessage message = message_from(in);
  const std::string text = encode(message);
  check_text_properties(text);
  const auto decoded = decode(text);
  require(decoded.ok(), "decode(encode(m)) succeeds", text, decoded.ok() ? std::string() : decoded.error().message());
  require(*decoded == quantised(message), "decode(encode(m)) == quantised(m)", text);
  require(encode(*decoded) == text, "encode(decode(encode(m))) == encode(m)", text);

  // One substitution per position, by a character of the same set (the hardest to catch).
  const auto shift = static_cast<std::size_t>(in.ConsumeIntegralInRange(1, 63));
  for (std::size_t i = 0; i < text.size(); ++i) {
    std::string damaged = text;
    const std::size_t at = Printable.find(text[i]);
    damaged[i] = Printable[((at == std::string_view::npos ? 0 : at) + shift) % Printable.size()];
    if (damaged[i] == text[i]) continue;
    require(!decode(damaged).ok(), "a single changed character is refused", text, damaged);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = tbots::fuzz::as_text(data, size);
  if (input.substr(0, 2) == "T1") {
    check_heard(input);
  } else {
    FuzzedDataProvider in(data, size);
    check_built(in);
  }
  return 0;
}
