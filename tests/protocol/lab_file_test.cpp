#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "shared_files.hpp"
#include "tbots/core/geometry.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace tbots::protocol {
namespace {

namespace fs = std::filesystem;

bool is_lab_file(const std::string& name) {
  return name.find("Lab") != std::string::npos || name.find("lab") != std::string::npos;
}
bool is_grid_file(const std::string& name) {
  return name.find("Grid") != std::string::npos || name.find("grd") != std::string::npos;
}

TEST(OfficialLabs, EveryFileLoads) {
  TBOTS_SKIP_IF_MISSING(test::labs_dir());
  int labs = 0;
  int grids = 0;
  for (const auto& entry : fs::recursive_directory_iterator(test::labs_dir())) {
    if (!entry.is_regular_file() || entry.path().extension() != ".xml") continue;
    const std::string name = entry.path().filename().string();
    if (is_lab_file(name)) {
      const auto lab = load_lab(entry.path().string());
      ASSERT_TRUE(lab.ok()) << lab.error().message();
      EXPECT_EQ(lab->width, 28.0) << name;
      EXPECT_EQ(lab->height, 14.0) << name;
      EXPECT_GE(lab->beacons.size(), 1U) << name;
      for (const Wall& w : lab->walls) EXPECT_GT(signed_area(w.corners), 0.0) << name << ": wall not CCW";
      ++labs;
    } else if (is_grid_file(name)) {
      const auto grid = load_grid(entry.path().string());
      ASSERT_TRUE(grid.ok()) << grid.error().message();
      EXPECT_GE(grid->positions.size(), 3U) << name;
      ++grids;
    } else {
      ADD_FAILURE() << "unclassified file " << entry.path();
    }
  }
  EXPECT_EQ(labs, 20);
  EXPECT_EQ(grids, 20);
}

TEST(OfficialLabs, Leg1Contents) {
  TBOTS_SKIP_IF_MISSING(test::labs_dir());
  const auto lab = load_lab((test::labs_dir() / "CiberRTSS2008/CiberRTSS08_Leg1Lab.xml").string());
  ASSERT_TRUE(lab.ok()) << lab.error().message();
  EXPECT_EQ(lab->name, "CiberRTSS2007 Stage 1");
  ASSERT_EQ(lab->beacons.size(), 1U);
  EXPECT_EQ(lab->beacons[0].position, (Vec2{22, 7}));
  EXPECT_EQ(lab->beacons[0].height, 2.0);
  ASSERT_EQ(lab->targets.size(), 1U);
  EXPECT_EQ(lab->targets[0].radius, 2.0);
  ASSERT_EQ(lab->walls.size(), 11U);
  EXPECT_EQ(lab->walls[0].height, 3.0);
  EXPECT_EQ(lab->walls[0].corners.size(), 6U);
  EXPECT_EQ(lab->walls[5].height, 1.0);  // 18.5..19 x 4.5..9.5

  const auto grid = load_grid((test::labs_dir() / "CiberRTSS2008/CiberRTSS08_Leg1Grid.xml").string());
  ASSERT_TRUE(grid.ok()) << grid.error().message();
  ASSERT_EQ(grid->positions.size(), 5U);
  EXPECT_EQ(grid->positions[0].position, (Vec2{3.4, 7}));
  EXPECT_EQ(grid->positions[0].dir_deg, 0.0);
  EXPECT_EQ(grid->positions[1].position, (Vec2{3.5, 4}));
  EXPECT_EQ(grid->positions[1].dir_deg, -180.0);
  EXPECT_EQ(grid->positions[3].dir_deg, -90.0);
}

TEST(OfficialLabs, HomeTargetsAndClockwiseWalls) {
  TBOTS_SKIP_IF_MISSING(test::labs_dir());
  const auto lab2014 = load_lab((test::labs_dir() / "CiberRato2014/Ciber2014-m1-lab.xml").string());
  ASSERT_TRUE(lab2014.ok()) << lab2014.error().message();
  EXPECT_EQ(lab2014->targets.size(), 2U);  // target 0 beacon area, target 1 home
  // Every wall of this file is written clockwise; the loader reverses them.
  const auto stage1 = load_lab((test::labs_dir() / "CiberRTSS2006/CiberRTSS06_Stage1Lab.xml").string());
  ASSERT_TRUE(stage1.ok()) << stage1.error().message();
  ASSERT_EQ(stage1->walls.size(), 8U);
  EXPECT_EQ(stage1->beacons[0].height, 1.7);
  const auto grid = load_grid((test::labs_dir() / "CiberRTSS2006/CiberRTSS06_Stage1Grid.xml").string());
  ASSERT_TRUE(grid.ok());
  EXPECT_EQ(grid->positions[0].dir_deg, 225.0);  // kept unwrapped
}

TEST(ProjectLabs, ConfigFilesLoad) {
  const fs::path config(TBOTS_CONFIG_DIR);
  if (!fs::is_directory(config / "labs")) GTEST_SKIP() << "no config/labs";
  const auto lab = load_lab((config / "labs/tbots-default-lab.xml").string());
  ASSERT_TRUE(lab.ok()) << lab.error().message();
  EXPECT_EQ(lab->walls.size(), 8U);
  const auto grid = load_grid((config / "labs/tbots-default-grid.xml").string());
  ASSERT_TRUE(grid.ok()) << grid.error().message();
  EXPECT_EQ(grid->positions.size(), 5U);
}

TEST(LabFile, DefaultsOfTheOfficialLoader) {
  const auto lab = parse_lab(
      "<Lab><Beacon X=\"1\" Y=\"2\"/><Target X=\"3\" Y=\"4\"/><Wall><Corner X=\"1\"/>"
      "<Corner X=\"2\" Y=\"0\"/><Corner X=\"2\" Y=\"1\"/></Wall></Lab>",
      "d.xml");
  ASSERT_TRUE(lab.ok()) << lab.error().message();
  EXPECT_EQ(lab->name, "NO NAMED LAB");
  EXPECT_EQ(lab->width, 16.0);
  EXPECT_EQ(lab->height, 16.0);
  EXPECT_EQ(lab->beacons[0].height, 0.0);
  EXPECT_EQ(lab->targets[0].radius, 2.0);
  EXPECT_EQ(lab->walls[0].height, 4.0);
  EXPECT_EQ(lab->walls[0].corners[0], (Vec2{1, 0}));
}

TEST(LabFile, ClockwiseWallIsReversed) {
  const auto lab = parse_lab(
      "<Lab><Beacon X=\"1\" Y=\"2\"/><Wall><Corner X=\"0\" Y=\"0\"/><Corner X=\"0\" Y=\"1\"/>"
      "<Corner X=\"1\" Y=\"1\"/><Corner X=\"1\" Y=\"0\"/></Wall></Lab>",
      "cw.xml");
  ASSERT_TRUE(lab.ok()) << lab.error().message();
  const std::vector<Vec2> expected{{1, 0}, {1, 1}, {0, 1}, {0, 0}};
  EXPECT_EQ(lab->walls[0].corners, expected);
}

TEST(LabFile, RowPatterns) {
  const std::string row39 = std::string(36, ' ') + "-  -";
  ASSERT_EQ(row39.size(), 40U);
  const auto lab = parse_lab(
      "<Lab Width=\"28\" Height=\"14\">\n"
      "<Row Pos=\"2\" Pattern=\"  |     |\"/>\n"
      "<Row Pos=\"1\" Pattern=\"-     -\"/>\n"
      "<Row Pos=\"3\" Pattern=\"" +
          row39 +
          "\"/>\n"
          "</Lab>",
      "rows.xml");
  ASSERT_TRUE(lab.ok()) << lab.error().message();
  ASSERT_EQ(lab->walls.size(), 4U);
  const auto near = [](const std::vector<Vec2>& got, const std::vector<Vec2>& want) {
    if (got.size() != want.size()) return false;
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (std::abs(got[i].x - want[i].x) > 1e-12 || std::abs(got[i].y - want[i].y) > 1e-12) return false;
    }
    return true;
  };
  // '|' at columns 2 and 8 of an even row: x = 2, 6; y from Pos to Pos + 2.
  EXPECT_TRUE(near(lab->walls[0].corners, {{1.9, 2}, {2.1, 2}, {2.1, 4}, {1.9, 4}}));
  EXPECT_TRUE(near(lab->walls[1].corners, {{5.9, 2}, {6.1, 2}, {6.1, 4}, {5.9, 4}}));
  // Odd row: '-' at column 0 then ' ' at 3 -> cell 0; '-' at 6 left open at the end is lost (official).
  EXPECT_TRUE(near(lab->walls[2].corners, {{0, 1.9}, {2, 1.9}, {2, 2.1}, {0, 2.1}}));
  // '-' at 36 and at 39: the run closes at column 39 and includes cell 13.
  EXPECT_TRUE(near(lab->walls[3].corners, {{24, 3.9}, {28, 3.9}, {28, 4.1}, {24, 4.1}}));
  EXPECT_EQ(lab->walls[3].height, 4.0);
}

