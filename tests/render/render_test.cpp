#include <gtest/gtest.h>

#include <pugixml.hpp>
#include <string>

#include "render/synthetic_trace.hpp"
#include "tbots/render/json.hpp"
#include "tbots/render/picture.hpp"
#include "tbots/render/trace.hpp"

namespace tbots::render {
namespace {

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

Lab test_lab() {
  Lab lab;
  lab.name = "test <lab> & co";
  lab.width = 28;
  lab.height = 14;
  lab.beacons.push_back(Beacon{{23.5, 6}, 2.0});
  lab.targets.push_back(Target{{23.5, 6}, 2.0});
  lab.walls.push_back(Wall{1.0, {{11, 7}, {16, 7}, {16, 7.5}, {11, 7.5}}});
  lab.walls.push_back(Wall{3.0, {{19, 3}, {19.5, 3}, {19.5, 11}, {19, 11}}});
  return lab;
}

// ---- JSON reader ----

TEST(JsonReader, ReadsNestedValuesInOrder) {
  const auto v = parse_json(R"( {"a": [1, -2.5e2, true, false, null], "b": {"c": "x\"y\\z\n"}, "a": 3} )");
  ASSERT_TRUE(v.ok()) << v.error().message();
  const JsonValue* a = v->find("a");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(a->as_array(), nullptr);
  const auto& arr = *a->as_array();
  ASSERT_EQ(arr.size(), 5U);
  EXPECT_EQ(arr[0].as_number(), 1.0);
  EXPECT_EQ(arr[1].as_number(), -250.0);
  EXPECT_EQ(arr[2].as_bool(), true);
  EXPECT_EQ(arr[3].as_bool(), false);
  EXPECT_TRUE(arr[4].is_null());
  EXPECT_EQ(*v->find("b")->find("c")->as_string(), "x\"y\\z\n");
  EXPECT_EQ(v->as_object()->size(), 3U);  // the duplicate is kept; find() gives the first
  EXPECT_EQ(v->find("missing"), nullptr);
  EXPECT_EQ(arr[0].find("a"), nullptr);  // not an object
  EXPECT_EQ(arr[0].as_string(), nullptr);
}

TEST(JsonReader, DecodesUnicodeEscapesToUtf8) {
  const auto v = parse_json(R"(["\u00e9", "\u20ac", "\ud83d\ude00", "\u0041"])");
  ASSERT_TRUE(v.ok()) << v.error().message();
  const auto& a = *v->as_array();
  EXPECT_EQ(*a[0].as_string(), "\xC3\xA9");
  EXPECT_EQ(*a[1].as_string(), "\xE2\x82\xAC");
  EXPECT_EQ(*a[2].as_string(), "\xF0\x9F\x98\x80");
  EXPECT_EQ(*a[3].as_string(), "A");
}

TEST(JsonReader, RejectsMalformedTextWithTheOffset) {
  for (const char* bad : {"", "{", "[1,]", "{\"a\" 1}", "{\"a\":1,}", "01", "1.", "-", "1e", "tru", "\"abc",
                          "\"\\x\"", "\"\\ud800\"", "[1] 2", "{1:2}", "nul", "\"a\nb\"", "1e999"}) {
    const auto v = parse_json(bad);
    EXPECT_FALSE(v.ok()) << "accepted: " << bad;
  }
  const auto v = parse_json("[1, 2, x]");
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().where, "JSON offset 7");
}

TEST(JsonReader, LimitsTheNesting) {
  EXPECT_TRUE(parse_json(std::string(60, '[') + std::string(60, ']')).ok());
  EXPECT_FALSE(parse_json(std::string(100, '[') + std::string(100, ']')).ok());
}

TEST(JsonReader, ReadsTheSimulatorResultFile) {
  const std::string text =
      R"({"lab":"t-bots default","seed":3,"final_cycle":150,"team":{"all_in_target":true,"all_in_cycle":812},)"
      R"("robots":[{"slot":1,"name":"tbot1","state":"Running","entered_target_cycle":null,"finished_cycle":null,)"
      R"("collisions":2,"score":100}],"end_reason":"sim_time"})";
  const auto v = parse_json(text);
  ASSERT_TRUE(v.ok());
  const MatchInfo info = match_info_from_result(*v);
  EXPECT_EQ(info.seed, 3U);
  EXPECT_TRUE(info.all_in_known);
  EXPECT_EQ(info.all_in_cycle, 812);
  EXPECT_EQ(v->find("robots")->as_array()->at(0).find("collisions")->as_number(), 2.0);
}

