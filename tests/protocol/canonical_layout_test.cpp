// The Measures fast path (protocol/canonical_layout.hpp) against the full parser: whatever it accepts it
// must read exactly as the tree does, and it must accept what the simulators actually send.
#include "protocol/canonical_layout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>

#include "shared_files.hpp"
#include "support/jsonl.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {
namespace {

namespace fs = std::filesystem;
using detail::decode_actions_tree;
using detail::decode_canonical_actions;
using detail::decode_canonical_measures;
using detail::decode_measures_tree;

/// A Measures with every optional part drawn at random; numbers with few digits (as %g writes them).
Measures random_measures(std::mt19937& rng) {
  std::uniform_int_distribution<int> coin(0, 1);
  std::uniform_int_distribution<int> small(-1800, 1800);
  const auto num = [&] { return small(rng) / 10.0; };
  Measures m;
  m.time = std::uniform_int_distribution<int>(0, 5000)(rng);
  if (coin(rng)) m.collision = coin(rng) == 1;
  if (coin(rng)) m.compass_deg = small(rng) / 10;
  if (coin(rng)) m.ground = std::uniform_int_distribution<int>(-1, 3)(rng);
  for (auto& ir : m.ir) {
    if (coin(rng)) ir = std::abs(num()) / 10.0;
  }
  for (int b = 0; b < std::uniform_int_distribution<int>(0, 2)(rng); ++b) {
    m.beacons.push_back(BeaconReading{b, coin(rng) ? std::optional<double>(small(rng) / 10) : std::nullopt});
  }
  if (coin(rng))
    m.gps = Gps{num() + 800.0, num() + 400.0, coin(rng) ? std::optional<double>(num()) : std::nullopt};
  const std::string alphabet = "abcXYZ0189 .,:;!?#$%'()*+-/=@[]^_{|}~";
  for (int k = 0; k < std::uniform_int_distribution<int>(0, 5)(rng); ++k) {
    std::string text;
    for (int c = 0; c < std::uniform_int_distribution<int>(0, 100)(rng); ++c) {
      text += alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
    }
    m.messages.push_back(HeardMessage{std::uniform_int_distribution<int>(1, 5)(rng), text});
  }
  m.leds = Leds{coin(rng) == 1, coin(rng) == 1, coin(rng) == 1};
  m.buttons = Buttons{coin(rng) == 1, coin(rng) == 1};
  return m;
}

/// `text` with one character replaced by, or preceded by, one of `tricky`, or deleted (drawn from `rng`).
std::string mutated(std::string text, std::string_view tricky, std::mt19937& rng) {
  const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
  const char c = tricky[std::uniform_int_distribution<std::size_t>(0, tricky.size() - 1)(rng)];
  switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
    case 0:
      text[at] = c;
      break;
    case 1:
      text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), c);
      break;
    default:
      text.erase(at, 1);
      break;
  }
  return text;
}

/// Ten mutations of each base text: whatever `quick` (a fast path) still accepts, `tree` must accept too and
/// read the same; both outcomes must occur often (the check compares something, the fast path refuses).
template <class Quick, class Tree>
void check_mutations(const std::vector<std::string>& bases, std::string_view tricky, std::mt19937& rng,
                     Quick quick, Tree tree) {
  int accepted = 0;
  int rejected = 0;
  for (const std::string& base : bases) {
    for (int k = 0; k < 10; ++k) {
      const std::string text = mutated(base, tricky, rng);
      const auto fast = quick(text);
      if (!fast) {
        ++rejected;
        continue;
      }
      const auto full = tree(text);
      ASSERT_TRUE(full.ok()) << full.error().message() << "\n" << text;
      EXPECT_EQ(*fast, *full) << text;
      ++accepted;
    }
  }
  EXPECT_GT(accepted, 200);
  EXPECT_GT(rejected, 200);
}

bool needs_escaping(const Measures& m) {
  return std::any_of(m.messages.begin(), m.messages.end(),
                     [](const HeardMessage& h) { return h.text.find("]]>") != std::string::npos; });
}

TEST(MeasuresFastPath, ReadsWhatTheEncoderWritesAsTheTreeDoes) {
  std::mt19937 rng(20261214);
  int fast = 0;
  for (int i = 0; i < 2000; ++i) {
    const Measures m = random_measures(rng);
    const std::string text = encode_measures(m);
    const auto tree = decode_measures_tree(text);
    ASSERT_TRUE(tree.ok()) << tree.error().message() << "\n" << text;
    const std::optional<Measures> quick = decode_canonical_measures(text);
    if (needs_escaping(m)) {
      EXPECT_FALSE(quick.has_value()) << text;  // split CDATA sections: left to the tree
      continue;
    }
    ASSERT_TRUE(quick.has_value()) << text;
    EXPECT_EQ(*quick, *tree) << text;
    ++fast;
  }
  EXPECT_GT(fast, 1500);
}

