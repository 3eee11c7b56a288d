#include "tbots/team/team_message.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "tbots/core/angles.hpp"

// Layout: "T1" + payload + checksum. The payload is one bit string, fields in the fixed order below,
// packed MSB first into 6-bit digits (the last digit padded with zero bits, which decode checks):
//
//   field                 bits  when
//   sender slot             4   always (1..9)
//   sequence               12   always (cycle mod 4096)
//   mode                    4   always (0..TeamModeCount-1)
//   flags                   4   always: on_ground, all_on_ground, wall run count (2 bits, 0..3)
//   presence                7   always: heading, ground, beacon_dir, leader, seen box, sighting count (2
//   bits) position x, y       16+16   always (fixed point, step 1/32 from -128) heading                10 if
//   present (2*pi/1024 steps) sighting        x,y 16+16   per sighting (0..2):
//                   dir    10
//                   age    12
//                   source  4
//   ground          x,y 16+16   if present
//                   age    12
//                   source  4
//                   fixes   6   (1..63)
//   beacon dir             10   if present
//   leader   slot 4, age   12   if present
//   knows-beacon mask       9   always (bit k-1 = slot k)
//   knows-ground mask       9   always
//   ground-table mask       9   always, then per set slot in ascending order: on_ground 1, age 6
//   wall run        x,y 16+16   per wall run (0..3)
//                   along_y 1
//                   length  6   (steps of 0.1)
//   seen box   min x,y 16+16   if present
//              max x,y 16+16
//   frame presence          2   always: x offset, y offset (added last: the offsets above stay put)
//   frame offset x, y     9+9   if present: the sender's lab coordinate (quantised position - offset),
//                               step 1/8 from -16
//
// The checksum is CRC-16/CCITT-FALSE of every character before it ("T1" included), as 3 digits
// (2 zero bits + 16 bits). A single changed character is a burst of at most 8 bits, which a CRC-16
// always detects; a truncated or extended text has the wrong length for its own presence bits.
//
// Character set, by construction: the output is "T1" followed by digits of Alphabet only, and
// Alphabet (checked at compile time below) holds only [0-9A-Za-z_-]: printable (0x21..0x7E), no space,
// no ']' (so never "]]>"), no '<', '>', '&', no quotes.

