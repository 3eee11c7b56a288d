#include <gtest/gtest.h>

#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {
namespace {

// PROTOCOL.md 2.1 (hand-written example in the official layout).
const char* const Example =
    "<Measures Time=\"412\">\n"
    "\t<Sensors Collision=\"No\" Compass=\"-87\" Ground=\"-1\">\n"
    "\t\t<IRSensor Id=\"0\" Value=\"0.6\"/>\n"
    "\t\t<IRSensor Id=\"1\" Value=\"2.3\"/>\n"
    "\t\t<IRSensor Id=\"2\" Value=\"0.4\"/>\n"
    "\t\t<IRSensor Id=\"3\" Value=\"-0.1\"/>\n"
    "\t\t<BeaconSensor Id=\"0\" Value=\"34\"/>\n"
    "\t\t<GPS X=\"851.3\" Y=\"402.6\" />\n"
    "\t\t<Message From=\"2\"><![CDATA[at 12.5 6.0]]></Message>\n"
    "\t\t<Score Score=\"200\" ArrivalTime=\"412\" ReturningTime=\"0\" Collisions=\"1\" Collision=\"False\" "
    "VisitedMask=\"00\" />\n"
    "\t</Sensors>\n"
    "\t<Leds EndLed=\"Off\" ReturningLed=\"Off\" VisitingLed=\"Off\"/>\n"
    "\t<Buttons Start=\"On\" Stop=\"Off\"/>\n"
    "</Measures>\n";

TEST(DecodeMeasures, EveryField) {
  const auto m = decode_measures(std::string(Example) + '\0');
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m->time, 412);
  EXPECT_EQ(m->collision, false);
  EXPECT_EQ(m->compass_deg, -87.0);
  EXPECT_EQ(m->ground, -1);
  EXPECT_EQ(m->ir[0], 0.6);
  EXPECT_EQ(m->ir[3], -0.1);
  ASSERT_EQ(m->beacons.size(), 1U);
  EXPECT_EQ(m->beacons[0].value_deg, 34.0);
  ASSERT_TRUE(m->gps.has_value());
  EXPECT_EQ(m->gps->x, 851.3);
  EXPECT_FALSE(m->gps->dir_deg.has_value());
  ASSERT_EQ(m->messages.size(), 1U);
  EXPECT_EQ(m->messages[0].from, 2);
  EXPECT_EQ(m->messages[0].text, "at 12.5 6.0");
  ASSERT_TRUE(m->score.has_value());
  EXPECT_EQ(m->score->score, 200);
  EXPECT_EQ(m->score->collisions, 1);
  EXPECT_EQ(m->score->visited_mask, "00");
  EXPECT_FALSE(m->leds.end);
  EXPECT_TRUE(m->buttons.start);
  EXPECT_FALSE(m->buttons.stop);
  EXPECT_EQ(encode_measures(*m), Example);
}

TEST(DecodeMeasures, AbsentSensorsAreNullopt) {
  const auto m = decode_measures(
      "<Measures Time=\"0\">\n\t<Sensors>\n\t</Sensors>\n\t<Leds EndLed=\"On\" ReturningLed=\"Off\" "
      "VisitingLed=\"On\"/>\n\t<Buttons Start=\"Off\" Stop=\"On\"/>\n</Measures>\n");
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_FALSE(m->collision.has_value());
  EXPECT_FALSE(m->compass_deg.has_value());
  EXPECT_FALSE(m->ground.has_value());
  for (const auto& ir : m->ir) EXPECT_FALSE(ir.has_value());
  EXPECT_TRUE(m->beacons.empty());
  EXPECT_FALSE(m->gps.has_value());
  EXPECT_FALSE(m->score.has_value());
  EXPECT_TRUE(m->leds.end);
  EXPECT_TRUE(m->leds.visiting);
  EXPECT_TRUE(m->buttons.stop);
}