TEST(JsonWriterHelpers, QuoteAndNumberReadBack) {
  const std::string s = "a\"b\\c\n\x01</script>";
  const auto v = parse_json(json_quote(s));
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(*v->as_string(), s);
  EXPECT_EQ(json_quote(s).find('<'), std::string::npos);
  EXPECT_EQ(json_number(0.1), "0.1");
  EXPECT_EQ(json_number(1e300 * 1e300), "null");
  EXPECT_EQ(parse_json(json_number(2.0 / 3.0))->as_number(), 2.0 / 3.0);
}

// ---- trace ----

TEST(Trace, ReadsRobotsEventsAndDecodesModesFromTheTeamMessage) {
  const auto t = parse_trace(testing::synthetic_trace(3, 30), "t.jsonl");
  ASSERT_TRUE(t.ok()) << t.error().message();
  ASSERT_EQ(t->frames.size(), 31U);
  EXPECT_EQ(t->slots(), (std::vector<int>{1, 2, 3}));
  const TraceFrame& f = t->frames[15];
  EXPECT_EQ(f.time, 15);
  ASSERT_EQ(f.robots.size(), 3U);
  EXPECT_EQ(f.robots[1].name, "tbot2");
  EXPECT_NEAR(f.robots[1].position.x, 2.0 + 0.15 * 15, 1e-12);
  EXPECT_EQ(f.robots[1].mode, team::TeamMode::BeaconFound);
  EXPECT_EQ(t->frames[0].robots[0].mode, std::nullopt);  // said null
  EXPECT_EQ(t->frames[29].robots[2].mode, team::TeamMode::GroundAccess);
  ASSERT_EQ(t->frames[10].events.size(), 1U);
  EXPECT_EQ(t->frames[10].events[0].kind, "CollisionStarted");
  EXPECT_EQ(t->frames[10].events[0].slot, 1);
}

TEST(Trace, ModeKeyWinsAndForeignSayHasNoMode) {
  const std::string text =
      R"({"cycle":1,"time":5,"robots":[{"slot":1,"x":1,"y":2,"dir_deg":0,"said":"hello","mode":"GroundFound"},)"
      R"({"slot":2,"x":1,"y":2,"dir_deg":0,"said":"hello","heard":["T1x"]},{"slot":3,"x":1,"y":2,"dir_deg":0,"mode":4}]})"
      "\n\n";
  const auto t = parse_trace(text, "t");
  ASSERT_TRUE(t.ok()) << t.error().message();
  ASSERT_EQ(t->frames.size(), 1U);
  EXPECT_EQ(t->frames[0].robots[0].mode, team::TeamMode::GroundFound);
  EXPECT_EQ(t->frames[0].robots[1].mode, std::nullopt);
  EXPECT_TRUE(t->frames[0].robots[1].heard);
  EXPECT_FALSE(t->frames[0].robots[0].heard);
  EXPECT_EQ(t->frames[0].robots[2].mode, team::TeamMode::Done);
}

TEST(Trace, ErrorsNameFileLineAndKey) {
  const std::string text =
      "{\"cycle\":1,\"time\":0,\"robots\":[]}\n{\"cycle\":2,\"time\":1,\"robots\":[{\"slot\":1,\"x\":\"a\"}]}"
      "\n";
  const auto t = parse_trace(text, "m.jsonl");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message(), "m.jsonl:2: x: not a number");
  const auto bad = parse_trace("{\"cycle\":1}\n", "m.jsonl");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(), "m.jsonl:1: time: missing");
  EXPECT_FALSE(parse_trace("not json\n", "m").ok());
  EXPECT_FALSE(load_trace("/nonexistent/trace.jsonl").ok());
}

