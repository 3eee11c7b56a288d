// A border hint that an inner wall gave is refuted when it puts the tour's key points beyond the mapped walls
// (QuestMode, ArenaFrame::refute_hint). CiberRato 2013 m2 from ../shared/labs, seed 125 with the shipped
// config/tbot.conf (the trackers' heading deadband pinned at 0, as shipped): a long inner wall of the
// serpentine is taken for the east border; all five robots refute the hint (cycles 158-180) and all five
// are in by cycle 639. The seed has changed with the team: 340 (session 24; without the refutation the team
// spent the match at the west border), 64 with session 27's IR mounting, 340 again with session 28's start
// (no stagger), 120 with session 32's arc weight, 125 with session 35's wall continuations (seed 120 now
// needs no refutation). A change elsewhere in the team may need another seed: tbots-trial --verbose prints
// the note.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tbots/protocol/lab_files.hpp"
#include "team_match.hpp"

namespace tbots {
namespace {

TEST(RefutedFrame, AnInnerWallTakenForTheBorderIsRefutedAndTheTeamGetsIn) {
  if (!std::filesystem::exists(scenario::shared_lab("CiberRato2013/Ciber2013-m2-lab.xml"))) {
    GTEST_SKIP() << "shared lab CiberRato2013/Ciber2013-m2-lab.xml not found under " << TBOTS_SHARED_DIR;
  }
  const auto lab = protocol::load_lab(scenario::shared_lab("CiberRato2013/Ciber2013-m2-lab.xml"));
  const auto grid = protocol::load_grid(scenario::shared_lab("CiberRato2013/Ciber2013-m2-grd.xml"));
  auto config = scenario::shipped_config();
  ASSERT_TRUE(lab.ok() && grid.ok());
  ASSERT_TRUE(config.ok()) << config.error().message();
  config->tracker.heading_deadband_rad = 0.0;
  config->path_tracker.heading_deadband_rad = 0.0;
  match::InProcessOptions options;
  options.seed = 125;
  const auto outcome =
      match::run_in_process_match(*lab, *grid, SimParameters{}, scenario::team_of(*config), options);
  int refuted = 0;
  for (const auto& brain : outcome.brains) {
    auto* team_brain = dynamic_cast<agent::TeamBrain*>(brain.get());
    ASSERT_NE(team_brain, nullptr);
    for (const auto& note : team_brain->take_notes()) {
      if (note.text.find("frame: the border hint on x is refuted") != std::string::npos) ++refuted;
    }
  }
  EXPECT_GE(refuted, 1) << "no robot refuted the x hint";
  ASSERT_TRUE(outcome.result.all_in_cycle.has_value()) << "not all five in";
  EXPECT_LT(*outcome.result.all_in_cycle, 1200);  // 639 cycles
}

}  // namespace
}  // namespace tbots
