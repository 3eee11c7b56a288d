#include "tbots/core/result.hpp"

#include <gtest/gtest.h>

namespace tbots {
namespace {

Result<int> parse_positive(int v) {
  if (v <= 0) return Error{"Value", "must be positive"};
  return v;
}

TEST(Result, CarriesValueOrError) {
  auto good = parse_positive(3);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  auto bad = parse_positive(-1);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(), "Value: must be positive");
}

TEST(Result, MessageWithoutPlace) {
  EXPECT_EQ((Error{"", "timeout"}).message(), "timeout");
}

}  // namespace
}  // namespace tbots