TEST(DecodeMeasures, NotVisibleGpsDirAndPlainTextMessage) {
  const auto m = decode_measures(
      "<Measures Time=\"5\"><Sensors><BeaconSensor Id=\"0\" Value=\"NotVisible\"/><BeaconSensor Id=\"1\" "
      "Value=\"-12\"/><GPS X=\"1\" Y=\"2\" Dir=\"30\"/><Message From=\"1\">plain</Message><Message "
      "From=\"3\"><![CDATA[x]]></Message></Sensors><Leds EndLed=\"Off\" ReturningLed=\"Off\" "
      "VisitingLed=\"Off\"/><Buttons Start=\"On\" Stop=\"Off\"/></Measures>");
  ASSERT_TRUE(m.ok()) << m.error().message();
  ASSERT_EQ(m->beacons.size(), 2U);
  EXPECT_FALSE(m->beacons[0].value_deg.has_value());
  EXPECT_EQ(m->beacons[1].id, 1);
  EXPECT_EQ(m->beacons[1].value_deg, -12.0);
  EXPECT_EQ(m->gps->dir_deg, 30.0);
  ASSERT_EQ(m->messages.size(), 2U);
  EXPECT_EQ(m->messages[0].text, "plain");
  EXPECT_EQ(m->messages[1].from, 3);
  // The official (never used) GPS Dir layout: two blanks before Dir.
  EXPECT_NE(encode_measures(*m).find("<GPS X=\"1\" Y=\"2\"  Dir=\"30\" />"), std::string::npos);
}

std::string with_sensors(const std::string& sensors) {
  return "<Measures Time=\"1\"><Sensors" + sensors +
         "</Sensors><Leds EndLed=\"Off\" ReturningLed=\"Off\" VisitingLed=\"Off\"/><Buttons Start=\"On\" "
         "Stop=\"Off\"/></Measures>";
}

TEST(DecodeMeasures, ErrorsNameElementAttributeAndWhy) {
  struct Case {
    std::string text;
    const char* where;
    const char* what;
  };
  const Case cases[] = {
      {with_sensors("><IRSensor Id=\"0\" Value=\"abc\"/>"), "Measures/Sensors/IRSensor@Value",
       "not a number: 'abc'"},
      {with_sensors("><IRSensor Id=\"4\" Value=\"1\"/>"), "Measures/Sensors/IRSensor@Id",
       "out of range [0, 3]: '4'"},
      {with_sensors("><IRSensor Id=\"1\" Value=\"1\"/><IRSensor Id=\"1\" Value=\"2\"/>"),
       "Measures/Sensors/IRSensor@Id", "IRSensor 1 given twice"},
      {with_sensors("><IRSensor Value=\"1\"/>"), "Measures/Sensors/IRSensor@Id", "missing attribute"},
      {with_sensors(" Collision=\"True\">"), "Measures/Sensors@Collision", "expected Yes or No, got 'True'"},
      {with_sensors(" Ground=\"0.5\">"), "Measures/Sensors@Ground", "not an integer: '0.5'"},
      {with_sensors("><BeaconSensor Id=\"0\" Value=\"Hidden\"/>"), "Measures/Sensors/BeaconSensor@Value",
       "not a number: 'Hidden'"},
      {with_sensors("><GPS X=\"1\"/>"), "Measures/Sensors/GPS@Y", "missing attribute"},
      {with_sensors("><Message From=\"0\">x</Message>"), "Measures/Sensors/Message@From",
       "out of range [1, 2147483647]: '0'"},
      {with_sensors("><Leds EndLed=\"On\" ReturningLed=\"Off\" VisitingLed=\"Off\"/>"),
       "Measures/Sensors/Leds", "element not allowed here"},
      {"<Measures Time=\"-1\"/>", "Measures@Time", "out of range [0, 9223372036854775807]: '-1'"},
      {"<Measures Time=\"1\"><Leds EndLed=\"Off\" ReturningLed=\"Off\" VisitingLed=\"Off\"/></Measures>",
       "Measures", "missing Sensors element"},
  };
  for (const Case& c : cases) {
    const auto m = decode_measures(c.text);
    ASSERT_FALSE(m.ok()) << c.text;
    EXPECT_EQ(m.error().where, c.where) << c.text;
    EXPECT_EQ(m.error().what, c.what) << c.text;
  }
  EXPECT_FALSE(decode_measures("<Measures Time=\"1\">").ok());
  EXPECT_FALSE(decode_measures("<Reply Status=\"Ok\"/>").ok());
}

