#include "support/jsonl.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tbots::test {
namespace {

TEST(Jsonl, FlatObjectWithEveryValueKind) {
  const JsonObject o =
      parse_flat_json_object(R"({"a": "x\"y\\z\n", "n": -1.5e2, "t": true, "f": false, "z": null})");
  EXPECT_EQ(o.at("a").text, "x\"y\\z\n");
  EXPECT_EQ(o.at("n").kind, JsonScalar::Kind::Number);
  EXPECT_DOUBLE_EQ(o.at("n").number, -150.0);
  EXPECT_TRUE(o.at("t").boolean);
  EXPECT_EQ(o.at("f").kind, JsonScalar::Kind::Bool);
  EXPECT_FALSE(o.at("f").boolean);
  EXPECT_EQ(o.at("z").kind, JsonScalar::Kind::Null);
}

TEST(Jsonl, LowCodePointsBecomeSingleBytes) {
  const JsonObject o = parse_flat_json_object(R"({"d": "\u0000ol\u00e1\u00ff", "u": "\u20ac", "r": "é"})");
  EXPECT_EQ(o.at("d").text, std::string("\0ol\xe1\xff", 5));
  EXPECT_EQ(o.at("u").text, "\xe2\x82\xac");  // U+20AC stays UTF-8
  EXPECT_EQ(o.at("r").text, "\xe9");          // raw UTF-8 e-acute is U+00E9
}

TEST(Jsonl, RejectsNestingAndGarbage) {
  EXPECT_THROW(parse_flat_json_object(R"({"a": {"b": 1}})"), std::runtime_error);
  EXPECT_THROW(parse_flat_json_object(R"({"a": 1} x)"), std::runtime_error);
  EXPECT_THROW(parse_flat_json_object(R"({"a": "\q"})"), std::runtime_error);
}

TEST(Jsonl, ReadsRecordLinesAndNamesTheBadLine) {
  const auto path = (std::filesystem::temp_directory_path() / "tbots_jsonl_test.jsonl").string();
  {
    std::ofstream out(path);
    out << R"({"t_ms": 3.5, "dir": "sim->robot", "robot": 2, "port": 6000, "sim_time": 7, "data": "<A/>\u0000"})"
        << "\n";
    out << R"({"t_ms": 4, "dir": "robot->sim", "robot": 1, "port": 6000, "sim_time": null, "data": "x", "note": "n"})"
        << "\n";
  }
  const auto records = read_jsonl(path);
  ASSERT_EQ(records.size(), 2U);
  EXPECT_EQ(records[0].dir, "sim->robot");
  EXPECT_EQ(records[0].robot, 2);
  EXPECT_EQ(records[0].sim_time, 7);
  EXPECT_EQ(records[0].data, std::string("<A/>\0", 5));
  EXPECT_FALSE(records[1].sim_time.has_value());
  EXPECT_EQ(records[1].note, "n");
  EXPECT_EQ(records[1].line, 2);
  {
    std::ofstream out(path, std::ios::app);
    out << "{\"t_ms\": }\n";
  }
  try {
    (void)read_jsonl(path);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace tbots::test
