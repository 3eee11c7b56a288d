#include "tbots/team/team_message.hpp"

#include <gtest/gtest.h>

#include <bitset>
#include <cmath>
#include <string>
#include <vector>

#include "tbots/core/angles.hpp"
#include "tbots/core/rng.hpp"

namespace tbots::team {
namespace {

int rand_int(Rng& rng, int lo, int hi) {  // inclusive
  return lo + static_cast<int>(rng.next_u64() % static_cast<std::uint64_t>(hi - lo + 1));
}

double rand_coord(Rng& rng) {
  // Mostly the GPS range (offset [0,1000) + lab), sometimes the representable edges.
  const int pick = rand_int(rng, 0, 9);
  if (pick == 0) return MinCoordinate;
  if (pick == 1) return MaxCoordinate;
  return rng.uniform(-20.0, 1060.0);
}

TeamMessage random_message(Rng& rng) {
  TeamMessage m;
  m.sender_slot = rand_int(rng, 1, MaxSlot);
  m.sequence = rand_int(rng, 0, 100000);
  m.mode = static_cast<TeamMode>(rand_int(rng, 0, TeamModeCount - 1));
  m.on_ground = rng.bernoulli(0.5);
  m.all_on_ground = rng.bernoulli(0.5);
  m.position = {rand_coord(rng), rand_coord(rng)};
  if (rng.bernoulli(0.5)) m.heading_rad = rng.uniform(-4.0 * Pi, 4.0 * Pi);
  const int n = rand_int(rng, 0, MaxSightingsPerMessage);
  for (int i = 0; i < n; ++i) {
    m.sightings.push_back(BeaconSighting{{rand_coord(rng), rand_coord(rng)},
                                         rng.uniform(-Pi, Pi),
                                         rand_int(rng, 0, 5000),
                                         rand_int(rng, 1, MaxSlot)});
  }
  if (rng.bernoulli(0.5)) {
    m.ground = GroundFix{{rand_coord(rng), rand_coord(rng)},
                         rand_int(rng, 0, 5000),
                         rand_int(rng, 1, MaxSlot),
                         rand_int(rng, 1, 100)};
  }
  if (rng.bernoulli(0.5)) m.beacon_dir_rad = rng.uniform(-Pi, Pi);
  if (rng.bernoulli(0.5)) m.leader = LeaderClaim{rand_int(rng, 1, MaxSlot), rand_int(rng, 0, 5000)};
  m.knows_beacon_mask = static_cast<std::uint16_t>(rand_int(rng, 0, 511));
  m.knows_ground_mask = static_cast<std::uint16_t>(rand_int(rng, 0, 511));
  for (auto& r : m.ground_table) {
    if (rng.bernoulli(0.6)) r = GroundReport{rng.bernoulli(0.5), rand_int(rng, 0, 100)};
  }
  const int walls = rand_int(rng, 0, MaxWallRunsPerMessage);
  for (int i = 0; i < walls; ++i) {
    m.walls.push_back(WallRun{{rand_coord(rng), rand_coord(rng)}, rng.bernoulli(0.5), rng.uniform(0.0, 8.0)});
  }
  if (rng.bernoulli(0.5)) {
    const Vec2 min{rand_coord(rng), rand_coord(rng)};
    m.seen = SeenBox{min, min + Vec2{rng.uniform(0.0, 40.0), rng.uniform(0.0, 20.0)}};
  }
  // Mostly the sender inside the lab (lab coordinate -2..30), sometimes far outside the carried range.
  for (std::size_t axis = 0; axis < 2; ++axis) {
    if (!rng.bernoulli(0.5)) continue;
    const double position = axis == 0 ? m.position.x : m.position.y;
    const double lab = rng.bernoulli(0.9) ? rng.uniform(-2.0, 30.0) : rng.uniform(-100.0, 100.0);
    m.frame_offset[axis] = position - lab;
  }
  return m;
}

TeamMessage worst_case_message() {
  TeamMessage m;
  m.sender_slot = MaxSlot;
  m.sequence = SequenceModulo - 1;
  m.mode = TeamMode::Done;
  m.on_ground = true;
  m.all_on_ground = true;
  m.position = {MaxCoordinate, MaxCoordinate};
  m.heading_rad = Pi;
  for (int i = 0; i < MaxSightingsPerMessage; ++i) {
    m.sightings.push_back(BeaconSighting{{MaxCoordinate, MaxCoordinate}, Pi, MaxFactAge, MaxSlot});
  }
  m.ground = GroundFix{{MaxCoordinate, MaxCoordinate}, MaxFactAge, MaxSlot, MaxGroundFixes};
  m.beacon_dir_rad = -Pi / 2;
  m.leader = LeaderClaim{MaxSlot, MaxFactAge};
  m.knows_beacon_mask = 0x1FF;
  m.knows_ground_mask = 0x1FF;
  for (auto& r : m.ground_table) r = GroundReport{true, MaxGroundReportAge};
  for (int i = 0; i < MaxWallRunsPerMessage; ++i) {
    m.walls.push_back(WallRun{{MaxCoordinate, MaxCoordinate}, true, MaxWallRunLength});
  }
  m.seen = SeenBox{{MaxCoordinate, MaxCoordinate}, {MaxCoordinate, MaxCoordinate}};
  m.frame_offset = {MaxCoordinate - 3.0, MaxCoordinate - 40.0};
  return m;
}

bool valid_say(const std::string& s) {
  if (s.size() > 100) return false;
  for (const char c : s) {
    if (c < 0x20 || c > 0x7E || c == '<' || c == '&') return false;
  }
  return s.find("]]>") == std::string::npos;
}

TEST(TeamMessage, WorstCaseFitsInOneSay) {
  const std::string s = encode(worst_case_message());
  EXPECT_EQ(s.size(), MaxEncodedLength);
  EXPECT_LE(s.size(), 100U);
  EXPECT_TRUE(valid_say(s));
  const auto d = decode(s);
  ASSERT_TRUE(d.ok()) << d.error().message();
  EXPECT_EQ(*d, quantised(worst_case_message()));
}

TEST(TeamMessage, MinimalMessageHasMinLength) {
  TeamMessage m;
  const std::string s = encode(m);
  EXPECT_EQ(s.size(), MinEncodedLength);
  const auto d = decode(s);
  ASSERT_TRUE(d.ok()) << d.error().message();
  EXPECT_EQ(*d, m);
}

TEST(TeamMessage, RandomMessagesRoundTripExactlyUpToQuantisation) {
  Rng rng(20240601);
  std::size_t longest = 0;
  for (int i = 0; i < 10000; ++i) {
    const TeamMessage m = random_message(rng);
    const std::string s = encode(m);
    ASSERT_TRUE(valid_say(s)) << s;
    ASSERT_LE(s.size(), MaxEncodedLength);
    longest = std::max(longest, s.size());
    const auto d = decode(s);
    ASSERT_TRUE(d.ok()) << d.error().message() << " for " << s;
    const TeamMessage q = quantised(m);
    ASSERT_EQ(*d, q) << s;
    ASSERT_EQ(encode(*d), s);    // decode is the inverse of encode on its image
    ASSERT_EQ(quantised(q), q);  // quantisation is idempotent
  }
  EXPECT_LE(longest, 100U);
}

TEST(TeamMessage, QuantisationKeepsResolution) {
  Rng rng(7);
  for (int i = 0; i < 1000; ++i) {
    const TeamMessage m = random_message(rng);
    const TeamMessage q = quantised(m);
    if (m.position.x > MinCoordinate && m.position.x < MaxCoordinate) {
      EXPECT_LE(std::abs(q.position.x - m.position.x), CoordinateStep / 2 + 1e-12);
    }
    if (m.beacon_dir_rad) {
      EXPECT_LE(std::abs(wrap_pi(*q.beacon_dir_rad - *m.beacon_dir_rad)), Pi / AngleSteps + 1e-12);
      EXPECT_GT(*q.beacon_dir_rad, -Pi);
      EXPECT_LE(*q.beacon_dir_rad, Pi);
    }
  }
  EXPECT_LE(CoordinateStep, 0.1);
  EXPECT_LE(MinCoordinate, -20.0);
  EXPECT_GE(MaxCoordinate, 1100.0);
}

TEST(TeamMessage, ValuesSaturateAndClamp) {
  TeamMessage m;
  m.position = {-1e6, 1e6};
  m.sequence = -1;
  m.ground = GroundFix{{0, 0}, 99999, 2, 500};
  m.ground_table[0] = GroundReport{true, 1000};
  const auto d = decode(encode(m));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->position.x, MinCoordinate);
  EXPECT_EQ(d->position.y, MaxCoordinate);
  EXPECT_EQ(d->sequence, SequenceModulo - 1);
  EXPECT_EQ(d->ground->age_cycles, MaxFactAge);
  EXPECT_EQ(d->ground->fixes, MaxGroundFixes);
  EXPECT_EQ(d->ground_table[0]->age_cycles, MaxGroundReportAge);
}

TEST(TeamMessage, AgreementBitsFollowFields) {
  TeamMessage m;
  m.sender_slot = 3;
  m.knows_beacon_mask = 1U << 2U;
  m.leader = LeaderClaim{3, 10};
  EXPECT_TRUE(m.knows_beacon());
  EXPECT_FALSE(m.knows_ground());
  EXPECT_TRUE(m.leader_elected());
  EXPECT_TRUE(m.is_leader());
  m.leader->slot = 1;
  EXPECT_FALSE(m.is_leader());
}

TEST(TeamMessage, EveryTruncationIsRejected) {
  Rng rng(99);
  int rejected = 0;
  int total = 0;
  for (int i = 0; i < 2000; ++i) {
    const std::string s = encode(random_message(rng));
    for (std::size_t len = 0; len < s.size(); ++len) {
      ++total;
      if (!decode(std::string_view(s).substr(0, len)).ok()) ++rejected;
    }
  }
  EXPECT_EQ(rejected, total);
  EXPECT_GT(total, 50000);
}

TEST(TeamMessage, ExtendedMessagesAreRejected) {
  Rng rng(5);
  for (int i = 0; i < 2000; ++i) {
    const std::string s = encode(random_message(rng));
    EXPECT_FALSE(decode(s + "0").ok());
    EXPECT_FALSE(decode(s + " ").ok());
    EXPECT_FALSE(decode(s.substr(0, s.size() - 3) + "0" + s.substr(s.size() - 3)).ok());
  }
}

TEST(TeamMessage, SingleCharacterCorruptionsAreRejected) {
  Rng rng(31337);
  int rejected = 0;
  const int trials = 100000;
  for (int i = 0; i < trials; ++i) {
    std::string s = encode(random_message(rng));
    const auto pos = static_cast<std::size_t>(rand_int(rng, 0, static_cast<int>(s.size()) - 1));
    char c = s[pos];
    while (c == s[pos]) c = static_cast<char>(rand_int(rng, 0x20, 0x7E));
    s[pos] = c;
    if (!decode(s).ok()) ++rejected;
  }
  RecordProperty("rejected", rejected);
  EXPECT_GE(rejected, trials * 999 / 1000);
  // A CRC-16 catches every burst of <= 16 bits: in fact every single substitution is caught.
  EXPECT_EQ(rejected, trials);
}

TEST(TeamMessage, RandomGarbageIsRejected) {
  Rng rng(4242);
  int accepted = 0;
  for (int i = 0; i < 100000; ++i) {
    std::string s(static_cast<std::size_t>(rand_int(rng, 0, 100)), ' ');
    for (char& c : s) c = static_cast<char>(rand_int(rng, 0x20, 0x7E));
    if (decode(s).ok()) ++accepted;
  }
  EXPECT_EQ(accepted, 0);
}

TEST(TeamMessage, GarbageWithValidMagicAndAlphabetIsAlmostAlwaysRejected) {
  // The hardest garbage: right prefix, only alphabet characters, plausible lengths. Only the CRC-16 and
  // the structural checks stand between it and acceptance, so a rate near 2^-16 per string is expected.
  const std::string alphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz-_";
  Rng rng(777);
  int accepted = 0;
  const int trials = 100000;
  for (int i = 0; i < trials; ++i) {
    std::string s = "T1";
    const int n = rand_int(rng, static_cast<int>(MinEncodedLength), static_cast<int>(MaxEncodedLength)) - 2;
    for (int k = 0; k < n; ++k) s += alphabet[static_cast<std::size_t>(rand_int(rng, 0, 63))];
    if (decode(s).ok()) ++accepted;
  }
  RecordProperty("accepted", accepted);
  EXPECT_LE(accepted, 5);
}

TEST(TeamMessage, ForeignTextIsRejectedWithAReason) {
  for (const std::string& s : std::vector<std::string>{
           "", "hello", "hello from robot 2", "T1", "T1hello", "T2000000000000000000000",
           "R1-100chars:"
           "abcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefgh",
           std::string(100, 'T'), std::string(101, '0')}) {
    const auto d = decode(s);
    ASSERT_FALSE(d.ok()) << s;
    EXPECT_FALSE(d.error().message().empty());
  }
}

// Test-side reimplementation of the documented framing, to forge texts with a valid checksum.
const std::string TestAlphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz-_";

std::string to_bits(const std::string& digits) {
  std::string bits;
  for (const char c : digits) {
    const auto v = TestAlphabet.find(c);
    for (int b = 5; b >= 0; --b) bits += ((v >> static_cast<unsigned>(b)) & 1U) ? '1' : '0';
  }
  return bits;
}

std::string from_bits(const std::string& bits) {
  std::string digits;
  for (std::size_t i = 0; i + 6 <= bits.size(); i += 6) {
    digits += TestAlphabet[std::stoul(bits.substr(i, 6), nullptr, 2)];
  }
  return digits;
}

std::string seal(const std::string& body) {  // CRC-16/CCITT-FALSE as 3 digits
  unsigned crc = 0xFFFF;
  for (const char ch : body) {
    crc ^= static_cast<unsigned>(static_cast<unsigned char>(ch)) << 8U;
    for (int b = 0; b < 8; ++b)
      crc = (crc & 0x8000U) ? ((crc << 1U) ^ 0x1021U) & 0xFFFFU : (crc << 1U) & 0xFFFFU;
  }
  std::string bits = "00";
  for (int b = 15; b >= 0; --b) bits += ((crc >> static_cast<unsigned>(b)) & 1U) ? '1' : '0';
  return body + from_bits(bits);
}

/// The payload of text with bits [offset, offset + value.size()) replaced, resealed.
std::string forge(const std::string& text, std::size_t offset, const std::string& value) {
  std::string bits = to_bits(text.substr(2, text.size() - 5));
  bits.replace(offset, value.size(), value);
  return seal("T1" + from_bits(bits));
}

TEST(TeamMessage, WallRunsTravelWithTheirStartDirectionAndLength) {
  TeamMessage m;
  m.sender_slot = 2;
  m.walls = {WallRun{{840.25, 400.125}, true, 2.4}, WallRun{{841.0, 399.5}, false, 0.0},
             WallRun{{842.0, 398.0}, false, 9.0}};
  const auto d = decode(encode(m));
  ASSERT_TRUE(d.ok()) << d.error().what;
  ASSERT_EQ(d->walls.size(), 3U);
  EXPECT_EQ(d->walls[0].start, (Vec2{840.25, 400.125}));  // on the 1/32 lattice: exact
  EXPECT_TRUE(d->walls[0].along_y);
  EXPECT_NEAR(d->walls[0].length, 2.4, 1e-12);
  EXPECT_NEAR(d->walls[0].end().y, 402.525, 1e-9);
  EXPECT_FALSE(d->walls[1].along_y);
  EXPECT_EQ(d->walls[1].length, 0.0);
  EXPECT_NEAR(d->walls[2].length, MaxWallRunLength, 1e-12);  // saturates at 6.3
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(wire_key(d->walls[k]), wire_key(m.walls[k])) << k;
  EXPECT_NE(wire_key(d->walls[0]), wire_key(d->walls[1]));
  WallRun turned = d->walls[0];
  turned.along_y = false;
  EXPECT_NE(wire_key(turned), wire_key(d->walls[0]));
  TeamMessage bare = m;
  bare.walls.clear();
  EXPECT_EQ(encode(m).size(), encode(bare).size() + 19);  // 3 x 39 bits: 92 -> 209 bits, 16 -> 35 digits
}

TEST(TeamMessage, TheSeenBoxTravelsOnTheCoordinateLattice) {
  TeamMessage m;
  m.sender_slot = 3;
  m.seen = SeenBox{{840.25, 394.0}, {851.5, 401.03}};
  const auto d = decode(encode(m));
  ASSERT_TRUE(d.ok()) << d.error().what;
  ASSERT_TRUE(d->seen.has_value());
  EXPECT_EQ(d->seen->min, (Vec2{840.25, 394.0}));     // on the 1/32 lattice: exact
  EXPECT_EQ(d->seen->max, (Vec2{851.5, 401.03125}));  // 401.03 -> the nearest 1/32
  TeamMessage bare = m;
  bare.seen.reset();
  EXPECT_FALSE(decode(encode(bare))->seen.has_value());
  EXPECT_EQ(encode(m).size(),
            encode(bare).size() + 10);  // 92 -> 156 bits: 16 -> 26 digits (the presence bit is in both)
}

TEST(TeamMessage, FrameOffsetsTravelAsTheSendersLabCoordinate) {
  TeamMessage m;
  m.sender_slot = 2;
  m.position = {512.3, 207.9};
  m.frame_offset = {490.0, std::nullopt};  // the sender at lab x 22.3 (22.29... after quantisation)
  const auto d = decode(encode(m));
  ASSERT_TRUE(d.ok()) << d.error().what;
  ASSERT_TRUE(d->frame_offset[0].has_value());
  EXPECT_FALSE(d->frame_offset[1].has_value());
  EXPECT_NEAR(*d->frame_offset[0], 490.0, FrameLabStep / 2 + 1e-9);
  EXPECT_EQ(*d, quantised(m));
  // Both axes: 9 bits each after the two presence bits.
  TeamMessage both = m;
  both.frame_offset = {490.0, 200.0};
  const auto db = decode(encode(both));
  ASSERT_TRUE(db.ok()) << db.error().what;
  EXPECT_NEAR(*db->frame_offset[1], 200.0, FrameLabStep / 2 + 1e-9);
  TeamMessage none = m;
  none.frame_offset = {};
  EXPECT_EQ(encode(both).size(), encode(none).size() + 3);  // 92 -> 110 bits: 16 -> 19 digits
  // A lab coordinate beyond the carried range saturates: the receiver gets the nearest it can.
  TeamMessage far = m;
  far.frame_offset = {m.position.x - 100.0, m.position.y + 100.0};
  const auto df = decode(encode(far));
  ASSERT_TRUE(df.ok()) << df.error().what;
  EXPECT_NEAR(*df->frame_offset[0], quantise_coordinate(m.position.x) - MaxFrameLab, 1e-9);
  EXPECT_NEAR(*df->frame_offset[1], quantise_coordinate(m.position.y) - MinFrameLab, 1e-9);
}

TEST(TeamMessage, ASeenBoxWithMinAboveMaxIsRejectedEvenWithAValidChecksum) {
  TeamMessage m;
  m.sender_slot = 2;
  m.seen = SeenBox{{100.0, 200.0}, {100.0, 210.0}};
  const std::string s = encode(m);
  ASSERT_TRUE(decode(s).ok());
  // The box follows header (31) + position (32) + masks (27): min x, min y, max x, max y.
  const std::size_t box = 31 + 32 + 27;
  std::string bits = to_bits(s.substr(2, s.size() - 5));
  const std::string max_x = bits.substr(box + 32, 16);
  EXPECT_TRUE(decode(forge(s, box, max_x)).ok());  // min x = max x: still a box
  // max x one lattice step below min x (100 - 1/32).
  const std::string below =
      std::bitset<16>(static_cast<unsigned long long>((100.0 - MinCoordinate) / CoordinateStep) - 1)
          .to_string();
  const auto d = decode(forge(s, box + 32, below));
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().what.find("seen box"), std::string::npos) << d.error().what;
}

