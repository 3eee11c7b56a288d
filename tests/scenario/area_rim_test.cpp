// Robots at the rim of the target area (GroundAccessMode, GroundFixes): matches of the official mazes from
// ../shared/labs with the shipped config/tbot.conf in which, before session 36, all five were in the area
// and the team still never met the cooperative rules' "all inside at once":
// - CiberRato 2010, seed 440: the team's beacon estimate 0.3 off the true centre, the leader there, a
//   follower on the far side of the ring just outside (1.61 from the centre), blocked by the leader, and its
//   goal switching every cycle between the centre (a cycle with an outside reading) and its ring spot (a
//   cycle without a reading). All in at 258 now.
// - CiberRato 2013 m1, seeds 98 and 265: a follower lit VisitingLed 0.004 inside the rim, still drifting
//   outwards after its Stop, and was Finished outside. All in at 254 and 247 now.
// A change elsewhere in the team may take these seeds past the rim case: tbots-trial --track SLOT shows it.
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>

#include "tbots/protocol/lab_files.hpp"
#include "team_match.hpp"

namespace tbots {
namespace {

struct RimCase {
  const char* lab;
  const char* grid;
  std::uint64_t seed;
};

void PrintTo(const RimCase& c, std::ostream* os) {
  *os << c.lab << " seed " << c.seed;
}

class AreaRim : public ::testing::TestWithParam<RimCase> {};

TEST_P(AreaRim, AllFiveGetInsideAtOnce) {
  const RimCase& c = GetParam();
  if (!std::filesystem::exists(scenario::shared_lab(c.lab)))
    GTEST_SKIP() << "shared lab " << c.lab << " not found under " << TBOTS_SHARED_DIR << "/labs";
  const auto lab = protocol::load_lab(scenario::shared_lab(c.lab));
  const auto grid = protocol::load_grid(scenario::shared_lab(c.grid));
  const auto config = scenario::shipped_config();
  ASSERT_TRUE(lab.ok() && grid.ok());
  ASSERT_TRUE(config.ok()) << config.error().message();
  match::InProcessOptions options;
  options.seed = c.seed;
  const auto outcome =
      match::run_in_process_match(*lab, *grid, SimParameters{}, scenario::team_of(*config), options);
  ASSERT_TRUE(outcome.result.all_in_cycle.has_value()) << "not all five in at once";
  EXPECT_LT(*outcome.result.all_in_cycle, 600);
}

INSTANTIATE_TEST_SUITE_P(
    OfficialMazes, AreaRim,
    ::testing::Values(RimCase{"CiberRato2010/Ciber2010_Lab.xml", "CiberRato2010/Ciber2010_Grid.xml", 440},
                      RimCase{"CiberRato2013/Ciber2013-m1-lab.xml", "CiberRato2013/Ciber2013-m1-grd.xml", 98},
                      RimCase{"CiberRato2013/Ciber2013-m1-lab.xml", "CiberRato2013/Ciber2013-m1-grd.xml",
                              265}),
    [](const ::testing::TestParamInfo<RimCase>& rim) {
      return std::string(rim.param.seed == 440 ? "Ciber2010" : "Ciber2013m1") + "Seed" +
             std::to_string(rim.param.seed);
    });

}  // namespace
}  // namespace tbots