namespace tbots::team {
namespace {

constexpr std::string_view Magic = "T1";
constexpr std::string_view Alphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz-_";
constexpr int BitsPerDigit = 6;
constexpr int ChecksumDigits = 3;

constexpr bool alphabet_is_safe() {
  if (Alphabet.size() != 64) return false;
  for (std::size_t i = 0; i < Alphabet.size(); ++i) {
    const char c = Alphabet[i];
    const bool alnum = (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
    if (!alnum && c != '-' && c != '_') return false;
    for (std::size_t j = i + 1; j < Alphabet.size(); ++j) {
      if (Alphabet[j] == c) return false;
    }
  }
  for (const char c : Magic) {
    if (!((c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z'))) return false;
  }
  return true;
}
static_assert(alphabet_is_safe(), "the team alphabet must be 64 distinct characters of [0-9A-Za-z_-]");

// Field widths (bits).
constexpr int SlotBits = 4;
constexpr int SequenceBits = 12;
constexpr int ModeBits = 4;
constexpr int FlagBits = 4;
constexpr int PresenceBits = 7;
constexpr int CoordBits = 16;
constexpr int AngleBits = 10;
constexpr int AgeBits = 12;
constexpr int FixesBits = 6;
constexpr int MaskBits = MaxSlot;
constexpr int ReportAgeBits = 6;
constexpr int WallCountBits = 2;
constexpr int WallLengthBits = 6;
constexpr int FrameLabBits = 9;

static_assert((1 << SequenceBits) == SequenceModulo);
static_assert((1 << AngleBits) == AngleSteps);
static_assert((1 << AgeBits) - 1 == MaxFactAge);
static_assert((1 << ReportAgeBits) - 1 == MaxGroundReportAge);
static_assert((1 << FixesBits) - 1 == MaxGroundFixes);
static_assert(TeamModeCount <= (1 << ModeBits));
static_assert(MaxSlot < (1 << SlotBits));
static_assert(MaxWallRunsPerMessage < (1 << WallCountBits));
static_assert(MaxWallRunLength == ((1 << WallLengthBits) - 1) * WallRunLengthStep);
static_assert(MaxFrameLab == MinFrameLab + ((1 << FrameLabBits) - 1) * FrameLabStep);

constexpr int HeaderBits = SlotBits + SequenceBits + ModeBits + FlagBits + PresenceBits + 2 * CoordBits;
constexpr int SightingBits = 2 * CoordBits + AngleBits + AgeBits + SlotBits;
constexpr int GroundBits = 2 * CoordBits + AgeBits + SlotBits + FixesBits;
constexpr int LeaderBits = SlotBits + AgeBits;
constexpr int ReportBits = 1 + ReportAgeBits;
constexpr int TailMinBits = 3 * MaskBits;
constexpr int WallRunBits = 2 * CoordBits + 1 + WallLengthBits;
constexpr int SeenBoxBits = 4 * CoordBits;
constexpr int FramePresenceBits = 2;

constexpr std::size_t length_for_bits(int payload_bits) {
  const int digits = (payload_bits + BitsPerDigit - 1) / BitsPerDigit;
  return Magic.size() + static_cast<std::size_t>(digits) + ChecksumDigits;
}

constexpr int MaxPayloadBits = HeaderBits + AngleBits + MaxSightingsPerMessage * SightingBits + GroundBits +
                               AngleBits + LeaderBits + TailMinBits + MaxSlot * ReportBits +
                               MaxWallRunsPerMessage * WallRunBits + SeenBoxBits + FramePresenceBits +
                               2 * FrameLabBits;
constexpr int MinPayloadBits = HeaderBits + TailMinBits + FramePresenceBits;
static_assert(length_for_bits(MaxPayloadBits) <= 100, "worst-case team message exceeds the 100-char Say");
static_assert(length_for_bits(MaxPayloadBits) == MaxEncodedLength, "update MaxEncodedLength in the header");
static_assert(length_for_bits(MinPayloadBits) == MinEncodedLength, "update MinEncodedLength in the header");

// CRC-16/CCITT-FALSE a byte at a time: every robot checks four messages per cycle.
constexpr std::array<std::uint16_t, 256> make_crc_table() {
  std::array<std::uint16_t, 256> t{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    auto crc = static_cast<std::uint16_t>(i << 8U);
    for (int b = 0; b < 8; ++b) {
      crc = (crc & 0x8000U) != 0 ? static_cast<std::uint16_t>((crc << 1U) ^ 0x1021U)
                                 : static_cast<std::uint16_t>(crc << 1U);
    }
    t[i] = crc;
  }
  return t;
}
constexpr std::array<std::uint16_t, 256> CrcTable = make_crc_table();

constexpr std::uint16_t crc16(std::string_view s) {
  std::uint16_t crc = 0xFFFF;
  for (const char ch : s) {
    const auto top = static_cast<std::size_t>(((crc >> 8U) ^ static_cast<unsigned char>(ch)) & 0xFFU);
    crc = static_cast<std::uint16_t>((crc << 8U) ^ CrcTable[top]);
  }
  return crc;
}
static_assert(crc16("123456789") == 0x29B1, "CRC-16/CCITT-FALSE check value");

constexpr std::array<int, 128> make_digit_table() {
  std::array<int, 128> t{};
  for (int& v : t) v = -1;
  for (std::size_t i = 0; i < Alphabet.size(); ++i)
    t[static_cast<unsigned char>(Alphabet[i])] = static_cast<int>(i);
  return t;
}
constexpr std::array<int, 128> DigitOf = make_digit_table();

class BitWriter {
 public:
  /// `capacity`: the characters to make room for at once (a message grows one digit at a time).
  explicit BitWriter(std::size_t capacity = 0) { out_.reserve(capacity); }
  void put(std::uint32_t value, int bits) {
    assert(bits > 0 && bits <= 24 && value < (1U << bits));
    acc_ = (acc_ << bits) | value;
    n_ += bits;
    while (n_ >= BitsPerDigit) {
      n_ -= BitsPerDigit;
      out_.push_back(Alphabet[(acc_ >> n_) & 63U]);
    }
    acc_ &= (1ULL << n_) - 1ULL;
  }
  void put_bool(bool b) { put(b ? 1U : 0U, 1); }
  /// Pads the last digit with zero bits.
  std::string finish() {
    if (n_ > 0) put(0, BitsPerDigit - n_);
    return std::move(out_);
  }

 private:
  std::uint64_t acc_ = 0;
  int n_ = 0;
  std::string out_;
};

class BitReader {
 public:
  explicit BitReader(std::string_view digits) : digits_(digits) {}
  /// False once the text ran out (then every later get returns 0).
  [[nodiscard]] bool ok() const { return ok_; }
  [[gnu::always_inline]] std::uint32_t get(int bits) {
    while (n_ < bits) {
      if (pos_ >= digits_.size()) {
        ok_ = false;
        return 0;
      }
      const int d = DigitOf[static_cast<unsigned char>(digits_[pos_++]) & 127U];
      acc_ = (acc_ << BitsPerDigit) | static_cast<std::uint64_t>(d);
      n_ += BitsPerDigit;
    }
    n_ -= bits;
    const auto v = static_cast<std::uint32_t>((acc_ >> n_) & ((1ULL << bits) - 1ULL));
    acc_ &= (1ULL << n_) - 1ULL;
    return v;
  }
  bool get_bool() { return get(1) != 0; }
  [[nodiscard]] std::size_t digits_used() const { return pos_; }
  /// The unread bits of the current digit (padding).
  [[nodiscard]] std::uint64_t leftover() const { return acc_; }

 private:
  std::string_view digits_;
  std::size_t pos_ = 0;
  std::uint64_t acc_ = 0;
  int n_ = 0;
  bool ok_ = true;
};

std::uint32_t coord_to_q(double v) {
  assert(std::isfinite(v) && "team message coordinate must be finite");
  const double q = std::round((v - MinCoordinate) / CoordinateStep);
  return static_cast<std::uint32_t>(std::clamp(q, 0.0, 65535.0));
}
double q_to_coord(std::uint32_t q) {
  return MinCoordinate + static_cast<double>(q) * CoordinateStep;
}

// A frame offset as the sender's lab coordinate on that axis, against its position as teammates decode it.
std::uint32_t frame_to_q(double offset, double position) {
  assert(std::isfinite(offset) && "team message frame offset must be finite");
  const double lab = quantise_coordinate(position) - offset;
  const double q = std::round((lab - MinFrameLab) / FrameLabStep);
  return static_cast<std::uint32_t>(std::clamp(q, 0.0, static_cast<double>((1 << FrameLabBits) - 1)));
}
double q_to_frame(std::uint32_t q, double decoded_position) {
  return decoded_position - (MinFrameLab + static_cast<double>(q) * FrameLabStep);
}

constexpr double AngleStep = 2.0 * Pi / AngleSteps;
std::uint32_t angle_to_q(double a) {
  assert(std::isfinite(a) && "team message angle must be finite");
  const auto q = static_cast<long>(std::lround(wrap_pi(a) / AngleStep));
  return static_cast<std::uint32_t>(((q % AngleSteps) + AngleSteps) % AngleSteps);
}
double q_to_angle(std::uint32_t q) {
  const auto qi = static_cast<int>(q);
  return (qi <= AngleSteps / 2 ? qi : qi - AngleSteps) * AngleStep;
}

std::uint32_t sat(int v, int max) {
  return static_cast<std::uint32_t>(std::clamp(v, 0, max));
}
std::uint32_t slot_q(int slot) {
  assert(slot >= 1 && slot <= MaxSlot && "team message slot out of 1..MaxSlot");
  return static_cast<std::uint32_t>(slot);
}
constexpr std::uint16_t MaskAll = (1U << MaskBits) - 1U;

std::uint32_t length_to_q(double length) {
  assert(std::isfinite(length) && "team message wall run length must be finite");
  const double q = std::round(length / WallRunLengthStep);
  return static_cast<std::uint32_t>(std::clamp(q, 0.0, static_cast<double>((1 << WallLengthBits) - 1)));
}

Error bad(std::string what) {
  return Error{"team message", std::move(what)};
}

}  // namespace

std::string encode(const TeamMessage& m) {
  assert(m.sightings.size() <= static_cast<std::size_t>(MaxSightingsPerMessage));
  assert(m.walls.size() <= static_cast<std::size_t>(MaxWallRunsPerMessage));
  assert((!m.seen || (m.seen->min.x <= m.seen->max.x && m.seen->min.y <= m.seen->max.y)) &&
         "team message seen box must have min <= max");
  BitWriter w(MaxEncodedLength);
  w.put(slot_q(m.sender_slot), SlotBits);
  w.put(static_cast<std::uint32_t>(((m.sequence % SequenceModulo) + SequenceModulo) % SequenceModulo),
        SequenceBits);
  w.put(static_cast<std::uint32_t>(m.mode), ModeBits);
  w.put_bool(m.on_ground);
  w.put_bool(m.all_on_ground);
  w.put(static_cast<std::uint32_t>(m.walls.size()), WallCountBits);
  w.put_bool(m.heading_rad.has_value());
  w.put_bool(m.ground.has_value());
  w.put_bool(m.beacon_dir_rad.has_value());
  w.put_bool(m.leader.has_value());
  w.put_bool(m.seen.has_value());
  w.put(static_cast<std::uint32_t>(m.sightings.size()), 2);
  w.put(coord_to_q(m.position.x), CoordBits);
  w.put(coord_to_q(m.position.y), CoordBits);
  if (m.heading_rad) w.put(angle_to_q(*m.heading_rad), AngleBits);
  for (const BeaconSighting& s : m.sightings) {
    w.put(coord_to_q(s.position.x), CoordBits);
    w.put(coord_to_q(s.position.y), CoordBits);
    w.put(angle_to_q(s.dir_rad), AngleBits);
    w.put(sat(s.age_cycles, MaxFactAge), AgeBits);
    w.put(slot_q(s.source_slot), SlotBits);
  }
  if (m.ground) {
    w.put(coord_to_q(m.ground->position.x), CoordBits);
    w.put(coord_to_q(m.ground->position.y), CoordBits);
    w.put(sat(m.ground->age_cycles, MaxFactAge), AgeBits);
    w.put(slot_q(m.ground->source_slot), SlotBits);
    w.put(std::max(1U, sat(m.ground->fixes, MaxGroundFixes)), FixesBits);
  }
  if (m.beacon_dir_rad) w.put(angle_to_q(*m.beacon_dir_rad), AngleBits);
  if (m.leader) {
    w.put(slot_q(m.leader->slot), SlotBits);
    w.put(sat(m.leader->entry_age_cycles, MaxFactAge), AgeBits);
  }
  w.put(m.knows_beacon_mask & MaskAll, MaskBits);
  w.put(m.knows_ground_mask & MaskAll, MaskBits);
  std::uint32_t table_mask = 0;
  for (int k = 0; k < MaxSlot; ++k) {
    if (m.ground_table[static_cast<std::size_t>(k)]) table_mask |= 1U << k;
  }
  w.put(table_mask, MaskBits);
  for (const auto& r : m.ground_table) {
    if (!r) continue;
    w.put_bool(r->on_ground);
    w.put(sat(r->age_cycles, MaxGroundReportAge), ReportAgeBits);
  }
  for (const WallRun& run : m.walls) {
    w.put(coord_to_q(run.start.x), CoordBits);
    w.put(coord_to_q(run.start.y), CoordBits);
    w.put_bool(run.along_y);
    w.put(length_to_q(run.length), WallLengthBits);
  }
  if (m.seen) {
    for (const Vec2 corner : {m.seen->min, m.seen->max}) {
      w.put(coord_to_q(corner.x), CoordBits);
      w.put(coord_to_q(corner.y), CoordBits);
    }
  }
  w.put_bool(m.frame_offset[0].has_value());
  w.put_bool(m.frame_offset[1].has_value());
  if (m.frame_offset[0]) w.put(frame_to_q(*m.frame_offset[0], m.position.x), FrameLabBits);
  if (m.frame_offset[1]) w.put(frame_to_q(*m.frame_offset[1], m.position.y), FrameLabBits);
  std::string text;
  text.reserve(MaxEncodedLength);
  text += Magic;
  text += w.finish();
  BitWriter c;
  c.put(crc16(text), 18);
  text += c.finish();
  assert(text.size() <= MaxEncodedLength);
  return text;
}

Status decode_into(std::string_view text, TeamMessage& m) {
  if (text.size() < MinEncodedLength) return bad("too short (" + std::to_string(text.size()) + " chars)");
  if (text.size() > MaxEncodedLength) return bad("too long (" + std::to_string(text.size()) + " chars)");
  if (text.substr(0, Magic.size()) != Magic) return bad("bad magic");
  for (std::size_t i = Magic.size(); i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 128 || DigitOf[c] < 0) return bad("character outside the alphabet at " + std::to_string(i));
  }
  const std::string_view body = text.substr(0, text.size() - ChecksumDigits);
  BitReader r(body.substr(Magic.size()));
  // Every field is set below; the vectors keep their capacity (no allocation for a reused message).
  m.sightings.clear();
  m.walls.clear();
  m.heading_rad.reset();
  m.ground.reset();
  m.beacon_dir_rad.reset();
  m.leader.reset();
  m.seen.reset();
  m.frame_offset = {};
  m.ground_table = {};
  m.sender_slot = static_cast<int>(r.get(SlotBits));
  m.sequence = static_cast<int>(r.get(SequenceBits));
  const std::uint32_t mode = r.get(ModeBits);
  m.on_ground = r.get_bool();
  m.all_on_ground = r.get_bool();
  const std::uint32_t n_walls = r.get(WallCountBits);
  const bool has_heading = r.get_bool();
  const bool has_ground = r.get_bool();
  const bool has_beacon_dir = r.get_bool();
  const bool has_leader = r.get_bool();
  const bool has_seen = r.get_bool();
  const std::uint32_t n_sightings = r.get(2);
  if (!r.ok()) return bad("truncated header");
  if (n_sightings > static_cast<std::uint32_t>(MaxSightingsPerMessage)) return bad("too many sightings");
  if (mode >= static_cast<std::uint32_t>(TeamModeCount)) return bad("unknown mode " + std::to_string(mode));
  m.mode = static_cast<TeamMode>(mode);
  bool slots_ok = m.sender_slot >= 1 && m.sender_slot <= MaxSlot;
  const auto check_slot = [&](std::uint32_t s) {
    if (s < 1 || s > static_cast<std::uint32_t>(MaxSlot)) slots_ok = false;
    return static_cast<int>(s);
  };
  m.position.x = q_to_coord(r.get(CoordBits));
  m.position.y = q_to_coord(r.get(CoordBits));
  if (has_heading) m.heading_rad = q_to_angle(r.get(AngleBits));
  for (std::uint32_t i = 0; i < n_sightings; ++i) {
    BeaconSighting s;
    s.position.x = q_to_coord(r.get(CoordBits));
    s.position.y = q_to_coord(r.get(CoordBits));
    s.dir_rad = q_to_angle(r.get(AngleBits));
    s.age_cycles = static_cast<int>(r.get(AgeBits));
    s.source_slot = check_slot(r.get(SlotBits));
    m.sightings.push_back(s);
  }
  bool fixes_ok = true;
  if (has_ground) {
    GroundFix g;
    g.position.x = q_to_coord(r.get(CoordBits));
    g.position.y = q_to_coord(r.get(CoordBits));
    g.age_cycles = static_cast<int>(r.get(AgeBits));
    g.source_slot = check_slot(r.get(SlotBits));
    g.fixes = static_cast<int>(r.get(FixesBits));
    fixes_ok = g.fixes >= 1;
    m.ground = g;
  }
  if (has_beacon_dir) m.beacon_dir_rad = q_to_angle(r.get(AngleBits));
  if (has_leader) {
    LeaderClaim l;
    l.slot = check_slot(r.get(SlotBits));
    l.entry_age_cycles = static_cast<int>(r.get(AgeBits));
    m.leader = l;
  }
  m.knows_beacon_mask = static_cast<std::uint16_t>(r.get(MaskBits));
  m.knows_ground_mask = static_cast<std::uint16_t>(r.get(MaskBits));
  const std::uint32_t table_mask = r.get(MaskBits);
  for (int k = 0; k < MaxSlot; ++k) {
    if ((table_mask >> k) & 1U) {
      GroundReport g;
      g.on_ground = r.get_bool();
      g.age_cycles = static_cast<int>(r.get(ReportAgeBits));
      m.ground_table[static_cast<std::size_t>(k)] = g;
    }
  }
  for (std::uint32_t i = 0; i < n_walls; ++i) {
    WallRun run;
    run.start.x = q_to_coord(r.get(CoordBits));
    run.start.y = q_to_coord(r.get(CoordBits));
    run.along_y = r.get_bool();
    run.length = static_cast<double>(r.get(WallLengthBits)) * WallRunLengthStep;
    m.walls.push_back(run);
  }
  bool seen_ok = true;
  if (has_seen) {
    SeenBox b;
    b.min.x = q_to_coord(r.get(CoordBits));
    b.min.y = q_to_coord(r.get(CoordBits));
    b.max.x = q_to_coord(r.get(CoordBits));
    b.max.y = q_to_coord(r.get(CoordBits));
    seen_ok = b.min.x <= b.max.x && b.min.y <= b.max.y;
    m.seen = b;
  }
  const bool has_frame_x = r.get_bool();
  const bool has_frame_y = r.get_bool();
  if (has_frame_x) m.frame_offset[0] = q_to_frame(r.get(FrameLabBits), m.position.x);
  if (has_frame_y) m.frame_offset[1] = q_to_frame(r.get(FrameLabBits), m.position.y);
  if (!r.ok()) return bad("truncated");
  if (r.digits_used() + Magic.size() != body.size()) return bad("wrong length");
  if (r.leftover() != 0) return bad("non-zero padding");
  BitReader c(text.substr(body.size()));
  const std::uint32_t crc = c.get(18);
  if (crc != crc16(body)) return bad("checksum mismatch");
  if (!slots_ok) return bad("slot out of 1.." + std::to_string(MaxSlot));
  if (!fixes_ok) return bad("ground fix with zero fixes");
  if (!seen_ok) return bad("seen box with min above max");
  return ok_status();
}

Result<TeamMessage> decode(std::string_view text) {
  TeamMessage m;
  if (Status s = decode_into(text, m); !s.ok()) return s.error();
  return m;
}

std::uint64_t wire_key(const WallRun& run) {
  return (std::uint64_t{coord_to_q(run.start.x)} << 32U) | (std::uint64_t{coord_to_q(run.start.y)} << 8U) |
         (run.along_y ? 128U : 0U) | length_to_q(run.length);
}

double quantise_coordinate(double v) {
  return q_to_coord(coord_to_q(v));
}
Vec2 quantise_position(Vec2 p) {
  return {quantise_coordinate(p.x), quantise_coordinate(p.y)};
}
double quantise_frame_offset(double offset, double position) {
  return q_to_frame(frame_to_q(offset, position), quantise_coordinate(position));
}
double quantise_angle(double a) {
  return q_to_angle(angle_to_q(a));
}

TeamMessage quantised(const TeamMessage& m) {
  TeamMessage q = m;
  q.sequence = ((m.sequence % SequenceModulo) + SequenceModulo) % SequenceModulo;
  q.position = quantise_position(m.position);
  if (q.heading_rad) q.heading_rad = quantise_angle(*q.heading_rad);
  for (BeaconSighting& s : q.sightings) {
    s.position = quantise_position(s.position);
    s.dir_rad = quantise_angle(s.dir_rad);
    s.age_cycles = static_cast<int>(sat(s.age_cycles, MaxFactAge));
  }
  if (q.ground) {
    q.ground->position = quantise_position(q.ground->position);
    q.ground->age_cycles = static_cast<int>(sat(q.ground->age_cycles, MaxFactAge));
    q.ground->fixes = static_cast<int>(std::max(1U, sat(q.ground->fixes, MaxGroundFixes)));
  }
  if (q.beacon_dir_rad) q.beacon_dir_rad = quantise_angle(*q.beacon_dir_rad);
  if (q.leader) q.leader->entry_age_cycles = static_cast<int>(sat(q.leader->entry_age_cycles, MaxFactAge));
  q.knows_beacon_mask &= MaskAll;
  q.knows_ground_mask &= MaskAll;
  for (auto& r : q.ground_table) {
    if (r) r->age_cycles = static_cast<int>(sat(r->age_cycles, MaxGroundReportAge));
  }
  for (WallRun& run : q.walls) {
    run.start = quantise_position(run.start);
    run.length = static_cast<double>(length_to_q(run.length)) * WallRunLengthStep;
  }
  if (q.seen) q.seen = SeenBox{quantise_position(q.seen->min), quantise_position(q.seen->max)};
  if (q.frame_offset[0]) q.frame_offset[0] = quantise_frame_offset(*q.frame_offset[0], m.position.x);
  if (q.frame_offset[1]) q.frame_offset[1] = quantise_frame_offset(*q.frame_offset[1], m.position.y);
  return q;
}

}  // namespace tbots::team