TEST(LabFile, CurrentDefaultMazeRows) {
  // The CUR built-in maze (PROTOCOL.md 10.1), with '+' as the corner glyph.
  const char* const rows[] = {
      "  |  |           |           |     |     ", "  +--+  +--+--+--+  +--+--+  +--+  +--+  ",
      "  |                 |           |     |  ", "  +--+  +--+--+--+--+  +--+  +  +--+  +  ",
      "     |  |              |     |     |     ", "  +--+--+--+--+--+--+  +  +--+  +--+--+--",
      "  |                                      ", "--+--+--+  +--+  .--+--+--+  +  +  +--+  ",
      "        |        |     |     |     |  |  ", "--+--+  +--+  +--+--+--+  +--+--+  +--+  ",
      "  |        |              |        |     ", "  +--+  +--+--+  +  +--+--.--+--+  +--+--",
      "  |        |     |                 |     "};
  std::string text = "<Lab Name=\"Default LAB\" Width=\"28\" Height=\"14\">\n";
  for (int pos = 0; pos <= 12; ++pos) {
    text += "<Row Pos=\"" + std::to_string(pos) + "\" Pattern=\"" + rows[pos] + "\"/>\n";
  }
  text += "</Lab>\n";
  const auto lab = parse_lab(text, "default.xml");
  ASSERT_TRUE(lab.ok()) << lab.error().message();
  EXPECT_GT(lab->walls.size(), 40U);
  for (const Wall& w : lab->walls) {
    for (const Vec2& c : w.corners) {
      EXPECT_GE(c.x, -0.1);
      EXPECT_LE(c.x, 28.1);
      EXPECT_GE(c.y, 0.0);
      EXPECT_LE(c.y, 14.0);
    }
  }
}

