#include "tbots/render/map_picture.hpp"

#include <algorithm>

#include "svg_parts.hpp"

namespace tbots::render {
namespace {

using namespace svg;

constexpr const char* OccupiedFill = "#dc2626";
constexpr const char* FreeFill = "#93c5fd";
constexpr const char* PlanStroke = "#7c3aed";

// One row's runs of Occupied or Free cells as rectangles (a 0.2 grid has ~10,000 cells in the picture).
std::string cell_runs(const MapSnapshot& m, const View& v, double x_min, double x_max, double y_min,
                      double y_max) {
  std::string out = "<g class=\"map-cells\">\n";
  for (int y = 0; y < m.height; ++y) {
    const double y0 = m.origin.y + y * m.cell_size;
    if (y0 + m.cell_size <= y_min || y0 >= y_max) continue;
    int x = 0;
    while (x < m.width) {
      const MapCell c = m.cells[static_cast<std::size_t>(y * m.width + x)];
      int end = x + 1;
      while (end < m.width && m.cells[static_cast<std::size_t>(y * m.width + end)] == c) ++end;
      const double x0 = std::max(m.origin.x + x * m.cell_size, x_min);
      const double x1 = std::min(m.origin.x + end * m.cell_size, x_max);
      if (c != MapCell::Unknown && x1 > x0) {
        const double top = std::min(y0 + m.cell_size, y_max);
        const double bottom = std::max(y0, y_min);
        const bool occupied = c == MapCell::Occupied;
        out += std::string("<rect class=\"") + (occupied ? "map-occupied" : "map-free") + "\" x=\"" +
               fmt(v.x(x0)) + "\" y=\"" + fmt(v.y(top)) + "\" width=\"" + fmt((x1 - x0) * v.scale) +
               "\" height=\"" + fmt((top - bottom) * v.scale) + "\" fill=\"" +
               (occupied ? OccupiedFill : FreeFill) + "\" fill-opacity=\"" + (occupied ? "0.7" : "0.3") +
               "\"/>\n";
      }
      x = end;
    }
  }
  out += "</g>\n";
  return out;
}

std::string robot_disc(const MapRobot& r, const View& v, bool own) {
  return "<g class=\"" + std::string(own ? "map-robot" : "map-teammate") + "\" data-slot=\"" +
         std::to_string(r.slot) + "\"><circle cx=\"" + fmt(v.x(r.position.x)) + "\" cy=\"" +
         fmt(v.y(r.position.y)) + "\" r=\"" + fmt(RobotRadius * v.scale) + "\" fill=\"" +
         (own ? robot_color(r.slot) : "none") + "\" fill-opacity=\"0.8\" stroke=\"" + robot_color(r.slot) +
         "\" stroke-width=\"2\"/>" + heading_tick(v, r.position, r.dir_deg, RobotRadius, "#111827", 2) +
         "</g>\n";
}

}  // namespace

Status MapSnapshot::validate() const {
  if (!(cell_size > 0.0)) return Error{"cell_size", "must be > 0"};
  if (width < 0 || height < 0) return Error{"width, height", "must be >= 0"};
  if (cells.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    return Error{"cells", "must hold width * height values"};
  return ok_status();
}

Status MapPictureOptions::validate() const {
  if (!(scale_px > 0.0)) return Error{"scale_px", "must be > 0"};
  if (!(outside >= 0.0)) return Error{"outside", "must be >= 0"};
  return ok_status();
}

std::string render_map_svg(const Lab& lab, const MapSnapshot& map, const MapPictureOptions& options) {
  View v;
  v.scale = options.scale_px;
  v.lab_height = lab.height;
  v.ox = Margin + options.outside * v.scale;
  v.oy = TitleBand + 18.0 + options.outside * v.scale;
  const double width = (lab.width + 2 * options.outside) * v.scale + 2 * Margin;
  const double legend_y = v.oy + (lab.height + options.outside) * v.scale + Margin + 8;
  const double height = legend_y + 16;
  std::string title = lab.name + " \u2014 robot " + std::to_string(map.robot.slot) + "'s map at cycle " +
                      std::to_string(map.time);
  if (map.seed) title += " \u2014 seed " + std::to_string(*map.seed);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(width) + "\" height=\"" + fmt(height) +
         "\" viewBox=\"0 0 " + fmt(width) + " " + fmt(height) + "\" font-family=\"sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out += "<text class=\"title\" x=\"" + fmt(Margin) + "\" y=\"26\" font-size=\"16\" font-weight=\"bold\">" +
         xml_escape(title) + "</text>\n";
  out += "<text class=\"note\" x=\"" + fmt(Margin) + "\" y=\"46\" font-size=\"12\">" + xml_escape(map.note) +
         "</text>\n";
  out += maze_elements(lab, v);
  out += cell_runs(map, v, -options.outside, lab.width + options.outside, -options.outside,
                   lab.height + options.outside);
  if (map.plan.size() >= 2) {
    out += polyline(map.plan, v,
                    std::string("class=\"plan\" stroke=\"") + PlanStroke +
                        "\" stroke-width=\"2.5\" stroke-linejoin=\"round\"") +
           "\n";
  }
  if (map.goal)
    out += cross(*map.goal, v, std::string("class=\"map-goal\" stroke=\"") + PlanStroke + "\"", 7);
  for (const MapRobot& r : map.teammates) out += robot_disc(r, v, false);
  out += robot_disc(map.robot, v, true);
  if (map.estimated) out += cross(*map.estimated, v, "class=\"map-estimate\" stroke=\"#111827\"", 4);
  out += "<g class=\"legend\" font-size=\"12\" fill=\"#111827\">";
  out += "<rect x=\"" + fmt(Margin) + "\" y=\"" + fmt(legend_y - 6) +
         "\" width=\"16\" height=\"12\" fill=\"" + OccupiedFill + "\" fill-opacity=\"0.7\"/><text x=\"" +
         fmt(Margin + 20) + "\" y=\"" + fmt(legend_y + 4) + "\">Occupied in its map</text>";
  out += "<rect x=\"" + fmt(Margin + 170) + "\" y=\"" + fmt(legend_y - 6) +
         "\" width=\"16\" height=\"12\" fill=\"" + FreeFill + "\" fill-opacity=\"0.3\"/><text x=\"" +
         fmt(Margin + 190) + "\" y=\"" + fmt(legend_y + 4) + "\">Free (white: Unknown)</text>";
  out += "<line x1=\"" + fmt(Margin + 360) + "\" y1=\"" + fmt(legend_y) + "\" x2=\"" + fmt(Margin + 378) +
         "\" y2=\"" + fmt(legend_y) + "\" stroke=\"" + PlanStroke + "\" stroke-width=\"3\"/><text x=\"" +
         fmt(Margin + 382) + "\" y=\"" + fmt(legend_y + 4) +
         "\">its plan, \u00d7 its goal; discs: true poses, black \u00d7: its estimate</text>";
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace tbots::render
