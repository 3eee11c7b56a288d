#include "tbots/core/mirror.hpp"

#include <algorithm>
#include <cmath>

namespace tbots {
namespace {

Vec2 mirror_point(Vec2 p, const Lab& lab, MirrorAxes axes) {
  return {axes.x ? lab.width - p.x : p.x, axes.y ? lab.height - p.y : p.y};
}

}  // namespace

std::optional<MirrorAxes> parse_mirror_axes(std::string_view text) {
  if (text == "x") return MirrorAxes{true, false};
  if (text == "y") return MirrorAxes{false, true};
  if (text == "xy") return MirrorAxes{true, true};
  return std::nullopt;
}

Lab mirrored(Lab lab, MirrorAxes axes) {
  for (Beacon& b : lab.beacons) b.position = mirror_point(b.position, lab, axes);
  for (Target& t : lab.targets) t.position = mirror_point(t.position, lab, axes);
  for (Wall& w : lab.walls) {
    for (Vec2& c : w.corners) c = mirror_point(c, lab, axes);
    // One reflection turns a counter-clockwise polygon clockwise; two are a rotation.
    if (axes.x != axes.y) std::reverse(w.corners.begin(), w.corners.end());
  }
  return lab;
}

Grid mirrored(Grid grid, const Lab& lab, MirrorAxes axes) {
  for (GridPosition& g : grid.positions) {
    g.position = mirror_point(g.position, lab, axes);
    double d = g.dir_deg;
    if (axes.x) d = 180.0 - d;
    if (axes.y) d = -d;
    g.dir_deg = d - 360.0 * std::floor((d + 180.0) / 360.0);
  }
  return grid;
}

}  // namespace tbots