struct ErrorCase {
  std::string text;
  std::string where;
  std::string what;
};

TEST(LabFile, ErrorsSayFileLineElementAttribute) {
  const ErrorCase cases[] = {
      {"<Lab>\n<Wall>\n<Corner X=\"0\" Y=\"0\"/>\n<Corner X=\"a\" Y=\"0\"/>\n</Wall>\n</Lab>",
       "x.xml:4: Wall/Corner@X", "not a number: 'a'"},
      {"<Grid/>", "x.xml:1: Grid", "the root element must be Lab, not 'Grid'"},
      {"<Lab>\n\n  <Wall Height=\"2\"><Corner X=\"0\" Y=\"0\"/><Corner X=\"1\" Y=\"0\"/></Wall></Lab>",
       "x.xml:3: Wall", "a wall needs at least 3 corners, this one has 2 (the official simulator drops it)"},
      {"<Lab Width=\"0\"/>", "x.xml:1: Lab@Width", "must be > 0, got '0'"},
      {"<Lab><Beacon X=\"1\"/></Lab>", "x.xml:1: Beacon@Y", "missing attribute"},
      {"<Lab>\r\n<Target X=\"1\" Y=\"2\" Radius=\"-1\"/></Lab>", "x.xml:2: Target@Radius",
       "must be > 0, got '-1'"},
      {"<Lab><Beacon X=\"1\" Y=\"1\" Heigth=\"2\"/></Lab>", "x.xml:1: Beacon@Heigth", "unknown attribute"},
      {"<Lab>\n<Door/></Lab>", "x.xml:2: Door", "unknown element in a Lab"},
      {"<Lab><Row Pos=\"-1\" Pattern=\"|\"/></Lab>", "x.xml:1: Row@Pos",
       "out of range [0, 2147483647]: '-1'"},
  };
  for (const ErrorCase& c : cases) {
    const auto lab = parse_lab(c.text, "x.xml");
    ASSERT_FALSE(lab.ok()) << c.text;
    EXPECT_EQ(lab.error().where, c.where) << c.text;
    EXPECT_EQ(lab.error().what, c.what) << c.text;
  }
}