TEST(TeamMessage, DecodeIntoAReusedMessageEqualsAFreshDecode) {
  Rng rng(11);
  TeamMessage reused = worst_case_message();  // starts full: every field must be overwritten or cleared
  for (int i = 0; i < 500; ++i) {
    const std::string s = encode(random_message(rng));
    ASSERT_TRUE(decode_into(s, reused).ok());
    ASSERT_EQ(reused, *decode(s)) << s;
  }
  EXPECT_FALSE(decode_into("T1garbage", reused).ok());
}

TEST(TeamMessage, TestFramingMatchesCodec) {
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    const std::string s = encode(random_message(rng));
    EXPECT_EQ(seal(s.substr(0, s.size() - 3)), s);
    EXPECT_EQ(forge(s, 0, ""), s);
  }
}

TEST(TeamMessage, OutOfRangeFieldsAreRejectedEvenWithAValidChecksum) {
  TeamMessage m;
  m.sender_slot = 4;
  m.ground = GroundFix{{10, 10}, 5, 2, 3};
  const std::string s = encode(m);
  ASSERT_TRUE(decode(s).ok());
  // Bit offsets from the layout table: slot 0-3, sequence 4-15, mode 16-19, flags 20-23, presence 24-30.
  EXPECT_TRUE(decode(forge(s, 0, "0100")).ok());    // sanity: same slot re-forged
  EXPECT_TRUE(decode(forge(s, 0, "1001")).ok());    // slot 9 is valid
  EXPECT_FALSE(decode(forge(s, 0, "0000")).ok());   // slot 0
  EXPECT_FALSE(decode(forge(s, 0, "1010")).ok());   // slot 10
  EXPECT_FALSE(decode(forge(s, 0, "1111")).ok());   // slot 15
  EXPECT_FALSE(decode(forge(s, 16, "0101")).ok());  // mode 5 (unknown)
  EXPECT_FALSE(decode(forge(s, 16, "1111")).ok());  // mode 15
  EXPECT_FALSE(decode(forge(s, 22, "01")).ok());    // one wall run that the text does not hold
  EXPECT_FALSE(decode(forge(s, 29, "11")).ok());    // 3 sightings
  EXPECT_FALSE(decode(forge(s, 28, "1")).ok());     // a seen box that the text does not hold
  // Ground fix starts after header (31) + position (32): x16 y16 age12 source4 fixes6.
  const std::size_t g = 63;
  EXPECT_EQ(to_bits(s.substr(2, s.size() - 5)).substr(g + 44, 4), "0010");  // source slot 2 as encoded
  EXPECT_FALSE(decode(forge(s, g + 44, "0000")).ok());                      // ground source slot 0
  EXPECT_FALSE(decode(forge(s, g + 48, "000000")).ok());                    // zero fixes
  // Non-zero padding bits in the last payload digit (with a heading: 154 bits in 26 digits).
  m.heading_rad = 1.0;
  const std::string padded = encode(m);
  ASSERT_TRUE(decode(padded).ok());
  std::string bits = to_bits(padded.substr(2, padded.size() - 5));
  const std::size_t used = 31 + 32 + 10 + 54 + 27;
  ASSERT_LT(used, bits.size());
  bits[bits.size() - 1] = '1';
  EXPECT_FALSE(decode(seal("T1" + from_bits(bits))).ok());
}

}  // namespace
}  // namespace tbots::team
