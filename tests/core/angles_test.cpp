#include "tbots/core/angles.hpp"

#include <gtest/gtest.h>

namespace tbots {
namespace {

TEST(Angles, WrapPi) {
  EXPECT_NEAR(wrap_pi(3 * Pi / 2), -Pi / 2, 1e-12);
  EXPECT_NEAR(wrap_pi(-3 * Pi / 2), Pi / 2, 1e-12);
  EXPECT_NEAR(wrap_pi(Pi), Pi, 1e-12);
  EXPECT_NEAR(wrap_pi(-Pi), Pi, 1e-12);
  EXPECT_NEAR(wrap_pi(7 * Pi), Pi, 1e-9);
}

TEST(Angles, WrapOnceIsASingleCorrection) {
  EXPECT_NEAR(wrap_once(Pi + 0.1), -Pi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_once(-Pi - 0.1), Pi - 0.1, 1e-12);
  EXPECT_EQ(wrap_once(1.0), 1.0);
}

TEST(Angles, DegRad) {
  EXPECT_NEAR(deg_to_rad(180.0), Pi, 1e-15);
  EXPECT_NEAR(rad_to_deg(Pi / 2), 90.0, 1e-12);
}

}  // namespace
}  // namespace tbots
