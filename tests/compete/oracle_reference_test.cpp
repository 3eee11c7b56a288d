// The oracle lower bound on the CiberMouse@RTSS 2008 mazes against the reference figures ("about"
// 148 cycles for Leg1, 217 for Leg2): within 10 %. The exact numbers are printed for the record.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>

#include "tbots/oracle/oracle.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace tbots {
namespace {

const std::string Dir = std::string(TBOTS_SHARED_DIR) + "/labs/CiberRTSS2008/";

void check_leg(const std::string& leg, double reference) {
  if (!std::filesystem::exists(Dir))
    GTEST_SKIP() << "no " << Dir << " (../shared missing): reference figures not checked";
  const auto lab = protocol::load_lab(Dir + "CiberRTSS08_" + leg + "Lab.xml");
  ASSERT_TRUE(lab.ok()) << lab.error().message();
  const auto grid = protocol::load_grid(Dir + "CiberRTSS08_" + leg + "Grid.xml");
  ASSERT_TRUE(grid.ok()) << grid.error().message();
  ASSERT_EQ(grid->positions.size(), 5U);
  const oracle::TeamBound bound = oracle::team_lower_bound(*lab, *grid, 5);
  ASSERT_TRUE(bound.team_cycles.has_value());
  ASSERT_EQ(bound.robots.size(), 5U);
  std::cout << "oracle " << leg << ": team " << *bound.team_cycles << " cycles (reference about " << reference
            << "); robots";
  for (const oracle::RobotBound& r : bound.robots) {
    EXPECT_TRUE(r.reachable);
    EXPECT_LE(r.cycles, *bound.team_cycles);
    std::cout << " " << r.cycles << " (" << r.path_length << ")";
  }
  std::cout << "\n";
  const double cycles = static_cast<double>(*bound.team_cycles);
  EXPECT_GE(cycles, 0.9 * reference);
  EXPECT_LE(cycles, 1.1 * reference);
}

TEST(OracleReference, Leg1IsAbout148Cycles) {
  check_leg("Leg1", 148.0);
}

TEST(OracleReference, Leg2IsAbout217Cycles) {
  check_leg("Leg2", 217.0);
}

}  // namespace
}  // namespace tbots
