#include "tbots/render/picture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "svg_parts.hpp"
#include "tbots/core/angles.hpp"

namespace tbots::render {
namespace {

using namespace svg;

constexpr double LegendRow = 22.0;

// FSM mode colours, apart from the robot colours and from the red of collision marks.
const char* mode_color(team::TeamMode mode) {
  switch (mode) {
    case team::TeamMode::Quest:
      return "#2563eb";
    case team::TeamMode::BeaconFound:
      return "#d97706";
    case team::TeamMode::GroundFound:
      return "#059669";
    case team::TeamMode::GroundAccess:
      return "#7c3aed";
    case team::TeamMode::Done:
      return "#111827";
  }
  return "#000000";
}

constexpr std::array<team::TeamMode, team::TeamModeCount> AllModes{
    team::TeamMode::Quest, team::TeamMode::BeaconFound, team::TeamMode::GroundFound,
    team::TeamMode::GroundAccess, team::TeamMode::Done};

struct PathPoint {
  Vec2 p;
  std::optional<team::TeamMode> mode;
};

struct RobotTrack {
  int slot = 0;
  std::string name;
  GridPosition start;
  std::vector<PathPoint> path;
  std::vector<Vec2> said;
  std::vector<Vec2> heard;
  std::vector<Vec2> collisions;
  std::optional<TraceRobot> last;
  std::set<team::TeamMode> modes;
};

// One track per slot: decimated path with the mode carried forward, sparse radio markers, collisions.
std::vector<RobotTrack> tracks(const Trace& trace, const MatchInfo& info, const PictureOptions& o) {
  std::map<int, RobotTrack> by_slot;
  std::map<int, std::optional<team::TeamMode>> mode;
  std::map<int, Tick> last_said;
  std::map<int, Tick> last_heard;
  for (const TraceFrame& f : trace.frames) {
    std::set<int> collided;
    for (const TraceEvent& e : f.events) {
      if (e.kind == "CollisionStarted") collided.insert(e.slot);
    }
    for (const TraceRobot& r : f.robots) {
      const bool first = by_slot.find(r.slot) == by_slot.end();
      RobotTrack& t = by_slot[r.slot];
      if (first) {
        t.slot = r.slot;
        t.start = GridPosition{r.position, r.dir_deg};
        if (static_cast<std::size_t>(r.slot - 1) < info.starts.size() && r.slot >= 1) {
          t.start = info.starts[static_cast<std::size_t>(r.slot - 1)];
        }
      }
      if (!r.name.empty()) t.name = r.name;
      if (r.mode) {
        mode[r.slot] = r.mode;
        t.modes.insert(*r.mode);
      }
      const PathPoint pt{r.position, mode[r.slot]};
      if (t.path.empty() || distance(t.path.back().p, pt.p) >= o.min_step || t.path.back().mode != pt.mode) {
        t.path.push_back(pt);
      }
      if (r.said) {
        const auto it = last_said.find(r.slot);
        if (it == last_said.end() || f.time - it->second >= o.marker_every) {
          t.said.push_back(r.position);
          last_said[r.slot] = f.time;
        }
      }
      if (r.heard) {
        const auto it = last_heard.find(r.slot);
        if (it == last_heard.end() || f.time - it->second >= o.marker_every) {
          t.heard.push_back(r.position);
          last_heard[r.slot] = f.time;
        }
      }
      if (collided.count(r.slot) != 0U) t.collisions.push_back(r.position);
      t.last = r;
    }
  }
  std::vector<RobotTrack> out;
  for (auto& [slot, t] : by_slot) {
    // The final pose always ends the path, even if it was within min_step of the last kept point.
    if (t.last && (t.path.empty() || !(t.path.back().p == t.last->position))) {
      t.path.push_back(PathPoint{t.last->position, mode[slot]});
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::string title_text(const Lab& lab, const Trace& trace, const MatchInfo& info) {
  std::string s = lab.name;
  s += info.seed ? " \u2014 seed " + std::to_string(*info.seed) : std::string(" \u2014 seed ?");
  const std::optional<Tick> all_in = info.all_in_known ? info.all_in_cycle : all_in_time(trace, lab);
  s += all_in ? " \u2014 all in at cycle " + std::to_string(*all_in) : std::string(" \u2014 not all in");
  if (!trace.frames.empty()) s += " (final cycle " + std::to_string(trace.frames.back().time) + ")";
  return s;
}


std::string start_poses(const std::vector<RobotTrack>& ts, const View& v) {
  std::string out = "<g class=\"starts\">\n";
  for (const RobotTrack& t : ts) {
    const Vec2 c = t.start.position;
    out += "<g class=\"start\" data-slot=\"" + std::to_string(t.slot) + "\"><circle cx=\"" + fmt(v.x(c.x)) +
           "\" cy=\"" + fmt(v.y(c.y)) + "\" r=\"" + fmt(RobotRadius * v.scale) +
           "\" fill=\"none\" stroke=\"" + robot_color(t.slot) +
           "\" stroke-width=\"1.5\" stroke-dasharray=\"3,2\"/>" +
           heading_tick(v, c, t.start.dir_deg, RobotRadius, robot_color(t.slot), 1.5) + "</g>\n";
  }
  out += "</g>\n";
  return out;
}


// The robot colour as a wide pale underlay (who), the mode colour on top (what it was doing).
std::string robot_path(const RobotTrack& t, const View& v) {
  std::string out = "<g class=\"robot-path\" data-slot=\"" + std::to_string(t.slot) + "\" data-name=\"" +
                    xml_escape(t.name) + "\">\n";
  std::vector<Vec2> all;
  for (const PathPoint& p : t.path) all.push_back(p.p);
  out += polyline(all, v,
                  std::string("class=\"underlay\" stroke=\"") + robot_color(t.slot) +
                      "\" stroke-opacity=\"0.35\" stroke-width=\"6\" stroke-linejoin=\"round\" "
                      "stroke-linecap=\"round\"") +
         "\n";
  std::size_t i = 0;
  while (i + 1 < t.path.size()) {
    const std::optional<team::TeamMode> m = t.path[i + 1].mode;
    std::vector<Vec2> seg{t.path[i].p};
    while (i + 1 < t.path.size() && t.path[i + 1].mode == m) {
      seg.push_back(t.path[i + 1].p);
      ++i;
    }
    if (seg.size() < 2) {
      // A mode change at a single point: draw it as part of the next segment.
      seg.push_back(t.path[i + 1].p);
      ++i;
    }
    const std::string cls = m ? std::string("mode mode-") + mode_name(*m) : std::string("mode mode-unknown");
    const char* color = m ? mode_color(*m) : robot_color(t.slot);
    out += polyline(seg, v,
                    "class=\"" + cls + "\" stroke=\"" + color +
                        "\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"") +
           "\n";
  }
  out += "</g>\n";
  return out;
}

std::string markers(const std::vector<RobotTrack>& ts, const View& v) {
  std::string out = "<g class=\"markers\">\n";
  for (const RobotTrack& t : ts) {
    for (const Vec2 p : t.said) {
      out += "<circle class=\"said\" data-slot=\"" + std::to_string(t.slot) + "\" cx=\"" + fmt(v.x(p.x)) +
             "\" cy=\"" + fmt(v.y(p.y)) + "\" r=\"2.5\" fill=\"#ffffff\" stroke=\"" + robot_color(t.slot) +
             "\" stroke-width=\"1\"/>\n";
    }
    for (const Vec2 p : t.heard) {
      const double x = v.x(p.x);
      const double y = v.y(p.y);
      out += "<polygon class=\"heard\" data-slot=\"" + std::to_string(t.slot) + "\" points=\"" + fmt(x) +
             "," + fmt(y - 3) + " " + fmt(x + 3) + "," + fmt(y + 2.5) + " " + fmt(x - 3) + "," +
             fmt(y + 2.5) + "\" fill=\"#ffffff\" stroke=\"" + robot_color(t.slot) +
             "\" stroke-width=\"1\"/>\n";
    }
  }
  for (const RobotTrack& t : ts) {
    for (const Vec2 p : t.collisions) {
      out += cross(p, v, "class=\"collision\" data-slot=\"" + std::to_string(t.slot) + "\" stroke=\"#dc2626\"",
                   5.0);
    }
  }
  out += "</g>\n";
  return out;
}

std::string final_poses(const std::vector<RobotTrack>& ts, const View& v) {
  std::string out = "<g class=\"finals\">\n";
  for (const RobotTrack& t : ts) {
    if (!t.last) continue;
    const Vec2 c = t.last->position;
    out += "<g class=\"final\" data-slot=\"" + std::to_string(t.slot) + "\"><circle cx=\"" + fmt(v.x(c.x)) +
           "\" cy=\"" + fmt(v.y(c.y)) + "\" r=\"" + fmt(RobotRadius * v.scale) + "\" fill=\"" +
           robot_color(t.slot) + "\" fill-opacity=\"0.9\" stroke=\"#111827\" stroke-width=\"1\"/>" +
           heading_tick(v, c, t.last->dir_deg, RobotRadius, "#111827", 2) + "<text x=\"" + fmt(v.x(c.x)) +
           "\" y=\"" + fmt(v.y(c.y) + 4) + "\" font-size=\"11\" text-anchor=\"middle\" fill=\"#ffffff\">" +
           std::to_string(t.slot) + "</text></g>\n";
  }
  out += "</g>\n";
  return out;
}

struct Legend {
  std::string svg;
  double height = 0.0;
};

// Three rows under the maze: walls and areas, modes and marks, robots.
Legend legend(const Lab& lab, const std::vector<RobotTrack>& ts, double x0, double y0, bool with_marks) {
  const std::vector<double> heights = wall_heights(lab);
  const double max_h = heights.empty() ? 4.0 : heights.back();
  std::string out = "<g class=\"legend\" font-size=\"12\" fill=\"#111827\">\n";
  double x = x0;
  double y = y0;
  const auto text = [&](const std::string& s) {
    out += "<text x=\"" + fmt(x) + "\" y=\"" + fmt(y + 4) + "\">" + xml_escape(s) + "</text>\n";
    x += 7.0 * static_cast<double>(s.size()) + 16.0;
  };
  for (const double h : heights) {
    out += "<rect class=\"legend-wall\" x=\"" + fmt(x) + "\" y=\"" + fmt(y - 6) +
           "\" width=\"16\" height=\"12\" fill=\"" + wall_fill(h, max_h) +
           "\" stroke=\"#374151\" stroke-width=\"0.5\"/>\n";
    x += 20;
    text("wall height " + short_num(h));
  }
  out += "<circle cx=\"" + fmt(x + 7) + "\" cy=\"" + fmt(y) +
         "\" r=\"7\" fill=\"#bbf7d0\" stroke=\"#15803d\"/>\n";
  x += 20;
  text("target");
  out += "<circle cx=\"" + fmt(x + 7) + "\" cy=\"" + fmt(y) +
         "\" r=\"7\" fill=\"none\" stroke=\"#15803d\" stroke-dasharray=\"3,2\"/>\n";
  x += 20;
  text("whole body inside (R - 0.5)");
  out += "<polygon points=\"" + fmt(x + 7) + "," + fmt(y - 7) + " " + fmt(x + 9) + "," + fmt(y - 2) + " " +
         fmt(x + 14) + "," + fmt(y) + " " + fmt(x + 9) + "," + fmt(y + 2) + " " + fmt(x + 7) + "," +
         fmt(y + 7) + " " + fmt(x + 5) + "," + fmt(y + 2) + " " + fmt(x) + "," + fmt(y) + " " + fmt(x + 5) +
         "," + fmt(y - 2) + "\" fill=\"#facc15\" stroke=\"#854d0e\"/>\n";
  x += 20;
  text(lab.beacons.empty() ? std::string("beacon")
                           : "beacon (height " + short_num(lab.beacons.front().height) + ")");

  x = x0;
  y += LegendRow;
  for (const team::TeamMode m : AllModes) {
    out += "<line class=\"legend-mode\" x1=\"" + fmt(x) + "\" y1=\"" + fmt(y) + "\" x2=\"" + fmt(x + 18) +
           "\" y2=\"" + fmt(y) + "\" stroke=\"" + mode_color(m) + "\" stroke-width=\"3\"/>\n";
    x += 22;
    text(mode_name(m));
  }
  if (with_marks) {
    out += "<circle cx=\"" + fmt(x + 3) + "\" cy=\"" + fmt(y) +
           "\" r=\"2.5\" fill=\"#fff\" stroke=\"#111827\"/>\n";
    x += 10;
    text("said");
    out += "<polygon points=\"" + fmt(x + 3) + "," + fmt(y - 3) + " " + fmt(x + 6) + "," + fmt(y + 2.5) +
           " " + fmt(x) + "," + fmt(y + 2.5) + "\" fill=\"#fff\" stroke=\"#111827\"/>\n";
    x += 10;
    text("heard");
    out += "<g stroke=\"#dc2626\" stroke-width=\"2\"><line x1=\"" + fmt(x) + "\" y1=\"" + fmt(y - 5) +
           "\" x2=\"" + fmt(x + 10) + "\" y2=\"" + fmt(y + 5) + "\"/><line x1=\"" + fmt(x) + "\" y1=\"" +
           fmt(y + 5) + "\" x2=\"" + fmt(x + 10) + "\" y2=\"" + fmt(y - 5) + "\"/></g>\n";
    x += 14;
    text("collision");
  }

  x = x0;
  y += LegendRow;
  for (const RobotTrack& t : ts) {
    out += "<circle cx=\"" + fmt(x + 6) + "\" cy=\"" + fmt(y) + "\" r=\"6\" fill=\"" + robot_color(t.slot) +
           "\" stroke=\"#111827\" stroke-width=\"0.5\"/>\n";
    x += 16;
    text(std::to_string(t.slot) + " " + t.name);
  }
  out += "</g>\n";
  return Legend{out, 3 * LegendRow};
}

View make_view(const Lab& lab, const PictureOptions& o) {
  View v;
  v.scale = o.scale_px;
  v.lab_height = lab.height;
  return v;
}

double picture_width(const Lab& lab, const View& v) {
  return std::max(lab.width * v.scale + 2 * Margin, 760.0);
}

}  // namespace

Status PictureOptions::validate() const {
  if (!(scale_px > 0.0)) return Error{"scale_px", "must be > 0"};
  if (marker_every < 1) return Error{"marker_every", "must be >= 1"};
  if (!(min_step >= 0.0)) return Error{"min_step", "must be >= 0"};
  return ok_status();
}

MatchInfo match_info_from_result(const JsonValue& result) {
  MatchInfo info;
  if (const JsonValue* s = result.find("seed"); s != nullptr && s->as_number()) {
    info.seed = static_cast<std::uint64_t>(*s->as_number());
  }
  if (const JsonValue* team = result.find("team"); team != nullptr) {
    if (const JsonValue* c = team->find("all_in_cycle"); c != nullptr) {
      info.all_in_known = true;
      if (c->as_number()) info.all_in_cycle = static_cast<Tick>(*c->as_number());
    }
  }
  return info;
}

std::string render_svg(const Lab& lab, const Trace& trace, const MatchInfo& info,
                       const PictureOptions& options) {
  const View v = make_view(lab, options);
  const std::vector<RobotTrack> ts = tracks(trace, info, options);
  const double width = picture_width(lab, v);
  const double legend_y = v.oy + lab.height * v.scale + Margin + 8;
  const Legend lg = legend(lab, ts, Margin, legend_y, true);
  const double height = legend_y + lg.height;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(width) + "\" height=\"" + fmt(height) +
         "\" viewBox=\"0 0 " + fmt(width) + " " + fmt(height) + "\" font-family=\"sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out += "<text class=\"title\" x=\"" + fmt(Margin) + "\" y=\"26\" font-size=\"16\" font-weight=\"bold\">" +
         xml_escape(title_text(lab, trace, info)) + "</text>\n";
  out += maze_elements(lab, v);
  out += start_poses(ts, v);
  out += "<g class=\"paths\">\n";
  for (const RobotTrack& t : ts) out += robot_path(t, v);
  out += "</g>\n";
  out += markers(ts, v);
  out += final_poses(ts, v);
  out += lg.svg;
  out += "</svg>\n";
  return out;
}

std::string render_html(const Lab& lab, const Trace& trace, const MatchInfo& info,
                        const PictureOptions& options) {
  const View v = make_view(lab, options);
  const std::vector<RobotTrack> ts = tracks(trace, info, options);
  const double width = picture_width(lab, v);
  const double legend_y = v.oy + lab.height * v.scale + Margin + 8;
  const Legend lg = legend(lab, ts, Margin, legend_y, false);
  const double height = legend_y + lg.height;
  const std::string title = title_text(lab, trace, info);

  // One frame per simulation time (the last trace line of that time), the robots' columns aligned on it.
  std::vector<const TraceFrame*> frames;
  for (const TraceFrame& f : trace.frames) {
    if (!frames.empty() && frames.back()->time == f.time) {
      frames.back() = &f;
    } else {
      frames.push_back(&f);
    }
  }
  std::string data = "{\"scale\":" + json_number(v.scale) + ",\"ox\":" + json_number(v.ox) +
                     ",\"oy\":" + json_number(v.oy) + ",\"h\":" + json_number(lab.height) +
                     ",\"title\":" + json_quote(title);
  data += ",\"times\":[";
  for (std::size_t i = 0; i < frames.size(); ++i)
    data += (i > 0 ? "," : "") + std::to_string(frames[i]->time);
  data += "],\"modes\":[";
  for (std::size_t i = 0; i < AllModes.size(); ++i) {
    data += std::string(i > 0 ? "," : "") + "{\"name\":" + json_quote(mode_name(AllModes[i])) +
            ",\"color\":" + json_quote(mode_color(AllModes[i])) + "}";
  }
  data += "],\"robots\":[";
  for (std::size_t k = 0; k < ts.size(); ++k) {
    const RobotTrack& t = ts[k];
    std::string xs;
    std::string ys;
    std::string ds;
    std::string ms;
    std::optional<team::TeamMode> mode;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (i > 0) {
        xs += ',';
        ys += ',';
        ds += ',';
        ms += ',';
      }
      const auto it = std::find_if(frames[i]->robots.begin(), frames[i]->robots.end(),
                                   [&](const TraceRobot& r) { return r.slot == t.slot; });
      if (it == frames[i]->robots.end()) {
        xs += "null";
        ys += "null";
        ds += "null";
        ms += "-1";
        continue;
      }
      if (it->mode) mode = it->mode;
      xs += fmt(it->position.x);
      ys += fmt(it->position.y);
      ds += std::to_string(std::lround(it->dir_deg));
      ms += std::to_string(mode ? static_cast<int>(*mode) : -1);
    }
    data += std::string(k > 0 ? "," : "") + "{\"slot\":" + std::to_string(t.slot) +
            ",\"name\":" + json_quote(t.name) + ",\"color\":" + json_quote(robot_color(t.slot)) + ",\"x\":[" +
            xs + "],\"y\":[" + ys + "],\"d\":[" + ds + "],\"m\":[" + ms + "]}";
  }
  data += "]}";

  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    xml_escape(title) + "</title>\n";
  out +=
      "<style>\nbody{font-family:sans-serif;margin:12px;background:#fff;color:#111827}\n"
      "#controls{display:flex;gap:10px;align-items:center;margin:6px 0}\n"
      "#slider{width:420px}\n#cycle{font-variant-numeric:tabular-nums;min-width:9em}\n</style>\n</head>\n";
  out += "<body data-robots=\"0\" data-ready=\"0\">\n";
  out +=
      "<div id=\"controls\"><button id=\"play\" type=\"button\">Play</button>\n"
      "<label>speed <select id=\"speed\"><option value=\"10\">10 cycles/s</option>"
      "<option value=\"25\">25 cycles/s</option><option value=\"50\" selected>50 cycles/s</option>"
      "<option value=\"100\">100 cycles/s</option><option value=\"250\">250 cycles/s</option>"
      "<option value=\"500\">500 cycles/s</option></select></label>\n"
      "<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\">\n<span id=\"cycle\">cycle "
      "0</span></div>\n";
  out += "<svg id=\"scene\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(width) + "\" height=\"" +
         fmt(height) + "\" viewBox=\"0 0 " + fmt(width) + " " + fmt(height) +
         "\" font-family=\"sans-serif\">\n";
  out += "<text class=\"title\" x=\"" + fmt(Margin) + "\" y=\"26\" font-size=\"16\" font-weight=\"bold\">" +
         xml_escape(title) + "</text>\n";
  out += maze_elements(lab, v);
  out += start_poses(ts, v);
  out += "<g id=\"trails\"></g>\n<g id=\"robots\"></g>\n";
  out += lg.svg;
  out += "</svg>\n";
  out += "<script>\n\"use strict\";\nconst DATA = " + data + ";\n";
  out += R"JS((function () {
  const NS = "http://www.w3.org/2000/svg";
  const D = DATA;
  const n = D.times.length;
  const px = (x) => D.ox + x * D.scale;
  const py = (y) => D.oy + (D.h - y) * D.scale;
  const trails = document.getElementById("trails");
  const layer = document.getElementById("robots");
  const slider = document.getElementById("slider");
  const label = document.getElementById("cycle");
  const button = document.getElementById("play");
  const speed = document.getElementById("speed");
  const make = (tag, attrs, parent) => {
    const e = document.createElementNS(NS, tag);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    parent.appendChild(e);
    return e;
  };
  const views = D.robots.map((r) => {
    const trail = make("polyline", {fill: "none", stroke: r.color, "stroke-width": 2, "stroke-opacity": 0.6}, trails);
    const g = make("g", {"class": "robot", "data-slot": r.slot}, layer);
    const disc = make("circle", {r: 0.5 * D.scale, stroke: r.color, "stroke-width": 3}, g);
    const tick = make("line", {stroke: "#111827", "stroke-width": 2}, g);
    const text = make("text", {"font-size": 11, "text-anchor": "middle", fill: "#ffffff"}, g);
    text.textContent = String(r.slot);
    return {trail, g, disc, tick, text};
  });
  let index = 0;
  let playing = false;
  let last = null;
  let budget = 0;
  function draw(i) {
    D.robots.forEach((r, k) => {
      const v = views[k];
      if (r.x[i] === null) {
        v.g.setAttribute("visibility", "hidden");
        return;
      }
      v.g.setAttribute("visibility", "visible");
      const x = px(r.x[i]);
      const y = py(r.y[i]);
      const a = (r.d[i] * Math.PI) / 180;
      const mode = r.m[i] >= 0 ? D.modes[r.m[i]] : null;
      v.disc.setAttribute("cx", x);
      v.disc.setAttribute("cy", y);
      v.disc.setAttribute("fill", mode ? mode.color : r.color);
      v.tick.setAttribute("x1", x);
      v.tick.setAttribute("y1", y);
      v.tick.setAttribute("x2", x + Math.cos(a) * 0.5 * D.scale);
      v.tick.setAttribute("y2", y - Math.sin(a) * 0.5 * D.scale);
      v.text.setAttribute("x", x);
      v.text.setAttribute("y", y + 4);
      const pts = [];
      for (let j = 0; j <= i; ++j) {
        if (r.x[j] !== null) pts.push(px(r.x[j]).toFixed(1) + "," + py(r.y[j]).toFixed(1));
      }
      v.trail.setAttribute("points", pts.join(" "));
      v.g.setAttribute("data-mode", mode ? mode.name : "unknown");
    });
    label.textContent = "cycle " + (n > 0 ? D.times[i] : 0) + " / " + (n > 0 ? D.times[n - 1] : 0);
    slider.value = String(i);
    document.body.setAttribute("data-frame", String(i));
  }
  function set_playing(on) {
    playing = on && n > 1;
    button.textContent = playing ? "Pause" : "Play";
    last = null;
    budget = 0;
    if (playing) requestAnimationFrame(frame);
  }
  function frame(ts) {
    if (!playing) return;
    if (last !== null) {
      budget += ((ts - last) / 1000) * Number(speed.value);
      const steps = Math.floor(budget);
      if (steps > 0) {
        budget -= steps;
        index = Math.min(index + steps, n - 1);
        draw(index);
        if (index >= n - 1) {
          set_playing(false);
          return;
        }
      }
    }
    last = ts;
    requestAnimationFrame(frame);
  }
  button.addEventListener("click", () => {
    if (!playing && index >= n - 1) index = 0;
    set_playing(!playing);
  });
  slider.addEventListener("input", () => {
    index = Number(slider.value);
    draw(index);
  });
  document.addEventListener("keydown", (e) => {
    if (e.key === " ") {
      e.preventDefault();
      button.click();
    }
  });
  slider.max = String(Math.max(n - 1, 0));
  // A link may name a time to open at: replay.html#t=900.
  const wanted = /t=(\d+)/.exec(window.location.hash);
  if (wanted) {
    const t = Number(wanted[1]);
    while (index + 1 < n && D.times[index + 1] <= t) ++index;
  }
  if (n > 0) draw(index);
  document.body.setAttribute("data-robots", String(D.robots.length));
  document.body.setAttribute("data-frames", String(n));
  document.body.setAttribute("data-ready", "1");
})();
</script>
</body>
</html>
)JS";
  return out;
}

}  // namespace tbots::render
