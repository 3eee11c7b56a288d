// Bad or missing files given to the executables: each must exit with code 2 and exactly one line on its
// output that names the file (DESIGN.md: start-up failures are one line and a non-zero exit), never crash
// or start a run. And tbots-trial's --map picture: written where asked, exit 1 when it cannot be; and its
// --know-target: every robot goes straight for the target, and a lab with no Target is refused; its
// --know-frame: every robot's frame is the true one from the cycle asked for on.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "integration/child_process.hpp"
#include "support/temp_dir.hpp"

namespace tbots::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr auto KillAfter = 60s;  // safety net for a hung child

class BadFiles : public test::TempDirTest {
 protected:
  [[nodiscard]] std::string missing(const std::string& name) const {
    return (dir_ / "missing" / name).string();
  }

  /// Runs argv; expects exit code 2 and one line that contains every text of `names`.
  static void expect_one_line_exit_two(const std::vector<std::string>& argv,
                                       const std::vector<std::string>& names) {
    const ChildResult r = run_child(argv, KillAfter);
    ASSERT_TRUE(r.started) << argv[0];
    EXPECT_FALSE(r.killed) << argv[0];
    ASSERT_TRUE(r.exited) << argv[0] << " did not exit normally (crash?)\n" << r.output;
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line expected:\n" << r.output;
    EXPECT_FALSE(r.output.empty() || r.output.back() != '\n') << r.output;
    for (const std::string& n : names)
      EXPECT_NE(r.output.find(n), std::string::npos) << n << " not in: " << r.output;
  }
};

const std::string Sim = TBOTS_SIM_EXE;
const std::string Tbot = TBOTS_TBOT_EXE;
const std::string Trial = TBOTS_TRIAL_EXE;
const std::string Compete = TBOTS_COMPETE_EXE;
const std::string DefaultLab = std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-lab.xml";
const std::string DefaultGrid = std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-grid.xml";