TEST(Trace, AllInTimeIsTheFirstTimeEveryBodyIsInside) {
  Lab lab = test_lab();
  lab.targets[0] = Target{{6.5, 5}, 2.0};
  // Robots at y 3, 5, 7 (+ a sine): a body is inside when |c - (6.5,5)| <= 1.5, only robot 2 ever is.
  const auto t = parse_trace(testing::synthetic_trace(3, 60), "t");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(all_in_time(*t, lab), std::nullopt);
  lab.targets[0] = Target{{6.5, 5}, 8.0};
  const auto time = all_in_time(*t, lab);
  ASSERT_TRUE(time.has_value());
  EXPECT_GT(*time, 0);
  for (const TraceRobot& r : t->frames[static_cast<std::size_t>(*time)].robots) {
    EXPECT_LE(distance(r.position, lab.targets[0].position), 7.5);
  }
}

// ---- SVG ----

TEST(Svg, HasOnePathPerRobotTheTargetAndIsWellFormedXml) {
  const auto t = parse_trace(testing::synthetic_trace(5, 90), "t");
  ASSERT_TRUE(t.ok());
  MatchInfo info;
  info.seed = 42;
  info.all_in_known = true;
  info.all_in_cycle = 812;
  const std::string svg = render_svg(test_lab(), *t, info);

  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_string(svg.c_str());
  ASSERT_TRUE(parsed) << parsed.description() << " at " << parsed.offset;
  const pugi::xml_node root = doc.child("svg");
  ASSERT_TRUE(root);
  EXPECT_STREQ(root.attribute("xmlns").value(), "http://www.w3.org/2000/svg");

  EXPECT_EQ(doc.select_nodes("//g[@class='robot-path']").size(), 5U);
  EXPECT_EQ(doc.select_nodes("//g[@class='final']").size(), 5U);
  EXPECT_EQ(doc.select_nodes("//g[@class='start']").size(), 5U);
  const pugi::xml_node target = doc.select_node("//circle[@class='target']").node();
  ASSERT_TRUE(target);
  EXPECT_DOUBLE_EQ(target.attribute("r").as_double(), 2.0 * 32.0);
  const pugi::xml_node body = doc.select_node("//circle[@class='target-body']").node();
  ASSERT_TRUE(body);
  EXPECT_DOUBLE_EQ(body.attribute("r").as_double(), 1.5 * 32.0);
  EXPECT_TRUE(body.attribute("stroke-dasharray"));
  EXPECT_EQ(doc.select_nodes("//polygon[@class='wall']").size(), 2U);
  EXPECT_EQ(doc.select_nodes("//polygon[@class='beacon']").size(), 1U);
  EXPECT_EQ(doc.select_nodes("//g[@class='collision']").size(), 1U);
  // Three modes along each path, each its own coloured polyline.
  EXPECT_EQ(
      doc.select_nodes("//g[@class='robot-path'][@data-slot='3']/polyline[@class='mode mode-Quest']").size(),
      1U);
  EXPECT_EQ(
      doc.select_nodes("//g[@class='robot-path'][@data-slot='3']/polyline[@class='mode mode-BeaconFound']")
          .size(),
      1U);
  EXPECT_EQ(
      doc.select_nodes("//g[@class='robot-path'][@data-slot='3']/polyline[@class='mode mode-GroundAccess']")
          .size(),
      1U);
  // Sparse radio marks: 90 cycles of talk, one mark per 50 cycles.
  EXPECT_EQ(doc.select_nodes("//circle[@class='said'][@data-slot='2']").size(), 2U);
  const std::string title = doc.select_node("//text[@class='title']").node().child_value();
  EXPECT_NE(title.find("test <lab> & co"), std::string::npos);
  EXPECT_NE(title.find("seed 42"), std::string::npos);
  EXPECT_NE(title.find("all in at cycle 812"), std::string::npos);
  // Legend: both wall heights of the lab and the border's.
  EXPECT_EQ(doc.select_nodes("//rect[@class='legend-wall']").size(), 3U);
}

