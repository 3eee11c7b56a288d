// The map picture: cells as merged row runs at the right pixels, the plan, the robots, the bounds checks.
#include "tbots/render/map_picture.hpp"

#include <gtest/gtest.h>

#include <pugixml.hpp>
#include <string>

namespace tbots::render {
namespace {

Lab small_lab() {
  Lab lab;
  lab.name = "map <test>";
  lab.width = 10;
  lab.height = 6;
  lab.walls.push_back(Wall{3.0, {{4, 2}, {5, 2}, {5, 4}, {4, 4}}});
  return lab;
}

// 4 x 2 cells of 0.5 from lab (1, 1): row 0 = O O F U, row 1 = U F F O.
MapSnapshot small_map() {
  MapSnapshot m;
  m.time = 120;
  m.seed = 7;
  m.robot = {2, {3, 3}, 90.0};
  m.estimated = Vec2{3.1, 2.9};
  m.teammates = {{1, {7, 5}, 0.0}, {3, {8, 1}, 180.0}};
  m.origin = {1, 1};
  m.cell_size = 0.5;
  m.width = 4;
  m.height = 2;
  using C = MapCell;
  m.cells = {C::Occupied, C::Occupied, C::Free, C::Unknown, C::Unknown, C::Free, C::Free, C::Occupied};
  m.plan = {{3, 3}, {6, 3}, {6, 5}};
  m.goal = Vec2{6, 5};
  m.note = "mode Quest";
  return m;
}

TEST(MapPicture, CellsAreMergedRowRunsAtTheirLabPositions) {
  MapPictureOptions o;
  o.scale_px = 10;
  o.outside = 1;
  const std::string svg = render_map_svg(small_lab(), small_map(), o);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str())) << "not well-formed XML";
  const auto occupied = doc.select_nodes("//rect[@class='map-occupied']");
  const auto free = doc.select_nodes("//rect[@class='map-free']");
  ASSERT_EQ(occupied.size(), 2U);  // row 0's run of two, row 1's single cell
  ASSERT_EQ(free.size(), 2U);      // row 0's single cell, row 1's run of two
  // Lab x 1 -> 16 px margin + (1 + outside 1) * 10; lab y 1.5 (the run's top) -> 40 + 18 + 1 * 10 + (6 - 1.5)
  // * 10.
  const pugi::xml_node run = occupied[0].node();
  EXPECT_STREQ(run.attribute("x").value(), "36.00");
  EXPECT_STREQ(run.attribute("y").value(), "113.00");
  EXPECT_STREQ(run.attribute("width").value(), "10.00");
  EXPECT_STREQ(run.attribute("height").value(), "5.00");
  EXPECT_STREQ(occupied[1].node().attribute("x").value(), "51.00");
  EXPECT_STREQ(free[1].node().attribute("width").value(), "10.00");
  const auto plan = doc.select_node("//polyline[@class='plan']").node();
  ASSERT_TRUE(plan);
  EXPECT_STREQ(plan.attribute("points").value(), "56.00,98.00 86.00,98.00 86.00,78.00");
  EXPECT_TRUE(doc.select_node("//g[@class='map-robot' and @data-slot='2']"));
  EXPECT_EQ(doc.select_nodes("//g[@class='map-teammate']").size(), 2U);
  EXPECT_TRUE(doc.select_node("//g[@class='map-goal']"));
  EXPECT_TRUE(doc.select_node("//g[@class='map-estimate']"));
  EXPECT_EQ(doc.select_nodes("//polygon[@class='wall']").size(), 1U);
  const std::string title = doc.select_node("//text[@class='title']").node().child_value();
  EXPECT_NE(title.find("map <test>"), std::string::npos);
  EXPECT_NE(title.find("robot 2's map at cycle 120"), std::string::npos);
  EXPECT_NE(title.find("seed 7"), std::string::npos);
}

TEST(MapPicture, CellsBeyondTheShownMarginAreCutOff) {
  MapSnapshot m = small_map();
  m.origin = {-3.0, 1.0};  // columns from x = -3 to -1: all beyond the one unit shown
  MapPictureOptions o;
  o.outside = 1.0;
  o.scale_px = 10;
  const std::string svg = render_map_svg(small_lab(), m, o);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str()));
  // Row 0: O O (x -3..-2) cut; F (-2..-1.5) cut. Row 1: F F (-2.5..-1.5) cut; O (-1.5..-1) cut.
  EXPECT_EQ(doc.select_nodes("//rect[@class='map-occupied']").size(), 0U);
  EXPECT_EQ(doc.select_nodes("//rect[@class='map-free']").size(), 0U);
  m.origin = {-1.5, 1.0};  // now the first cell straddles x = -1: drawn from -1 on, half its width
  const std::string svg2 = render_map_svg(small_lab(), m, o);
  pugi::xml_document doc2;
  ASSERT_TRUE(doc2.load_string(svg2.c_str()));
  const auto occupied = doc2.select_nodes("//rect[@class='map-occupied']");
  ASSERT_EQ(occupied.size(), 2U);
  EXPECT_STREQ(occupied[0].node().attribute("x").value(), "16.00");
  EXPECT_STREQ(occupied[0].node().attribute("width").value(), "5.00");
}

TEST(MapPicture, AMapWithoutCellsOrPlanStillDrawsTheMazeAndRobot) {
  MapSnapshot m;
  m.robot = {1, {2, 2}, 0.0};
  const std::string svg = render_map_svg(small_lab(), m);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str()));
  EXPECT_FALSE(doc.select_node("//polyline[@class='plan']"));
  EXPECT_TRUE(doc.select_node("//g[@class='map-robot']"));
  EXPECT_FALSE(doc.select_node("//g[@class='map-estimate']"));
}

TEST(MapPicture, ValidateChecksTheCellCountAndOptions) {
  MapSnapshot m = small_map();
  EXPECT_TRUE(m.validate().ok());
  m.cells.pop_back();
  EXPECT_FALSE(m.validate().ok());
  m = small_map();
  m.cell_size = 0.0;
  EXPECT_FALSE(m.validate().ok());
  MapPictureOptions o;
  EXPECT_TRUE(o.validate().ok());
  o.outside = -1.0;
  EXPECT_FALSE(o.validate().ok());
  o = MapPictureOptions{};
  o.scale_px = 0.0;
  EXPECT_FALSE(o.validate().ok());
}

}  // namespace
}  // namespace tbots::render