TEST(MeasuresFastPath, MutatedTextIsReadAsTheTreeReadsItOrLeftToIt) {
  // Single-character changes, insertions and deletions of encoder output: whatever the fast path still
  // accepts, the tree must accept too and read the same.
  std::mt19937 rng(7);
  std::vector<std::string> bases;
  for (int i = 0; i < 1000; ++i) bases.push_back(encode_measures(random_measures(rng)));
  check_mutations(bases, "0123456789\"<>/= \t\n\r&;]!-+.eEAaXY", rng, decode_canonical_measures,
                  decode_measures_tree);
}

TEST(MeasuresFastPath, LeavesEverythingUnusualToTheTree) {
  Measures m;
  m.ir[1] = 0.5;
  m.messages.push_back(HeardMessage{2, "hello"});
  const std::string plain = encode_measures(m);
  ASSERT_TRUE(decode_canonical_measures(plain).has_value());
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = plain;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::string cases[] = {
      replace("<IRSensor Id=\"1\"", "<IRSensor Id=\"1\" Value=\"0.1\"/>\n\t\t<IRSensor Id=\"1\""),  // twice
      replace("hello", "hel\rlo"),                    // a CR: the tree turns it into LF
      replace("<![CDATA[hello]]>", "hello"),          // plain text, not CDATA
      replace("Value=\"0.5\"", "Value=\"&#48;.5\""),  // an entity
      replace("\t</Sensors>",
              "\t\t<Score Score=\"0\" ArrivalTime=\"0\" ReturningTime=\"0\" Collisions=\"0\" "
              "Collision=\"False\" VisitedMask=\"0\" />\n\t</Sensors>"),
      replace("<Measures Time", "<?xml version=\"1.0\"?><Measures Time"),
      replace("\t<Leds", "  <Leds"),  // other whitespace
      plain + " ",                    // anything after the end
  };
  for (const std::string& text : cases) {
    EXPECT_FALSE(decode_canonical_measures(text).has_value()) << text;
  }
}

TEST(MeasuresFastPath, TakesTheOfficialSimulatorsMeasuresAsTheTreeReadsThem) {
  TBOTS_SKIP_IF_MISSING(test::recordings_dir());
  int measures = 0;
  int fast = 0;
  for (const std::string folder : {"official-2014-coop", "official-2022"}) {
    for (const auto& e : fs::directory_iterator(test::recordings_dir() / folder)) {
      if (e.path().extension() != ".jsonl") continue;
      for (const tbots::test::RecordedDatagram& d : tbots::test::read_jsonl(e.path().string())) {
        if (d.dir != "sim->robot" || d.data.rfind("<Measures", 0) != 0) continue;
        ++measures;
        const std::string_view text = strip_nuls(d.data);
        const auto tree = decode_measures_tree(text);
        ASSERT_TRUE(tree.ok()) << e.path() << ":" << d.line << ": " << tree.error().message();
        const std::optional<Measures> quick = decode_canonical_measures(text);
        // A Score, or a Say text outside printable ASCII (d_say sends "olá"): left to the tree.
        const bool ascii = std::all_of(text.begin(), text.end(), [](char c) {
          return (c >= ' ' && c <= '~') || c == '\t' || c == '\n';
        });
        if (text.find("<Score") != std::string::npos || !ascii) {
          EXPECT_FALSE(quick.has_value()) << e.path() << ":" << d.line;
          continue;
        }
        ASSERT_TRUE(quick.has_value()) << e.path() << ":" << d.line << " not in the official layout?\n"
                                       << d.data;
        EXPECT_EQ(*quick, *tree) << e.path() << ":" << d.line;
        ++fast;
      }
    }
  }
  EXPECT_GT(measures, 100);
  EXPECT_GT(fast, 100);
}

Actions random_actions(std::mt19937& rng) {
  std::uniform_int_distribution<int> coin(0, 1);
  const auto power = [&] { return std::uniform_int_distribution<int>(-150, 150)(rng) / 1000.0; };
  Actions a;
  if (coin(rng)) a.left_motor = power();
  if (coin(rng)) a.right_motor = power();
  for (std::optional<bool>* led : {&a.end_led, &a.returning_led, &a.visiting_led}) {
    if (coin(rng)) *led = coin(rng) == 1;
  }
  const char* names[] = {"IRSensor0", "IRSensor1", "IRSensor2", "IRSensor3",
                         "Beacon0",   "Compass",   "Ground",    "Collision"};
  for (int k = 0; k < std::uniform_int_distribution<int>(0, 4)(rng); ++k) {
    a.sensor_requests.emplace_back(names[std::uniform_int_distribution<int>(0, 7)(rng)]);
  }
  if (coin(rng)) {
    const std::string alphabet = "T1abcXYZ0189 .,:;!?#$%'()*+-/=@[]^_{|}~";
    std::string say;
    for (int c = 0; c < std::uniform_int_distribution<int>(0, 100)(rng); ++c) {
      say += alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
    }
    if (say.find("]]>") == std::string::npos) a.say = say;
  }
  return a;
}

