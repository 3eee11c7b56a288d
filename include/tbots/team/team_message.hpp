#pragma once
// The team message one robot Says each cycle (paper section 4 fields + robustness), and its compact
// printable codec. Layout and proofs of the character set and worst-case length: team_message.cpp.
// Positions are in the shared GPS frame (lab position + an unknown offset in [0,1000) per axis).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/vec2.hpp"

namespace tbots::team {

/// Highest grid slot a message can name (slots are 1-based).
inline constexpr int MaxSlot = 9;
/// Beacon sightings carried by one message (best first).
inline constexpr int MaxSightingsPerMessage = 2;
/// Sequence numbers are the sender's cycle count modulo this.
inline constexpr int SequenceModulo = 4096;
/// Ages of sightings, ground fixes and the leader's entry saturate at this many cycles.
inline constexpr int MaxFactAge = 4095;
/// Ages in the on-ground table saturate here; older reports are not worth relaying.
inline constexpr int MaxGroundReportAge = 63;
/// The number of fixes behind a ground estimate saturates here.
inline constexpr int MaxGroundFixes = 63;
/// Representable coordinates: [MinCoordinate, MaxCoordinate], step CoordinateStep (GPS frame units).
inline constexpr double MinCoordinate = -128.0;
inline constexpr double CoordinateStep = 1.0 / 32.0;
inline constexpr double MaxCoordinate = MinCoordinate + 65535.0 * CoordinateStep;
/// Angles are quantised to 2*pi / AngleSteps radians (about 0.35 degrees).
inline constexpr int AngleSteps = 1024;
/// Wall runs carried by one message.
inline constexpr int MaxWallRunsPerMessage = 3;
/// Wall run lengths are quantised to this step (units) and saturate at MaxWallRunLength.
inline constexpr double WallRunLengthStep = 0.1;
inline constexpr double MaxWallRunLength = 63 * WallRunLengthStep;

/// A frame offset travels as the sender's own lab coordinate it implies (its quantised position minus the
/// offset): [MinFrameLab, MaxFrameLab] in steps of FrameLabStep, 9 bits per axis instead of 16.
inline constexpr double MinFrameLab = -16.0;
inline constexpr double FrameLabStep = 1.0 / 8.0;
inline constexpr double MaxFrameLab = MinFrameLab + 511.0 * FrameLabStep;

/// The sender's FSM state. New states go at the end (the codec has room for 16).
enum class TeamMode : std::uint8_t { Quest, BeaconFound, GroundFound, GroundAccess, Done };
/// Number of TeamMode values the codec accepts.
inline constexpr int TeamModeCount = 5;

/// A place where a robot saw the beacon and the absolute direction it saw it in.
struct BeaconSighting {
  Vec2 position;         ///< where the robot was (GPS frame)
  double dir_rad = 0.0;  ///< absolute direction to the beacon, (-pi, pi]
  int age_cycles = 0;    ///< cycles since the sighting, at the time the message was built
  int source_slot = 1;   ///< the robot that saw it, 1..MaxSlot
  bool operator==(const BeaconSighting&) const = default;
};

/// The best known location of the target area (where a robot read Ground = target, or a centre estimate).
struct GroundFix {
  Vec2 position;
  int age_cycles = 0;
  int source_slot = 1;
  int fixes = 1;  ///< how many on-ground readings the estimate averages (quality), 1..MaxGroundFixes
  bool operator==(const GroundFix&) const = default;
};

/// A straight stretch of wall the sender's own sensors found (cells of its map that stayed Occupied), so that
/// teammates need not find it again: the points from `start` to `start + length` along +x (or +y) are wall.
struct WallRun {
  Vec2 start;            ///< GPS frame
  bool along_y = false;  ///< the run goes along +y (else along +x)
  double length = 0.0;   ///< units, 0..MaxWallRunLength (0: one point)
  [[nodiscard]] Vec2 end() const { return along_y ? Vec2{start.x, start.y + length} : Vec2{start.x + length, start.y}; }
  bool operator==(const WallRun&) const = default;
};

/// An axis-aligned box around every point the sender knows to lie inside the arena (its own track and what it
/// heard), GPS frame: teammates merge it into their arena frame, so a border guess that one robot's own view
/// cannot refute is refuted by where the others have been.
struct SeenBox {
  Vec2 min;
  Vec2 max;
  bool operator==(const SeenBox&) const = default;
};

/// The leader the sender knows of: the first robot that entered the ground (ties: lowest slot).
struct LeaderClaim {
  int slot = 1;
  int entry_age_cycles = 0;  ///< cycles since that robot entered the ground
  bool operator==(const LeaderClaim&) const = default;
};

/// What the sender knows about one slot being on the ground.
struct GroundReport {
  bool on_ground = false;
  int age_cycles = 0;  ///< age of that knowledge, 0..MaxGroundReportAge
  bool operator==(const GroundReport&) const = default;
};

struct TeamMessage {
  int sender_slot = 1;  ///< 1..MaxSlot, must equal the datagram's From
  int sequence = 0;     ///< sender's cycle count mod SequenceModulo
  TeamMode mode = TeamMode::Quest;
  bool on_ground = false;      ///< the sender's ground sensor reads the target area
  bool all_on_ground = false;  ///< the sender believes the whole team is on the ground
  Vec2 position;               ///< sender's position
  std::optional<double> heading_rad;
  std::vector<BeaconSighting> sightings;  ///< 0..MaxSightingsPerMessage, best first
  std::optional<GroundFix> ground;
  std::optional<double> beacon_dir_rad;  ///< sender's filtered absolute direction to the beacon
  std::optional<LeaderClaim> leader;
  std::uint16_t knows_beacon_mask = 0;  ///< bit k-1: slot k knows the beacon (as far as the sender knows)
  std::uint16_t knows_ground_mask = 0;  ///< bit k-1: slot k knows the ground
  std::array<std::optional<GroundReport>, MaxSlot> ground_table{};  ///< index k-1: slot k
  std::vector<WallRun> walls;  ///< 0..MaxWallRunsPerMessage stretches of wall the sender found
  std::optional<SeenBox> seen;  ///< where the sender knows the arena to be (min <= max)
  /// Per axis (0 = x, 1 = y): the offset (GPS - lab) that the sender's own border hints give, if any.
  std::array<std::optional<double>, 2> frame_offset{};

