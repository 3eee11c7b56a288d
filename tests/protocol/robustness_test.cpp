// Decoders on damaged input: every prefix and many deterministic byte mutations of real datagrams must give
// a value or an Error, never a crash (run under the sanitizer build too).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/protocol/viewer.hpp"

namespace tbots::protocol {
namespace {

const std::vector<std::string>& samples() {
  static const std::vector<std::string> s = {
      "<Measures Time=\"51\">\n\t<Sensors Collision=\"Yes\" Compass=\"-56\" Ground=\"-1\">\n\t\t<IRSensor "
      "Id=\"3\" "
      "Value=\"0.3\"/>\n\t\t<BeaconSensor Id=\"0\" Value=\"NotVisible\"/>\n\t\t<GPS X=\"845.7\" Y=\"399.7\" "
      "/>\n\t\t"
      "<Message From=\"1\"><![CDATA[both robots say]]></Message>\n\t\t<Score Score=\"0\" ArrivalTime=\"0\" "
      "ReturningTime=\"0\" Collisions=\"0\" Collision=\"False\" VisitedMask=\"0\" />\n\t</Sensors>\n\t<Leds "
      "EndLed=\"Off\" ReturningLed=\"Off\" VisitingLed=\"Off\"/>\n\t<Buttons Start=\"On\" "
      "Stop=\"Off\"/>\n</Measures>\n",
      "<Actions LeftMotor=\"0.02\" RightMotor=\"0.02\"><SensorRequests Ground=\"Yes\" "
      "Beacon0=\"Yes\"/><Say><![CDATA["
      "one datagram]]></Say></Actions>\n",
      "<Robot Name=\"rec1\" Id=\"1\"><IRSensor Id=\"0\" Angle=\"0\"/><IRSensor Id=\"1\" "
      "Angle=\"60\"/></Robot>",
      "<Reply Status=\"Ok\">\n\t<Parameters SimTime=\"1800\" CycleTime=\"50\"\n\t\tCompassNoise=\"2\" "
      "GPS=\"On\" Lab=\"a&amp;b\"\n/>\n</Reply>\n",
      "<Robot Name=\"rec1\" Id=\"1\" Time=\"0\" Score=\"0\" ArrivalTime=\"0\" ReturningTime=\"0\" "
      "Collisions=\"0\" "
      "Collision=\"False\" VisitedMask=\"0\" State=\"Stopped\">\n\t<Position X=\"3.4\" Y=\"7\" "
      "Dir=\"0\"/>\n</Robot>\n",
      "<Lab Name=\"x\" Width=\"28\" Height=\"14\">\n<Beacon X=\"1\" Y=\"2\" Height=\"2\"/>\n<Wall "
      "Height=\"3\">"
      "<Corner X=\"0\" Y=\"0\"/><Corner X=\"1\" Y=\"0\"/><Corner X=\"1\" Y=\"1\"/></Wall>\n<Row Pos=\"1\" "
      "Pattern=\"--+  +--\"/>\n</Lab>\n",
  };
  return s;
}

void decode_everything(const std::string& text) {
  // Results are not checked: any value or Error is fine; the point is no crash, hang or sanitizer report.
  (void)decode_measures(text);
  (void)decode_actions(text);
  (void)decode_registration(text);
  (void)decode_reply(text);
  (void)decode_robot_status(text);
  (void)decode_viewer_command(text);
  (void)parse_lab(text, "fuzz.xml");
  (void)parse_grid(text, "fuzz.xml");
  (void)parse_parameters(text, "fuzz.xml", SimParameters{});
}

TEST(Robustness, EveryPrefixDecodesOrFails) {
  for (const std::string& s : samples()) {
    for (std::size_t n = 0; n <= s.size(); ++n) decode_everything(s.substr(0, n));
  }
  EXPECT_TRUE(decode_measures(samples()[0]).ok());
  EXPECT_FALSE(decode_measures(samples()[0].substr(0, samples()[0].size() / 2)).ok());
}

TEST(Robustness, DeterministicByteMutations) {
  const char alphabet[] = {'<', '>', '/', '"', '=', ' ', '\0', '&', ']', '-', '9', 'a', '\xff', '\n'};
  std::uint64_t state = 0x9E3779B97F4A7C15ULL;  // fixed seed: the same mutations every run
  const auto next = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::size_t>(state >> 33);
  };
  int ok_count = 0;
  for (const std::string& s : samples()) {
    for (int round = 0; round < 400; ++round) {
      std::string m = s;
      const int edits = 1 + static_cast<int>(next() % 3);
      for (int e = 0; e < edits; ++e) m[next() % m.size()] = alphabet[next() % sizeof alphabet];
      decode_everything(m);
      ok_count += decode_measures(m).ok() ? 1 : 0;
    }
  }
  // Some mutations keep the Measures valid (e.g. a digit changed), most do not.
  EXPECT_GT(ok_count, 0);
  EXPECT_LT(ok_count, 400);
}

}  // namespace
}  // namespace tbots::protocol
