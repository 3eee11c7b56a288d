#include "tbots/sim_server/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace tbots::sim_server {
namespace {

TEST(JsonQuote, PlainTextIsQuotedAsIs) { EXPECT_EQ(json_quote("abc 123"), "\"abc 123\""); }

TEST(JsonQuote, EscapesQuotesBackslashesAndControls) {
  EXPECT_EQ(json_quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_quote("l1\nl2\tx\r"), "\"l1\\nl2\\tx\\r\"");
  EXPECT_EQ(json_quote(std::string("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
  EXPECT_EQ(json_quote(std::string("a\0b", 3)), "\"a\\u0000b\"");
  EXPECT_EQ(json_quote("\b\f"), "\"\\b\\f\"");
}

TEST(JsonQuote, HighBytesAreLatin1CodePoints) {
  // "olá" as Latin-1 bytes and as UTF-8 bytes: every byte >= 0x7F becomes its own \u00XX, so the output is
  // always ASCII (valid UTF-8) whatever the input.
  EXPECT_EQ(json_quote("ol\xe1"), "\"ol\\u00e1\"");
  EXPECT_EQ(json_quote("\xc3\xa1"), "\"\\u00c3\\u00a1\"");
  EXPECT_EQ(json_quote("\x7f"), "\"\\u007f\"");
}

TEST(JsonQuote, CdataTerminatorAndAngleBracketsNeedNoEscape) {
  EXPECT_EQ(json_quote("a]]>b<c>&"), "\"a]]>b<c>&\"");
}

TEST(JsonNumber, ShortestRoundTrip) {
  EXPECT_EQ(json_number(0.0), "0");
  EXPECT_EQ(json_number(3.4), "3.4");
  EXPECT_EQ(json_number(-0.1), "-0.1");
  EXPECT_EQ(json_number(1e-7), "1e-07");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(json_number(third)), third);
}

TEST(JsonNumber, NonFiniteIsNull) {
  EXPECT_EQ(json_number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
}

TEST(JsonWriter, NestedObjectsAndArraysGetCommas) {
  JsonWriter w;
  w.begin_object();
  w.key("a").value(1);
  w.key("b").begin_array().value(true).value(false).null().end_array();
  w.key("c").begin_object().key("x").value(2.5).key("s").value("q\"").end_object();
  w.key("e").begin_array().end_array();
  w.end_object();
  EXPECT_EQ(w.str(), R"({"a":1,"b":[true,false,null],"c":{"x":2.5,"s":"q\""},"e":[]})");
}

TEST(JsonWriter, OptionalsAndIntegerTypes) {
  JsonWriter w;
  w.begin_array();
  w.value(std::optional<long>{});
  w.value(std::optional<long>{42});
  w.value(std::optional<std::string>{"t"});
  w.value(-7L).value(18446744073709551615ULL);
  w.end_array();
  EXPECT_EQ(w.str(), R"([null,42,"t",-7,18446744073709551615])");
}

TEST(JsonWriter, TakeResets) {
  JsonWriter w;
  w.begin_object().key("k").value("v").end_object();
  EXPECT_EQ(w.take(), R"({"k":"v"})");
  w.begin_array().value(1).end_array();
  EXPECT_EQ(w.take(), "[1]");
}

TEST(JsonWriter, KeysAreEscaped) {
  JsonWriter w;
  w.begin_object().key("a\"b").value(1).end_object();
  EXPECT_EQ(w.str(), R"({"a\"b":1})");
}

}  // namespace
}  // namespace tbots::sim_server
