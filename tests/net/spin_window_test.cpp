// net::SpinWindow: when a wait spins before it sleeps.
#include "tbots/net/spin_window.hpp"

#include <gtest/gtest.h>

namespace tbots::net {
namespace {

using namespace std::chrono_literals;

TEST(SpinWindow, SpinsWhileTheWaitsEndWithinTheWindow) {
  SpinWindow spin(1000us);
  EXPECT_EQ(spin.window(), 1000us);
  EXPECT_TRUE(spin.due());  // the first wait spins
  spin.record(300us);
  EXPECT_TRUE(spin.due());
  spin.record(1000us);
  EXPECT_TRUE(spin.due());  // exactly the window still counts as within it
  spin.record(1001us);
  EXPECT_FALSE(spin.due());  // a paced simulator (50 ms cycles): no spinning after the first wait
  spin.record(45ms);
  EXPECT_FALSE(spin.due());
  spin.record(200us);  // fast again (a lock-step simulator after a slow cycle)
  EXPECT_TRUE(spin.due());
}

TEST(SpinWindow, AZeroWindowNeverSpins) {
  SpinWindow spin;
  EXPECT_FALSE(spin.due());
  spin.record(0us);
  EXPECT_FALSE(spin.due());
  EXPECT_FALSE(SpinWindow(0us).due());
  EXPECT_FALSE(SpinWindow(-5us).due());
}

TEST(SpinWindow, TheToolsDefaultIsOneMillisecond) {
  EXPECT_EQ(DefaultSpinWindow, 1000us);
}

}  // namespace
}  // namespace tbots::net