  /// Paper agreement bit: the sender knows the beacon.
  [[nodiscard]] bool knows_beacon() const { return (knows_beacon_mask >> (sender_slot - 1)) & 1U; }
  /// Paper agreement bit: the sender knows the ground.
  [[nodiscard]] bool knows_ground() const { return (knows_ground_mask >> (sender_slot - 1)) & 1U; }
  /// Paper agreement bit: a leader is elected (as far as the sender knows).
  [[nodiscard]] bool leader_elected() const { return leader.has_value(); }
  /// Paper agreement bit: the sender is the leader.
  [[nodiscard]] bool is_leader() const { return leader && leader->slot == sender_slot; }

  bool operator==(const TeamMessage&) const = default;
};

/// Longest text encode() can produce (all fields present, 560 payload bits); checked at compile time.
inline constexpr std::size_t MaxEncodedLength = 99;
/// Shortest text encode() can produce (no optional field, empty on-ground table).
inline constexpr std::size_t MinEncodedLength = 21;

/// Printable text (<= 100 chars of [0-9A-Za-z_-], "T1" prefix). Preconditions: slots in 1..MaxSlot,
/// at most MaxSightingsPerMessage sightings and MaxWallRunsPerMessage wall runs, finite numbers, a seen box
/// with min <= max on both axes. Coordinates are clamped to the
/// representable range, ages and fixes saturate, masks keep bits 0..MaxSlot-1, the sequence is taken mod.
[[nodiscard]] std::string encode(const TeamMessage& message);
/// Parses a text heard on the radio. Rejects foreign text, bad magic, characters outside the alphabet,
/// wrong length (truncation), bad checksum, reserved bits set and out-of-range values (a seen box with min
/// above max among them).
[[nodiscard]] Result<TeamMessage> decode(std::string_view text);
/// decode() into `out`, reusing its vectors' capacity (no allocation once they have grown); `out` is
/// unspecified after an error.
[[nodiscard]] Status decode_into(std::string_view text, TeamMessage& out);
/// A coordinate as the codec carries it (clamped to the representable range, step CoordinateStep).
[[nodiscard]] double quantise_coordinate(double v);
/// A position as the codec carries it (both coordinates quantised).
[[nodiscard]] Vec2 quantise_position(Vec2 p);
/// A frame offset on one axis as the codec carries it for a sender at `position` (that axis' coordinate).
[[nodiscard]] double quantise_frame_offset(double offset, double position);
/// An angle as the codec carries it, in (-pi, pi].
[[nodiscard]] double quantise_angle(double a);
/// A wall run's wire values (start on the coordinate lattice, length in steps, direction) as one number: two
/// runs that travel as the same bits have the same key.
[[nodiscard]] std::uint64_t wire_key(const WallRun& run);
/// The message as it comes out of decode(encode(message)): every number quantised, clamped, saturated.
[[nodiscard]] TeamMessage quantised(const TeamMessage& message);

}  // namespace tbots::team