TEST(DecodeMeasures, UnknownElementsAndAttributesAreSkipped) {
  const auto m = decode_measures(
      with_sensors(" Extra=\"1\"><LineSensor Value=\"0101\"/><IRSensor Id=\"2\" Value=\"1\" Unit=\"x\"/>"));
  ASSERT_TRUE(m.ok()) << m.error().message();
  EXPECT_EQ(m->ir[2], 1.0);
}

TEST(EncodeMeasures, CdataEndInsideATextStaysWellFormed) {
  Measures m;
  m.messages.push_back(HeardMessage{1, "a]]>b"});
  const std::string text = encode_measures(m);
  const auto back = decode_measures(text);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->messages[0].text, "a]]>b");
}

TEST(EncodeMeasures, BracketsThatEndNoCdataAreCopiedAsTheyAre) {
  // The encoder copies the text in runs up to each ']' or CR: every ']' not starting "]]>" stays one ']'.
  Measures m;
  for (const char* t : {"]", "]]", "a]b]]c", "]]]>", "]>]]", "x]]]]>y"}) {
    m.messages.push_back(HeardMessage{1, t});
  }
  const std::string text = encode_measures(m);
  EXPECT_NE(text.find("<![CDATA[a]b]]c]]>"), std::string::npos) << text;
  EXPECT_NE(text.find("<![CDATA[]]]]]><![CDATA[>]]>"), std::string::npos) << text;  // "]]]>": ']' then "]]>"
  const auto back = decode_measures(text);
  ASSERT_TRUE(back.ok()) << back.error().message();
  ASSERT_EQ(back->messages.size(), m.messages.size());
  for (std::size_t i = 0; i < m.messages.size(); ++i) EXPECT_EQ(back->messages[i].text, m.messages[i].text);
}

TEST(EncodeMeasures, CarriageReturnInsideATextSurvives) {
  // measures_fuzz: <Message From="1">&#13;</Message> decoded to "\r", was written raw inside CDATA and
  // read back as "\n" (end-of-line normalisation applies to CDATA).
  const auto heard = decode_measures(
      "<Measures Time=\"1\"><Sensors><Message From=\"1\">&#13;</Message></Sensors><Leds EndLed=\"Off\" "
      "ReturningLed=\"Off\" VisitingLed=\"Off\"/><Buttons Start=\"On\" Stop=\"Off\"/></Measures>");
  ASSERT_TRUE(heard.ok()) << heard.error().message();
  ASSERT_EQ(heard->messages[0].text, "\r");
  Measures m;
  m.messages.push_back(HeardMessage{1, "a\r\nb]]>\r"});
  const std::string text = encode_measures(m);
  EXPECT_NE(text.find("<![CDATA[a]]>&#13;<![CDATA[\nb]]]]><![CDATA[>]]>&#13;<![CDATA[]]>"), std::string::npos) << text;
  for (const Measures& sent : {*heard, m}) {
    const auto back = decode_measures(encode_measures(sent));
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(back->messages[0].text, sent.messages[0].text);
  }
}

TEST(EncodeMeasures, Latin1BytesPassThrough) {
  Measures m;
  m.messages.push_back(HeardMessage{2, "ol\xe1 \xe9 \xe7"});
  const auto back = decode_measures(encode_measures(m));
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->messages[0].text, "ol\xe1 \xe9 \xe7");
}

}  // namespace
}  // namespace tbots::protocol
