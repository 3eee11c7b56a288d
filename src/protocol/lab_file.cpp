// Lab files (PROTOCOL.md 8.1): Beacon, Target, Wall/Corner and the [CUR] Row/Pattern maze rows.
#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>

#include "protocol/file_text.hpp"
#include "protocol/number_format.hpp"
#include "protocol/xml_access.hpp"
#include "tbots/core/angles.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace tbots::protocol {
namespace {

using detail::Locator;

// Row/Pattern geometry of the official loader: 2x2 cells, wall half-thickness 0.05 cell, no gap.
constexpr double CellSize = 2.0;
constexpr double WallHalfWidthCells = 0.05;
constexpr double RowWallHeight = 4.0;
// The official check of a wall's total turn (radians).
constexpr double TurnTolerance = 0.001;
// A corner turning by more than pi minus this goes (almost) straight back along its previous edge.
constexpr double ReversalTolerance = 0.001;

Vec2 rotated(Vec2 v, double a) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  return {v.x * c - v.y * s, v.x * s + v.y * c};
}

// Sum of the signed turns at every corner, walking the boundary once: +2pi counter-clockwise,
// -2pi clockwise, anything else for a self-crossing or degenerate outline.
double total_turn(const std::vector<Vec2>& c) {
  double heading = angle_of(c.front() - c.back());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    const Vec2 edge = c[i + 1] - c[i];
    sum += angle_of(rotated(edge, -heading));
    heading = angle_of(edge);
  }
  sum += angle_of(rotated(c.front() - c.back(), -heading));
  return sum;
}

// The first corner (0-based) whose turn has no sign: a zero-length edge into or out of it (atan2(0, 0) = 0)
// or an edge going straight back (+pi and -pi are the same turn). total_turn's verdict is arbitrary there:
// it can call an outline and its reverse both clockwise (found by lab_files_fuzz).
std::optional<std::size_t> corner_without_turn(const std::vector<Vec2>& c) {
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 in = c[i] - c[(i + n - 1) % n];
    const Vec2 out = c[(i + 1) % n] - c[i];
    if (in == Vec2{} || out == Vec2{}) return i;
    if (std::abs(angle_of(rotated(out, -angle_of(in)))) > Pi - ReversalTolerance) return i;
  }
  return std::nullopt;
}

Status orient_wall(Wall& wall, pugi::xml_node node, const Locator& locator) {
  if (wall.corners.size() < 3) {
    return locator.error(node, {},
                         "a wall needs at least 3 corners, this one has " +
                             std::to_string(wall.corners.size()) + " (the official simulator drops it)");
  }
  if (const auto corner = corner_without_turn(wall.corners)) {
    return locator.error(node, {},
                         "the corners do not make a simple closed outline (corner " + std::to_string(*corner + 1) +
                             " repeats its neighbour or turns straight back, so the wall has no orientation)");
  }
  const double turn = total_turn(wall.corners);
  if (std::abs(turn - 2.0 * Pi) < TurnTolerance) return ok_status();
  if (std::abs(turn + 2.0 * Pi) < TurnTolerance) {
    std::reverse(wall.corners.begin(), wall.corners.end());
    return ok_status();
  }
  return locator.error(node, {},
                       "the corners do not make a simple closed outline (total turn " +
                           detail::format_g(rad_to_deg(turn)) +
                           " deg, not +-360; the official simulator drops it)");
}

Wall rectangle(double x0, double y0, double x1, double y1) {
  return Wall{RowWallHeight, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// One Row of an ASCII maze (PROTOCOL.md 8.1.1), with the official arithmetic so the corners are the same
// doubles.
void expand_row(int row, std::string_view pattern, std::vector<Wall>& walls) {
  if (row % 2 == 0) {
    // Even rows: '|' at column c is a vertical wall at x = 2(c+1)/3 spanning the cell row.
    for (std::size_t col = 0; col < pattern.size(); ++col) {
      if (pattern[col] != '|') continue;
      const double centre = static_cast<double>(col + 1) / 3.0;
      walls.push_back(rectangle((centre - WallHalfWidthCells) * CellSize, (row * 0.5) * CellSize,
                                (centre + WallHalfWidthCells) * CellSize, (row * 0.5 + 1.0) * CellSize));
    }
    return;
  }
  // Odd rows: columns 0, 3, 6... are cells; runs of '-' merge into one horizontal wall. A run still open at
  // the end of the pattern is lost, as in the official loader (only 14-cell rows close at column 39).
  bool in_wall = false;
  std::size_t start = 0;
  for (std::size_t col = 0; col < pattern.size(); ++col) {
    if (col % 3 != 0) continue;
    const char c = pattern[col];
    if (c == '-' && !in_wall) {
      in_wall = true;
      start = col;
    }
    if ((c == ' ' && in_wall) || (c == '-' && col == 39)) {
      in_wall = false;
      const std::size_t end = c == '-' ? col : col - 3;
      const double y = (row + 1) * 0.5;
      walls.push_back(
          rectangle((static_cast<double>(start) / 3.0) * CellSize, (y - WallHalfWidthCells) * CellSize,
                    (static_cast<double>(end) / 3.0 + 1.0) * CellSize, (y + WallHalfWidthCells) * CellSize));
    }
  }
}

Status no_text(pugi::xml_node node, const Locator& locator) {
  for (pugi::xml_node child : node.children()) {
    if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(node, {}, "unexpected text");
    }
  }
  return ok_status();
}

Status no_children(pugi::xml_node node, const Locator& locator) {
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_element) return locator.error(child, {}, "not allowed here");
  }
  return no_text(node, locator);
}