// If a case wrongly got past its files, these keep tbots-sim from waiting for clients.
std::vector<std::string> sim(std::vector<std::string> args) {
  std::vector<std::string> argv{Sim, "--port", "0", "--bind", "127.0.0.1", "--idle-timeout", "200"};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

TEST_F(BadFiles, SimMissingLabGridOrParam) {
  expect_one_line_exit_two(sim({"--lab", missing("lab.xml")}),
                           {"tbots-sim: ", "cannot open " + missing("lab.xml")});
  expect_one_line_exit_two(sim({"--grid", missing("grid.xml")}), {"cannot open " + missing("grid.xml")});
  expect_one_line_exit_two(sim({"-param", missing("param.xml")}), {"cannot open " + missing("param.xml")});
  // A parameters file that names a missing lab.
  const std::string param = write("p.xml", "<Parameters Lab=\"" + missing("named.xml") + "\"/>\n");
  expect_one_line_exit_two(sim({"--param", param}), {"cannot open " + missing("named.xml")});
}

TEST_F(BadFiles, SimBadFileContentsNameFileLineElementAttribute) {
  const std::string malformed = write("malformed.xml", "<Lab>\n<Wall>\n<Corner X=\"1\" Y=\"2\">\n</Lab>\n");
  expect_one_line_exit_two(sim({"--lab", malformed}), {malformed + ":", "malformed XML"});
  const std::string bad_number = write("bad.xml", "<Lab Width=\"28\"\n Height=\"tall\"/>\n");
  expect_one_line_exit_two(sim({"--lab", bad_number}), {bad_number + ":1: Lab@Height", "'tall'"});
  const std::string no_y = write("grid.xml", "<Grid>\n<Position X=\"1\" Dir=\"0\"/>\n</Grid>\n");
  expect_one_line_exit_two(sim({"--grid", no_y}), {no_y + ":2: Position@Y", "missing attribute"});
  const std::string bad_fault = write("faults.xml", "<Parameters\n ActionsLoss=\"2\"/>\n");
  expect_one_line_exit_two(sim({"--param", bad_fault}), {bad_fault + ":1: Parameters@ActionsLoss"});
  expect_one_line_exit_two(sim({"--lab", dir_.string()}), {"cannot read " + dir_.string() + ": a folder"});
  const std::string empty = write("empty.xml", "");
  expect_one_line_exit_two(sim({"--grid", empty}), {empty + ":1", "no element"});
}

TEST_F(BadFiles, TbotMissingOrBadConfig) {
  expect_one_line_exit_two({Tbot, "--config", missing("tbot.conf")}, {"tbot: ", missing("tbot.conf")});
  expect_one_line_exit_two({Tbot, "--config", dir_.string()},
                           {"cannot read " + dir_.string() + ": a folder"});
  const std::string bad = write("bad.conf", "# a comment\nno equals sign here\n");
  expect_one_line_exit_two({Tbot, "--config", bad}, {bad});
}

TEST_F(BadFiles, TrialMissingConfigOrLab) {
  expect_one_line_exit_two({Trial, "--config", missing("tbot.conf"), "--seeds", "1"},
                           {"tbots-trial: ", missing("tbot.conf")});
  expect_one_line_exit_two({Trial, "--lab", missing("lab.xml"), "--grid", DefaultGrid, "--seeds", "1"},
                           {"tbots-trial: ", missing("lab.xml")});
  // A folder used to load as an empty config (the defaults), silently.
  expect_one_line_exit_two({Trial, "--config", dir_.string(), "--seeds", "1"},
                           {"tbots-trial: ", "cannot read " + dir_.string() + ": a folder"});
  const std::string bad = write("bad.conf", "start_speed = fast\n");
  expect_one_line_exit_two({Trial, "--config", bad, "--seeds", "1"}, {bad + ":1: start_speed"});
}

TEST_F(BadFiles, TrialMapGoesWhereAskedOrExitsOneWhenItCannotBeWritten) {
  const ChildResult ok = run_child({Trial, "--seeds", "1", "--map", "2@40", "--map-prefix", (dir_ / "m").string()},
                                   KillAfter);
  ASSERT_TRUE(ok.exited) << ok.output;
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  const fs::path svg = dir_ / "m-s1-r2-t40.svg";
  ASSERT_TRUE(fs::exists(svg)) << ok.output;
  EXPECT_GT(fs::file_size(svg), 1000U);
  const ChildResult bad = run_child(
      {Trial, "--seeds", "1", "--map", "2@40", "--map-prefix", (dir_ / "missing" / "m").string()}, KillAfter);
  ASSERT_TRUE(bad.exited) << bad.output;
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("tbots-trial: cannot write " + (dir_ / "missing" / "m-s1-r2-t40.svg").string()),
            std::string::npos)
      << bad.output;
  // A cycle after the match's end (SimTime is 1800): no picture, and a line that says so.
  const ChildResult late = run_child(
      {Trial, "--seeds", "1", "--map", "2@5000", "--map-prefix", (dir_ / "late").string()}, KillAfter);
  ASSERT_TRUE(late.exited) << late.output;
  EXPECT_EQ(late.exit_code, 0) << late.output;
  EXPECT_FALSE(fs::exists(dir_ / "late-s1-r2-t5000.svg"));
  EXPECT_NE(late.output.find("1 map(s) not drawn: the match ended at cycle"), std::string::npos) << late.output;
  const ChildResult no_robot = run_child({Trial, "--seeds", "1", "--map", "7@10"}, KillAfter);
  ASSERT_TRUE(no_robot.exited);
  EXPECT_EQ(no_robot.exit_code, 2);
  EXPECT_NE(no_robot.output.find("--map 7@10: only 5 robots"), std::string::npos) << no_robot.output;
  const ChildResult no_cycle = run_child({Trial, "--seeds", "1", "--map", "2"}, KillAfter);
  ASSERT_TRUE(no_cycle.exited);
  EXPECT_EQ(no_cycle.exit_code, 2);
  EXPECT_NE(no_cycle.output.find("--map wants SLOT@CYCLE, got '2'"), std::string::npos) << no_cycle.output;
}

