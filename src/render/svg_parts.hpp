#pragma once
// SVG pieces the match picture and the map picture share: numbers, escaping, the lab-to-pixel view, the
// maze itself, lines.
#include <string>
#include <string_view>
#include <vector>

#include "tbots/core/lab.hpp"

namespace tbots::render::svg {

constexpr double RobotRadius = 0.5;
constexpr double TitleBand = 40.0;  // px above the maze
constexpr double Margin = 16.0;     // px left, right and between maze and legend

/// Robot colours (Tableau 10), apart from each other and from the red of collision marks.
const char* robot_color(int slot);
/// Two decimals (pixel coordinates).
std::string fmt(double v);
/// %g (labels: 3, 1.5).
std::string short_num(double v);
/// Text safe for XML 1.0 content and attributes.
std::string xml_escape(std::string_view s);

// Lab frame (origin bottom-left, y up) to picture pixels (y down).
struct View {
  double scale = 32.0;
  double ox = Margin;
  double oy = TitleBand;
  double lab_height = 14.0;
  [[nodiscard]] double x(double lab_x) const { return ox + lab_x * scale; }
  [[nodiscard]] double y(double lab_y) const { return oy + (lab_height - lab_y) * scale; }
  [[nodiscard]] std::string xy(Vec2 p) const { return fmt(x(p.x)) + "," + fmt(y(p.y)); }
};

/// Grey by height: low walls light, the border (height 4) dark.
std::string wall_fill(double height, double max_height);
/// The distinct wall heights, the border's included, ascending.
std::vector<double> wall_heights(const Lab& lab);
/// Floor, targets (with the whole-body circle), walls with the border, beacons.
std::string maze_elements(const Lab& lab, const View& v);
/// A line of `length` lab units from `c` in direction dir_deg.
std::string heading_tick(const View& v, Vec2 c, double dir_deg, double length, const char* color,
                         double width);
/// A 2-px × of half-width half_px at p: a <g> with group_attrs (class, stroke, ...) holding two <line>s.
std::string cross(Vec2 p, const View& v, const std::string& group_attrs, double half_px);
/// <polyline> through pts with the given attributes and no fill.
std::string polyline(const std::vector<Vec2>& pts, const View& v, const std::string& attrs);

}  // namespace tbots::render::svg