TEST(LabFile, SelfCrossingWallIsAnError) {
  // A bow tie: turns add up to 0, not +-2 pi.
  const auto lab = parse_lab(
      "<Lab>\n<Wall>\n<Corner X=\"0\" Y=\"0\"/><Corner X=\"1\" Y=\"1\"/><Corner X=\"1\" Y=\"0\"/>"
      "<Corner X=\"0\" Y=\"1\"/></Wall></Lab>",
      "bow.xml");
  ASSERT_FALSE(lab.ok());
  EXPECT_EQ(lab.error().where, "bow.xml:2: Wall");
  EXPECT_NE(lab.error().what.find("simple closed outline"), std::string::npos) << lab.error().what;
}

TEST(LabFile, WallWithoutOrientationIsAnError) {
  // lab_files_fuzz: these corners go out and straight back (corner 2) and enclose no area; the total-turn
  // test called this outline and its reverse both clockwise, so the loader's output was not counter-clockwise.
  const std::string there = "<Corner X=\"0\" Y=\"0\"/><Corner X=\"1\" Y=\"1\"/><Corner X=\"0\" Y=\"0\"/>"
                            "<Corner X=\"0\" Y=\"1\"/>";
  const std::string back = "<Corner X=\"0\" Y=\"1\"/><Corner X=\"0\" Y=\"0\"/><Corner X=\"1\" Y=\"1\"/>"
                           "<Corner X=\"0\" Y=\"0\"/>";
  // A repeated corner (a zero-length edge from corner 2 to 3) made the test read a heading of 0 there.
  const std::string repeated = "<Corner X=\"0\" Y=\"0\"/><Corner X=\"1\" Y=\"0\"/><Corner X=\"1\" Y=\"0\"/>"
                               "<Corner X=\"0\" Y=\"1\"/>";
  for (const std::string& corners : {there, back, repeated}) {
    const auto lab = parse_lab("<Lab Width=\"4\" Height=\"4\">\n<Wall Height=\"1\">" + corners + "</Wall></Lab>",
                               "w.xml");
    ASSERT_FALSE(lab.ok()) << corners;
    EXPECT_EQ(lab.error().where, "w.xml:2: Wall");
    EXPECT_NE(lab.error().what.find("simple closed outline (corner "), std::string::npos) << lab.error().what;
  }
  EXPECT_NE(parse_lab("<Lab><Wall>" + repeated + "</Wall></Lab>", "w.xml").error().what.find("corner 2 repeats"),
            std::string::npos);
}

TEST(LabFile, MalformedXmlNamesTheLine) {
  const auto lab = parse_lab("<Lab>\n<Beacon X=\"1\" Y=\"2\">\n</Lab>", "m.xml");
  ASSERT_FALSE(lab.ok());
  EXPECT_EQ(lab.error().where, "m.xml:3");  // where the unmatched end tag is
  EXPECT_NE(lab.error().what.find("malformed XML"), std::string::npos);
}

