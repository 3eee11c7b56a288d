#include "tbots/core/command_line.hpp"

#include <gtest/gtest.h>

namespace tbots {
namespace {

TEST(CommandLine, SplitsNamesDashesAndInlineValues) {
  auto a = split_option("--port=6000");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->name, "port");
  EXPECT_TRUE(a->double_dash);
  EXPECT_EQ(a->inline_value, std::optional<std::string_view>("6000"));
  auto b = split_option("-pos");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->name, "pos");
  EXPECT_FALSE(b->double_dash);
  EXPECT_FALSE(b->inline_value.has_value());
}

TEST(CommandLine, BareWordsAndALoneDashAreErrors) {
  EXPECT_FALSE(split_option("lab.xml").ok());
  EXPECT_FALSE(split_option("-").ok());
  EXPECT_EQ(split_option("x").error().where, "x");
}

TEST(CommandLine, ParseDoubleIsStrictAndRanged) {
  EXPECT_EQ(parse_double("0.25", 0.0, 1.0), 0.25);
  EXPECT_EQ(parse_double("1", 0.0, 1.0), 1.0);
  EXPECT_EQ(parse_double("1e-1", 0.0, 1.0), 0.1);
  EXPECT_FALSE(parse_double("1.5", 0.0, 1.0));
  EXPECT_FALSE(parse_double("-0.1", 0.0, 1.0));
  EXPECT_FALSE(parse_double("0,5", 0.0, 1.0));
  EXPECT_FALSE(parse_double("0.5x", 0.0, 1.0));
  EXPECT_FALSE(parse_double("", 0.0, 1.0));
  EXPECT_FALSE(parse_double("nan", 0.0, 1.0));
  EXPECT_FALSE(parse_double("inf", 0.0, 1e300));
}

TEST(CommandLine, ParseChoiceTakesOnlyAWholeName) {
  const auto pick = [](std::string_view text) { return parse_choice<int>(text, {{"one", 1}, {"two", 2}}); };
  EXPECT_EQ(pick("one"), 1);
  EXPECT_EQ(pick("two"), 2);
  EXPECT_FALSE(pick("three"));
  EXPECT_FALSE(pick("On"));
  EXPECT_FALSE(pick("one "));
  EXPECT_FALSE(pick(""));
}

}  // namespace
}  // namespace tbots