TEST(Svg, PathsStartAtTheStartPoseAndEndAtTheFinalPose) {
  const auto t = parse_trace(testing::synthetic_trace(2, 40), "t");
  ASSERT_TRUE(t.ok());
  const std::string svg = render_svg(test_lab(), *t, MatchInfo{});
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str()));
  const pugi::xml_node under =
      doc.select_node("//g[@class='robot-path'][@data-slot='1']/polyline[@class='underlay']").node();
  const std::string points = under.attribute("points").value();
  const double y0 = 14.0 - (3.0 + 0.5 * std::sin(1.0));
  const std::string first = points.substr(0, points.find(' '));
  EXPECT_EQ(first.substr(0, 6), "80.00,");
  EXPECT_NEAR(std::stod(first.substr(6)), 40.0 + y0 * 32.0, 0.006);
  const TraceRobot& last = t->frames.back().robots[0];
  const pugi::xml_node final_disc = doc.select_node("//g[@class='final'][@data-slot='1']/circle").node();
  EXPECT_NEAR(final_disc.attribute("cx").as_double(), 16.0 + last.position.x * 32.0, 0.01);
  EXPECT_NE(points.find(final_disc.attribute("cx").value()), std::string::npos);
  const std::string title = doc.select_node("//text[@class='title']").node().child_value();
  EXPECT_NE(title.find("seed ?"), std::string::npos);
  EXPECT_NE(title.find("not all in"), std::string::npos);
}

TEST(Svg, StartPosesFromTheGridWin) {
  const auto t = parse_trace(testing::synthetic_trace(1, 5), "t");
  ASSERT_TRUE(t.ok());
  MatchInfo info;
  info.starts.push_back(GridPosition{{10, 10}, 90});
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(render_svg(test_lab(), *t, info).c_str()));
  const pugi::xml_node c = doc.select_node("//g[@class='start']/circle").node();
  EXPECT_DOUBLE_EQ(c.attribute("cx").as_double(), 16.0 + 320.0);
  EXPECT_DOUBLE_EQ(c.attribute("cy").as_double(), 40.0 + 4.0 * 32.0);
}

TEST(Svg, EmptyTraceStillDrawsTheMaze) {
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(render_svg(test_lab(), Trace{}, MatchInfo{}).c_str()));
  EXPECT_EQ(doc.select_nodes("//g[@class='robot-path']").size(), 0U);
  EXPECT_EQ(doc.select_nodes("//circle[@class='target']").size(), 1U);
}

TEST(PictureOptions, Validate) {
  EXPECT_TRUE(PictureOptions{}.validate().ok());
  PictureOptions o;
  o.scale_px = 0;
  EXPECT_FALSE(o.validate().ok());
  o = PictureOptions{};
  o.marker_every = 0;
  EXPECT_FALSE(o.validate().ok());
}

// ---- HTML ----

TEST(Html, IsSelfContainedAndCarriesEveryFrame) {
  const auto t = parse_trace(testing::synthetic_trace(5, 40), "t");
  ASSERT_TRUE(t.ok());
  const std::string html = render_html(test_lab(), *t, MatchInfo{});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0U);
  EXPECT_EQ(count(html, "src="), 0);
  EXPECT_EQ(count(html, "href="), 0);
  EXPECT_EQ(count(html, "<script>"), 1);
  EXPECT_EQ(count(html, "</script>"), 1);  // the lab name and data cannot close the script early
  EXPECT_NE(html.find("id=\"play\""), std::string::npos);
  EXPECT_NE(html.find("id=\"speed\""), std::string::npos);
  EXPECT_NE(html.find("id=\"slider\""), std::string::npos);
  // The data object parses as JSON and holds 41 times and 5 robots with aligned columns.
  const std::size_t begin = html.find("const DATA = ") + 13;
  const std::size_t end = html.find(";\n(function", begin);
  ASSERT_NE(end, std::string::npos);
  const auto data = parse_json(std::string_view(html).substr(begin, end - begin));
  ASSERT_TRUE(data.ok()) << data.error().message();
  EXPECT_EQ(data->find("times")->as_array()->size(), 41U);
  const auto& robots = *data->find("robots")->as_array();
  ASSERT_EQ(robots.size(), 5U);
  EXPECT_EQ(robots[4].find("x")->as_array()->size(), 41U);
  EXPECT_EQ(robots[4].find("m")->as_array()->back().as_number(), 3.0);  // GroundAccess
  EXPECT_EQ(*robots[4].find("name")->as_string(), "tbot5");
}

}  // namespace
}  // namespace tbots::render