TEST(ActionsFastPath, ReadsWhatTheEncoderWritesAsTheTreeDoes) {
  std::mt19937 rng(14);
  for (int i = 0; i < 2000; ++i) {
    const Actions a = random_actions(rng);
    const auto text = encode_actions(a);
    ASSERT_TRUE(text.ok()) << text.error().message();
    const auto tree = decode_actions_tree(*text);
    ASSERT_TRUE(tree.ok()) << tree.error().message() << "\n" << *text;
    const std::optional<Actions> quick = decode_canonical_actions(*text);
    ASSERT_TRUE(quick.has_value()) << *text;
    EXPECT_EQ(*quick, *tree) << *text;
    EXPECT_EQ(*quick, a) << *text;
  }
}

TEST(ActionsFastPath, MutatedTextIsReadAsTheTreeReadsItOrLeftToIt) {
  std::mt19937 rng(15);
  std::vector<std::string> bases;
  for (int i = 0; i < 1000; ++i) {
    const auto base = encode_actions(random_actions(rng));
    ASSERT_TRUE(base.ok());
    bases.push_back(*base);
  }
  check_mutations(bases, "0123456789\"<>/= \t\n\r&;]![-+.eEOnYs", rng, decode_canonical_actions,
                  decode_actions_tree);
}

TEST(ActionsFastPath, LeavesOtherLayoutsToTheTree) {
  // What other agents write (the official sample agent puts blanks between elements), and the odd cases.
  const std::string cases[] = {
      "<Actions LeftMotor=\"0.1\" RightMotor=\"0.1\"/>",  // ok: the fast path
      "<Actions RightMotor=\"0.1\" LeftMotor=\"0.1\"/>",
      "<Actions LeftMotor=\"0.1\" RightMotor=\"0.1\">\n<SensorRequests IRSensor0=\"Yes\"/>\n</Actions>",
      "<Actions><SensorRequests IRSensor0=\"No\"/></Actions>",
      "<Actions><SensorRequests/></Actions>",
      "<Actions EndLed=\"on\"/>",
      "<Actions><Say>plain text</Say></Actions>",
      "<Actions><Say><![CDATA[a\rb]]></Say></Actions>",
      "<Actions><Say><![CDATA[a]]></Say><Say><![CDATA[b]]></Say></Actions>",
      "<SensorRequests Compass=\"Yes\"/>",
      "<Actions/> ",
  };
  EXPECT_TRUE(decode_canonical_actions(cases[0]).has_value());
  for (std::size_t i = 1; i < std::size(cases); ++i) {
    EXPECT_FALSE(decode_canonical_actions(cases[i]).has_value()) << cases[i];
    // ... and decode_actions still reads them (or refuses them) as before.
    const auto full = decode_actions(cases[i]);
    const auto tree = decode_actions_tree(cases[i]);
    ASSERT_EQ(full.ok(), tree.ok()) << cases[i];
    if (full.ok()) {
      EXPECT_EQ(*full, *tree) << cases[i];
    }
  }
}

TEST(ActionsFastPath, TakesTheRecordedActionsOfOurLayoutAsTheTreeReadsThem) {
  TBOTS_SKIP_IF_MISSING(test::recordings_dir());
  int actions = 0;
  for (const std::string folder : {"official-2014-coop", "official-2022"}) {
    for (const auto& e : fs::directory_iterator(test::recordings_dir() / folder)) {
      if (e.path().extension() != ".jsonl") continue;
      for (const tbots::test::RecordedDatagram& d : tbots::test::read_jsonl(e.path().string())) {
        if (d.dir != "robot->sim" || d.data.rfind("<Actions", 0) != 0) continue;
        const std::string_view text = strip_nuls(std::string_view(d.data).substr(0, 1023));
        const std::optional<Actions> quick = decode_canonical_actions(text);
        if (!quick) continue;  // another layout: the tree's business, tested elsewhere
        const auto tree = decode_actions_tree(text);
        ASSERT_TRUE(tree.ok()) << e.path() << ":" << d.line << ": " << tree.error().message();
        EXPECT_EQ(*quick, *tree) << e.path() << ":" << d.line;
        ++actions;
      }
    }
  }
  EXPECT_GT(actions, 10);
}

}  // namespace
}  // namespace tbots::protocol