TEST_F(BadFiles, TrialKnowTargetHandsEveryRobotTheTargetAndNeedsOne) {
  const ChildResult r = run_child({Trial, "--seeds", "1", "--know-target", "--verbose"}, KillAfter);
  ASSERT_TRUE(r.exited) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (int slot = 1; slot <= 5; ++slot) {
    // The robot's first transition: straight from the start to the target, no search.
    const std::string robot = "robot " + std::to_string(slot) + " t=";
    const std::size_t first = r.output.find(robot);
    ASSERT_NE(first, std::string::npos) << r.output;
    const std::string expected = robot + "0 Quest -> GroundFound: target area location known";
    EXPECT_EQ(r.output.compare(first, expected.size(), expected), 0) << r.output.substr(first, 120);
  }
  // A lab with no Target: nothing to know, and nothing for the cooperative rules or the oracle.
  const std::string no_target = write("no-target.xml", "<Lab Name=\"empty\" Width=\"28\" Height=\"14\"/>\n");
  expect_one_line_exit_two({Trial, "--lab", no_target, "--grid", DefaultGrid, "--seeds", "1"},
                           {"tbots-trial: " + no_target + ": the lab has no Target"});
}

TEST_F(BadFiles, TrialKnowFrameGivesTheTrueFrameFromItsCycleOn) {
  const ChildResult r =
      run_child({Trial, "--seeds", "1", "--know-frame", "50", "--track", "1", "--track-every", "25"}, KillAfter);
  ASSERT_TRUE(r.exited) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // The track line of a cycle: its frame error and uncertainty (estimate against the true GPS offset).
  const auto frame_at = [&](int cycle) {
    const std::size_t line = r.output.find("  t=" + std::to_string(cycle) + " robot 1 ");
    if (line == std::string::npos) return std::string("no line");
    const std::size_t at = r.output.find("frame error", line);
    const std::size_t end = r.output.find(" | ", at);
    return at == std::string::npos ? std::string("no frame") : r.output.substr(at, end - at);
  };
  const std::string known = "frame error (0, 0) uncertainty (0, 0)";
  EXPECT_NE(frame_at(25), known);  // before: the robot's own estimate, the west-east interval still open
  EXPECT_NE(frame_at(25).find("uncertainty ("), std::string::npos) << frame_at(25);
  EXPECT_EQ(frame_at(50), known);
  EXPECT_EQ(frame_at(100), known);
  const ChildResult bad = run_child({Trial, "--seeds", "1", "--know-frame", "soon"}, KillAfter);
  ASSERT_TRUE(bad.exited);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("bad number for --know-frame: 'soon'"), std::string::npos) << bad.output;
}

TEST_F(BadFiles, TrialKnowMapPutsTheTrueWallsOnEveryMap) {
  // Robot 1's map at cycle 5 (the robots have barely looked round): Occupied cells only with --know-map.
  const auto occupied_cells_drawn = [&](const std::string& prefix, std::vector<std::string> extra) {
    std::vector<std::string> args{
        Trial, "--seeds", "1", "--map", "1@5", "--map-prefix", (dir_ / prefix).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const ChildResult r = run_child(args, KillAfter);
    EXPECT_TRUE(r.exited && r.exit_code == 0) << r.output;
    std::ifstream svg(dir_ / (prefix + "-s1-r1-t5.svg"));
    const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    std::size_t n = 0;
    for (std::size_t at = text.find("class=\"map-occupied\""); at != std::string::npos;
         at = text.find("class=\"map-occupied\"", at + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_EQ(occupied_cells_drawn("own", {}), 0U);
  EXPECT_GT(occupied_cells_drawn("known", {"--know-map"}), 100U);  // the default maze's walls and border
}

TEST_F(BadFiles, CompeteMissingTbotConfigParamOrMaze) {
  const std::vector<std::string> base{
      Compete, "--sim", Sim, "--tbot", Tbot, "--out", (dir_ / "run").string()};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> argv = base;
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };
  expect_one_line_exit_two(with({"--tbot-config", missing("tbot.conf"), DefaultLab, DefaultGrid}),
                           {"tbots-compete: ", missing("tbot.conf")});
  expect_one_line_exit_two(with({"--param", missing("p.xml"), DefaultLab, DefaultGrid}),
                           {"tbots-compete: ", missing("p.xml")});
  expect_one_line_exit_two(with({missing("lab.xml"), DefaultGrid}), {"tbots-compete: ", missing("lab.xml")});
  EXPECT_FALSE(fs::exists(dir_ / "run")) << "no run folder for a run that cannot start";
}

}  // namespace
}  // namespace tbots::testing
