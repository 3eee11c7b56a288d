#include "protocol/number_format.hpp"

#include <gtest/gtest.h>

namespace tbots::protocol::detail {
namespace {

TEST(NumberFormat, PercentGLikeTheSimulator) {
  EXPECT_EQ(format_g(0.1), "0.1");
  EXPECT_EQ(format_g(100.0), "100");
  EXPECT_EQ(format_g(-0.1), "-0.1");
  EXPECT_EQ(format_g(843.6), "843.6");
  EXPECT_EQ(format_g(90.0009), "90.0009");
  EXPECT_EQ(format_g(1234567.0), "1.23457e+06");
  EXPECT_EQ(format_g(-180.0), "-180");
  EXPECT_EQ(format_f(3.14159265358979), "3.141593");
}

TEST(NumberFormat, StrictNumbers) {
  EXPECT_EQ(parse_number("-0.1"), -0.1);
  EXPECT_EQ(parse_number("1e+02"), 100.0);
  EXPECT_EQ(parse_number("+3"), 3.0);
  EXPECT_EQ(parse_number("28.000000"), 28.0);
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("abc"));
  EXPECT_FALSE(parse_number(" 1"));
  EXPECT_FALSE(parse_number("1 "));
  EXPECT_FALSE(parse_number("0,1"));
  EXPECT_FALSE(parse_number("inf"));
  EXPECT_FALSE(parse_number("nan"));
  EXPECT_FALSE(parse_number("0x10"));
  EXPECT_FALSE(parse_number("+-1"));
}

TEST(NumberFormat, StrictIntegers) {
  EXPECT_EQ(parse_integer("-1"), -1);
  EXPECT_EQ(parse_integer("+7"), 7);
  EXPECT_FALSE(parse_integer("1.0"));
  EXPECT_FALSE(parse_integer("1e3"));
  EXPECT_FALSE(parse_integer(""));
  EXPECT_FALSE(parse_integer("99999999999999999999999"));
}

TEST(NumberFormat, PercentGRoundTripsThroughParse) {
  for (const double v : {0.0, 0.3, 20.5, -87.0, 851.3, 402.6, 1.5, 3.141593, 1e-7, 123456.0}) {
    const std::string text = format_g(v);
    const auto back = parse_number(text);
    ASSERT_TRUE(back) << text;
    EXPECT_EQ(format_g(*back), text);
  }
}

}  // namespace
}  // namespace tbots::protocol::detail
