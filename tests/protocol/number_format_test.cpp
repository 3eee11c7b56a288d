#include "protocol/number_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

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

std::string printf_g(double v) {
  char buffer[64];
  const int n = std::snprintf(buffer, sizeof buffer, "%g", v);
  return std::string(buffer, static_cast<std::size_t>(n));
}

// format_g is written with to_chars; the wire format is printf's. They must agree on every double.
TEST(NumberFormat, PercentGIsPrintfForEveryKindOfValue) {
  using limits = std::numeric_limits<double>;
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.5, 1.5, 2.5, -2.5, 0.1, 0.15, -0.15, 843.6, 90.0009,
                                limits::min(), -limits::min(), limits::denorm_min(), -limits::denorm_min(),
                                limits::max(), limits::lowest(), limits::epsilon(),
                                // where %g switches between fixed and exponent, and where rounding carries
                                1e-4, 9.99999e-5, 9.999995e-5, 9.9999949e-5, 1e-5, 99999.95, 999999.0,
                                999999.4, 999999.6, 1e6, -1e6, 0.0001234565, 1.0000005, 2.0000025,
                                // exact ties between two 6-digit texts (binary holds them exactly)
                                100000.5, 123456.5, -123456.5, 999999.5, 1234565.0, 1234575.0, 12345650.0};
  for (int e = -320; e <= 308; ++e) {
    const double p = std::pow(10.0, e);
    for (const double v :
         {p, -p, std::nextafter(p, 0.0), std::nextafter(p, limits::infinity()), 5 * p, 9.5 * p})
      values.push_back(v);
  }
  for (int i = -100000; i <= 100000; ++i) values.push_back(i * 0.001);  // sensor-like decimals
  for (int k = -100010; k <= 100010; ++k) {  // tenths (written without to_chars) and their neighbours
    const double t = k / 10.0;
    for (const double v : {t, std::nextafter(t, -limits::infinity()), std::nextafter(t, limits::infinity()),
                           k * 0.1, t + 0.05}) {
      values.push_back(v);
    }
  }
  for (int i = 0; i <= 4096; ++i) values.push_back(i / 64.0 - 32.0);    // exact binary fractions
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 200000; ++i) {
    const double any = std::bit_cast<double>(rng());  // every exponent, sign and mantissa
    if (std::isfinite(any)) values.push_back(any);
    const double small =
        static_cast<double>(static_cast<std::int64_t>(rng() % 20000001) - 10000000) / 10000.0;
    values.push_back(small);
  }
  int mismatches = 0;
  for (const double v : values) {
    const std::string want = printf_g(v);
    if (format_g(v) != want && ++mismatches <= 10) ADD_FAILURE() << want << " != " << format_g(v);
  }
  EXPECT_EQ(mismatches, 0) << "of " << values.size() << " values";
}

TEST(NumberFormat, AppendGAppends) {
  std::string out = "X=\"";
  append_g(out, -0.0344936);
  append_g(out, 1e+06);
  EXPECT_EQ(out, "X=\"-0.03449361e+06");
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
