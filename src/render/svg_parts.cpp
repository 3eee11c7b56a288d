#include "svg_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>

#include "tbots/core/angles.hpp"

namespace tbots::render::svg {
namespace {

constexpr std::array<const char*, 10> RobotColors{"#4e79a7", "#f28e2b", "#59a14f", "#b07aa1", "#edc948",
                                                  "#76b7b2", "#ff9da7", "#9c755f", "#bab0ac", "#e15759"};

}  // namespace

const char* robot_color(int slot) {
  const auto i = static_cast<std::size_t>(std::max(slot - 1, 0)) % RobotColors.size();
  return RobotColors[i];
}

std::string fmt(double v) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.2f", v);
  return buf.data();
}

std::string short_num(double v) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%g", v);
  return buf.data();
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters are not allowed in XML 1.0 text.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

std::string wall_fill(double height, double max_height) {
  const double t = std::clamp(height / std::max(max_height, 1e-9), 0.0, 1.0);
  const int v = static_cast<int>(std::lround(200.0 - 150.0 * t));
  std::array<char, 16> buf{};
  std::snprintf(buf.data(), buf.size(), "#%02x%02x%02x", v, v, v + 8 > 255 ? 255 : v + 8);
  return buf.data();
}

std::vector<double> wall_heights(const Lab& lab) {
  std::set<double> h{border_wall(lab).height};
  for (const Wall& w : lab.walls) h.insert(w.height);
  return {h.begin(), h.end()};
}

std::string maze_elements(const Lab& lab, const View& v) {
  const std::vector<double> heights = wall_heights(lab);
  const double max_h = heights.empty() ? 4.0 : heights.back();
  std::string out;
  out += "<rect class=\"floor\" x=\"" + fmt(v.x(0)) + "\" y=\"" + fmt(v.y(lab.height)) + "\" width=\"" +
         fmt(lab.width * v.scale) + "\" height=\"" + fmt(lab.height * v.scale) + "\" fill=\"#fbfaf5\"/>\n";
  out += "<g class=\"targets\">\n";
  for (std::size_t i = 0; i < lab.targets.size(); ++i) {
    const Target& t = lab.targets[i];
    out += "<circle class=\"target\" data-index=\"" + std::to_string(i) + "\" cx=\"" +
           fmt(v.x(t.position.x)) + "\" cy=\"" + fmt(v.y(t.position.y)) + "\" r=\"" +
           fmt(t.radius * v.scale) +
           "\" fill=\"#bbf7d0\" fill-opacity=\"0.6\" stroke=\"#15803d\" stroke-width=\"1.5\"/>\n";
    if (t.radius > RobotRadius) {
      out += "<circle class=\"target-body\" cx=\"" + fmt(v.x(t.position.x)) + "\" cy=\"" +
             fmt(v.y(t.position.y)) + "\" r=\"" + fmt((t.radius - RobotRadius) * v.scale) +
             "\" fill=\"none\" stroke=\"#15803d\" stroke-width=\"1\" stroke-dasharray=\"5,4\"/>\n";
    }
  }
  out += "</g>\n<g class=\"walls\">\n";
  const Wall border = border_wall(lab);
  // The border as a frame of its height's colour, drawn as a thick outline just outside the arena.
  out += "<rect class=\"wall border\" data-height=\"" + fmt(border.height) + "\" x=\"" + fmt(v.x(0) - 3) +
         "\" y=\"" + fmt(v.y(lab.height) - 3) + "\" width=\"" + fmt(lab.width * v.scale + 6) +
         "\" height=\"" + fmt(lab.height * v.scale + 6) + "\" fill=\"none\" stroke=\"" +
         wall_fill(border.height, max_h) + "\" stroke-width=\"6\"/>\n";
  for (const Wall& w : lab.walls) {
    out += "<polygon class=\"wall\" data-height=\"" + fmt(w.height) + "\" points=\"";
    for (std::size_t i = 0; i < w.corners.size(); ++i) {
      if (i > 0) out += ' ';
      out += v.xy(w.corners[i]);
    }
    out += "\" fill=\"" + wall_fill(w.height, max_h) + "\" stroke=\"#374151\" stroke-width=\"0.5\"/>\n";
  }
  out += "</g>\n<g class=\"beacons\">\n";
  for (const Beacon& b : lab.beacons) {
    const double cx = v.x(b.position.x);
    const double cy = v.y(b.position.y);
    const double r = 0.35 * v.scale;
    // A four-pointed star: easy to tell from the robots' discs.
    out += "<polygon class=\"beacon\" data-height=\"" + fmt(b.height) + "\" points=\"" + fmt(cx) + "," +
           fmt(cy - r) + " " + fmt(cx + r * 0.3) + "," + fmt(cy - r * 0.3) + " " + fmt(cx + r) + "," +
           fmt(cy) + " " + fmt(cx + r * 0.3) + "," + fmt(cy + r * 0.3) + " " + fmt(cx) + "," + fmt(cy + r) +
           " " + fmt(cx - r * 0.3) + "," + fmt(cy + r * 0.3) + " " + fmt(cx - r) + "," + fmt(cy) + " " +
           fmt(cx - r * 0.3) + "," + fmt(cy - r * 0.3) +
           "\" fill=\"#facc15\" stroke=\"#854d0e\" stroke-width=\"1\"/>\n";
  }
  out += "</g>\n";
  return out;
}

std::string heading_tick(const View& v, Vec2 c, double dir_deg, double length, const char* color,
                         double width) {
  const Vec2 tip = c + unit(deg_to_rad(dir_deg)) * length;
  return "<line x1=\"" + fmt(v.x(c.x)) + "\" y1=\"" + fmt(v.y(c.y)) + "\" x2=\"" + fmt(v.x(tip.x)) +
         "\" y2=\"" + fmt(v.y(tip.y)) + "\" stroke=\"" + color + "\" stroke-width=\"" + fmt(width) + "\"/>";
}

std::string polyline(const std::vector<Vec2>& pts, const View& v, const std::string& attrs) {
  std::string out = "<polyline " + attrs + " fill=\"none\" points=\"";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) out += ' ';
    out += v.xy(pts[i]);
  }
  out += "\"/>";
  return out;
}

std::string cross(Vec2 p, const View& v, const std::string& group_attrs, double half_px) {
  const double x = v.x(p.x);
  const double y = v.y(p.y);
  return "<g " + group_attrs + " stroke-width=\"2\"><line x1=\"" + fmt(x - half_px) + "\" y1=\"" +
         fmt(y - half_px) + "\" x2=\"" + fmt(x + half_px) + "\" y2=\"" + fmt(y + half_px) +
         "\"/><line x1=\"" + fmt(x - half_px) + "\" y1=\"" + fmt(y + half_px) + "\" x2=\"" +
         fmt(x + half_px) + "\" y2=\"" + fmt(y - half_px) + "\"/></g>\n";
}

}  // namespace tbots::render::svg
