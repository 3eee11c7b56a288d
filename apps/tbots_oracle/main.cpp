// tbots-oracle LAB GRID [--robots N] [--path]: the oracle lower bound of a maze: for each robot the shortest
// collision-free path (full knowledge of the walls) from its start pose until its whole body is inside
// target 0, at full speed, plus the initial turn; the team bound is the slowest robot's.
// Exit codes: 0 printed (even if a robot cannot reach the target), 2 bad options or files.
#include <charconv>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "tbots/core/angles.hpp"
#include "tbots/oracle/oracle.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace {

const char* const Usage =
    "usage: tbots-oracle LAB GRID [--robots N] [--path]\n"
    "  --robots N  the first N grid positions (default: all of them)\n"
    "  --path      also print each robot's path (lab coordinates)\n";

int run(const std::vector<std::string_view>& args) {
  using namespace tbots;
  std::vector<std::string> files;
  int robots = 0;
  bool show_path = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << Usage;
      return 0;
    }
    if (a == "--robots") {
      if (i + 1 >= args.size()) {
        std::cerr << "tbots-oracle: --robots: missing value\n" << Usage;
        return 2;
      }
      const std::string_view v = args[++i];
      const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), robots);
      if (ec != std::errc{} || ptr != v.data() + v.size() || robots < 1) {
        std::cerr << "tbots-oracle: --robots: bad value '" << v << "'\n";
        return 2;
      }
    } else if (a == "--path") {
      show_path = true;
    } else if (a.starts_with("-")) {
      std::cerr << "tbots-oracle: " << a << ": unknown option\n" << Usage;
      return 2;
    } else {
      files.emplace_back(a);
    }
  }
  if (files.size() != 2) {
    std::cerr << "tbots-oracle: expected LAB and GRID files\n" << Usage;
    return 2;
  }
  const auto lab = protocol::load_lab(files[0]);
  if (!lab.ok()) {
    std::cerr << "tbots-oracle: " << lab.error().message() << "\n";
    return 2;
  }
  const auto grid = protocol::load_grid(files[1]);
  if (!grid.ok()) {
    std::cerr << "tbots-oracle: " << grid.error().message() << "\n";
    return 2;
  }
  if (lab->targets.empty()) {
    std::cerr << "tbots-oracle: " << files[0] << ": the lab has no target\n";
    return 2;
  }
  if (robots > static_cast<int>(grid->positions.size())) {
    std::cerr << "tbots-oracle: --robots " << robots << ": the grid has " << grid->positions.size()
              << " positions\n";
    return 2;
  }
  const oracle::TeamBound bound = oracle::team_lower_bound(*lab, *grid, robots);
  std::cout << "maze " << lab->name << " (" << files[0] << "), target 0 at (" << lab->targets[0].position.x
            << ", " << lab->targets[0].position.y << ") radius " << lab->targets[0].radius << "\n";
  std::cout << "robot  start              cycles  path_length  initial_turn_deg\n";
  for (std::size_t k = 0; k < bound.robots.size(); ++k) {
    const oracle::RobotBound& r = bound.robots[k];
    const GridPosition& g = grid->positions[k];
    char line[160];
    if (r.reachable) {
      std::snprintf(line, sizeof line, "%5zu  (%5.2f, %5.2f) %4.0f  %6lld  %11.3f  %16.1f", k + 1,
                    g.position.x, g.position.y, g.dir_deg, static_cast<long long>(r.cycles), r.path_length,
                    rad_to_deg(r.initial_turn_rad));
    } else {
      std::snprintf(line, sizeof line, "%5zu  (%5.2f, %5.2f) %4.0f  unreachable", k + 1, g.position.x,
                    g.position.y, g.dir_deg);
    }
    std::cout << line << "\n";
    if (show_path && r.reachable) {
      std::cout << "       path:";
      for (const Vec2& p : r.path) {
        char pt[48];
        std::snprintf(pt, sizeof pt, " (%.2f, %.2f)", p.x, p.y);
        std::cout << pt;
      }
      std::cout << "\n";
    }
  }
  if (bound.team_cycles) {
    std::size_t slowest = 0;
    for (std::size_t k = 0; k < bound.robots.size(); ++k) {
      if (bound.robots[k].cycles > bound.robots[slowest].cycles) slowest = k;
    }
    char line[120];
    std::snprintf(line, sizeof line, "team   %lld cycles (robot %zu, path length %.3f)",
                  static_cast<long long>(*bound.team_cycles), slowest + 1, bound.robots[slowest].path_length);
    std::cout << line << "\n";
  } else {
    std::cout << "team   unreachable (a robot cannot reach the target)\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string_view>(argv + 1, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "tbots-oracle: " << e.what() << "\n";
    return 2;
  }
}