TEST(LoaderErrors, MissingNonNumericAndMalformedInEveryFileKind) {
  struct Case {
    const char* kind;
    std::string text;
    std::string where;
    std::string what;
  };
  const Case cases[] = {
      {"lab", "<Lab>\n<Target X=\"1\"\n Radius=\"2\"/></Lab>", "f.xml:2: Target@Y", "missing attribute"},
      {"lab", "<Lab>\n\n<Beacon X=\"1\" Y=\"two\"/></Lab>", "f.xml:3: Beacon@Y", "not a number: 'two'"},
      {"lab", "<Lab>\n<Wall><Corner X=\"1\" Y=\"2\"/>\n</Lab>", "f.xml:3", "malformed XML: Start-end tags mismatch"},
      {"grid", "<Grid>\n<Position Y=\"1\"/>\n</Grid>", "f.xml:2: Position@X", "missing attribute"},
      {"grid", "<Grid>\n<Position X=\"1\" Y=\"1\" Dir=\"east\"/>\n</Grid>", "f.xml:2: Position@Dir",
       "not a number: 'east'"},
      {"grid", "<Grid>\n<Position X=\"1\" Y=\"1\"\n</Grid>", "f.xml:3", "malformed XML: Error parsing start element tag"},
      {"param", "<Parameters\n CycleTime=\"fifty\"/>", "f.xml:1: Parameters@CycleTime", "not an integer: 'fifty'"},
      {"param", "<Parameters SimTime=\"10\"/>\n<Parameters/>", "f.xml:1", "malformed XML: more than one root element"},
      {"param", "<Parameters SimTime=\"10\"", "f.xml:1", "malformed XML: Error parsing start element tag"},
  };
  const auto error_of = [](const auto& result) { return result.ok() ? Error{"(loaded)", ""} : result.error(); };
  for (const Case& c : cases) {
    const std::string kind = c.kind;
    const Error e = kind == "lab"    ? error_of(parse_lab(c.text, "f.xml"))
                    : kind == "grid" ? error_of(parse_grid(c.text, "f.xml"))
                                     : error_of(parse_parameters(c.text, "f.xml", SimParameters{}));
    EXPECT_EQ(e.where, c.where) << c.text;
    EXPECT_EQ(e.what, c.what) << c.text;
  }
}

TEST(LabFile, MissingFile) {
  const auto lab = load_lab("/nonexistent/dir/lab.xml");
  ASSERT_FALSE(lab.ok());
  EXPECT_EQ(lab.error().message(), "cannot open /nonexistent/dir/lab.xml");
  EXPECT_EQ(load_grid("/nonexistent/g.xml").error().message(), "cannot open /nonexistent/g.xml");
}

TEST(LabFile, AFolderIsAnErrorNotAnException) {
  // Reading a folder through an ifstream throws from inside the iterator; it must come back as an Error.
  const std::string folder = fs::temp_directory_path().string();
  const std::string expected = "cannot read " + folder + ": a folder, not a file";
  EXPECT_EQ(load_lab(folder).error().message(), expected);
  EXPECT_EQ(load_grid(folder).error().message(), expected);
  EXPECT_EQ(load_parameters(folder, SimParameters{}).error().message(), expected);
}

TEST(GridFile, ErrorsAndDefaults) {
  auto grid = parse_grid("<Grid>\n<Position X=\"1\" Y=\"2\"/>\n</Grid>", "g.xml");
  ASSERT_TRUE(grid.ok()) << grid.error().message();
  EXPECT_EQ(grid->positions[0].dir_deg, 0.0);
  const ErrorCase cases[] = {
      {"<Grid>\n<Position X=\"1\" Y=\"b\" Dir=\"0\"/>\n</Grid>", "g.xml:2: Position@Y", "not a number: 'b'"},
      {"<Grid/>", "g.xml:1: Grid", "a Grid needs at least one Position"},
      {"<Lab/>", "g.xml:1: Lab", "the root element must be Grid, not 'Lab'"},
      {"<Grid><Pos X=\"1\" Y=\"1\"/></Grid>", "g.xml:1: Pos", "unknown element in a Grid"},
  };
  for (const ErrorCase& c : cases) {
    grid = parse_grid(c.text, "g.xml");
    ASSERT_FALSE(grid.ok()) << c.text;
    EXPECT_EQ(grid.error().where, c.where) << c.text;
    EXPECT_EQ(grid.error().what, c.what) << c.text;
  }
}

}  // namespace
}  // namespace tbots::protocol