Result<double> number_at_least(pugi::xml_node node, const char* name, double fallback, double min,
                               bool strict, const Locator& locator) {
  auto v = detail::optional_number(node, name, locator);
  if (!v.ok()) return v.error();
  const double value = v->value_or(fallback);
  if (strict ? !(value > min) : !(value >= min)) {
    return locator.error(node, name,
                         std::string("must be ") + (strict ? "> " : ">= ") + detail::format_g(min) +
                             ", got '" + node.attribute(name).value() + "'");
  }
  return value;
}

Status read_beacon(pugi::xml_node node, const Locator& locator, Lab& lab) {
  Status s = detail::only_attributes(node, {"X", "Y", "Height"}, locator);
  if (!s.ok()) return s;
  auto x = detail::required_number(node, "X", locator);
  if (!x.ok()) return x.error();
  auto y = detail::required_number(node, "Y", locator);
  if (!y.ok()) return y.error();
  auto height = number_at_least(node, "Height", 0.0, 0.0, false, locator);
  if (!height.ok()) return height.error();
  lab.beacons.push_back(Beacon{{*x, *y}, *height});
  return no_children(node, locator);
}

Status read_target(pugi::xml_node node, const Locator& locator, Lab& lab) {
  Status s = detail::only_attributes(node, {"X", "Y", "Radius"}, locator);
  if (!s.ok()) return s;
  auto x = detail::required_number(node, "X", locator);
  if (!x.ok()) return x.error();
  auto y = detail::required_number(node, "Y", locator);
  if (!y.ok()) return y.error();
  auto radius = number_at_least(node, "Radius", 2.0, 0.0, true, locator);
  if (!radius.ok()) return radius.error();
  lab.targets.push_back(Target{{*x, *y}, *radius});
  return no_children(node, locator);
}

Status read_wall(pugi::xml_node node, const Locator& locator, Lab& lab) {
  Status s = detail::only_attributes(node, {"Height"}, locator);
  if (!s.ok()) return s;
  auto height = number_at_least(node, "Height", 4.0, 0.0, false, locator);
  if (!height.ok()) return height.error();
  Wall wall;
  wall.height = *height;
  for (pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    if (std::string_view(child.name()) != "Corner") {
      return locator.error(child, {}, "unknown element in a Wall");
    }
    s = detail::only_attributes(child, {"X", "Y"}, locator);
    if (!s.ok()) return s;
    auto x = detail::optional_number(child, "X", locator);
    if (!x.ok()) return x.error();
    auto y = detail::optional_number(child, "Y", locator);
    if (!y.ok()) return y.error();
    wall.corners.push_back(Vec2{x->value_or(0.0), y->value_or(0.0)});
    s = no_children(child, locator);
    if (!s.ok()) return s;
  }
  s = no_text(node, locator);
  if (!s.ok()) return s;
  s = orient_wall(wall, node, locator);
  if (!s.ok()) return s;
  lab.walls.push_back(std::move(wall));
  return ok_status();
}

Status read_row(pugi::xml_node node, const Locator& locator, Lab& lab) {
  Status s = detail::only_attributes(node, {"Pos", "Pattern"}, locator);
  if (!s.ok()) return s;
  auto pos = detail::optional_integer(node, "Pos", 0, INT_MAX, locator);
  if (!pos.ok()) return pos.error();
  auto pattern = detail::required_string(node, "Pattern", locator);
  if (!pattern.ok()) return pattern.error();
  expand_row(static_cast<int>(pos->value_or(0)), *pattern, lab.walls);
  return no_children(node, locator);
}

}  // namespace

Result<Lab> parse_lab(std::string_view text, std::string_view file_name) {
  const Locator locator{std::string(file_name), text};
  pugi::xml_document doc;
  const Status parsed = detail::parse_document(doc, text, pugi::parse_default, locator);
  if (!parsed.ok()) return parsed.error();
  const pugi::xml_node root = detail::root_element(doc);
  if (std::string_view(root.name()) != "Lab") {
    return locator.error(root, {}, "the root element must be Lab, not '" + std::string(root.name()) + "'");
  }
  Status s = detail::only_attributes(root, {"Name", "Width", "Height"}, locator);
  if (!s.ok()) return s.error();
  Lab lab;
  if (const pugi::xml_attribute name = root.attribute("Name")) lab.name = name.value();
  auto width = number_at_least(root, "Width", 16.0, 0.0, true, locator);
  if (!width.ok()) return width.error();
  auto height = number_at_least(root, "Height", 16.0, 0.0, true, locator);
  if (!height.ok()) return height.error();
  lab.width = *width;
  lab.height = *height;

  for (pugi::xml_node child : root.children()) {
    if (child.type() != pugi::node_element) continue;
    const std::string_view name = child.name();
    if (name == "Beacon") {
      s = read_beacon(child, locator, lab);
    } else if (name == "Target") {
      s = read_target(child, locator, lab);
    } else if (name == "Wall") {
      s = read_wall(child, locator, lab);
    } else if (name == "Row") {
      s = read_row(child, locator, lab);
    } else {
      s = locator.error(child, {}, "unknown element in a Lab");
    }
    if (!s.ok()) return s.error();
  }
  s = no_text(root, locator);
  if (!s.ok()) return s.error();
  return lab;
}

Result<Lab> load_lab(const std::string& path) {
  auto text = detail::read_file_text(path);
  if (!text.ok()) return text.error();
  return parse_lab(*text, path);
}

}  // namespace tbots::protocol
