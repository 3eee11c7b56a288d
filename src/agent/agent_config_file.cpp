#include "tbots/agent/agent_config_file.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

namespace tbots::agent {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == ',')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != ',') ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

bool to_double(std::string_view s, double& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool to_int(std::string_view s, int& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// A setter reads the words of a value into the config; returns an error text or "".
using Setter = std::function<std::string(AgentConfig&, const std::vector<std::string_view>&)>;

/// `field(config)` is the number that one number sets.
template <class Field>
Setter real_of(Field field) {
  return [field](AgentConfig& c, const std::vector<std::string_view>& w) -> std::string {
    double v = 0.0;
    if (w.size() != 1 || !to_double(w[0], v)) return "expected one number";
    field(c) = v;
    return "";
  };
}

/// `field(config)` is the integer (a count, cycles) that one integer sets.
template <class Field>
Setter integer_of(Field field) {
  return [field](AgentConfig& c, const std::vector<std::string_view>& w) -> std::string {
    int v = 0;
    if (w.size() != 1 || !to_int(w[0], v)) return "expected one integer";
    field(c) = v;
    return "";
  };
}

Setter real(double behaviour::BehaviourConfig::*field) {
  return real_of([field](AgentConfig& c) -> double& { return c.behaviour.*field; });
}

Setter integer(int behaviour::BehaviourConfig::*field) {
  return integer_of([field](AgentConfig& c) -> int& { return c.behaviour.*field; });
}

/// `flag(config)` is the bool that "on" / "off" sets.
template <class Flag>
Setter on_off_of(Flag flag) {
  return [flag](AgentConfig& c, const std::vector<std::string_view>& w) -> std::string {
    if (w.size() != 1 || (w[0] != "on" && w[0] != "off")) return "expected on or off";
    flag(c) = w[0] == "on";
    return "";
  };
}

Setter on_off(bool AgentConfig::*field) {
  return on_off_of([field](AgentConfig& c) -> bool& { return c.*field; });
}

const std::map<std::string, Setter, std::less<>>& setters() {
  using B = behaviour::BehaviourConfig;
  static const std::map<std::string, Setter, std::less<>> table = {
      {"arena_size",
       [](AgentConfig& c, const std::vector<std::string_view>& w) -> std::string {
         if (w.size() != 2 || !to_double(w[0], c.behaviour.arena_size.x) || !to_double(w[1], c.behaviour.arena_size.y)) {
           return "expected two numbers: width height";
         }
         return "";
       }},
      {"team_size",
       [](AgentConfig& c, const std::vector<std::string_view>& w) -> std::string {
         if (w.size() != 1 || !to_int(w[0], c.team_size)) return "expected one integer";
         return "";
       }},
      {"quest_sequence",
       [](AgentConfig& c, const std::vector<std::string_view>& w) -> std::string {
         c.behaviour.quest_sequence.clear();
         for (const auto word : w) {
           int k = 0;
           if (!to_int(word, k)) return "expected key point numbers";
           c.behaviour.quest_sequence.push_back(k);
         }
         return "";
       }},
      {"quest_start_index",
       [](AgentConfig& c, const std::vector<std::string_view>& w) -> std::string {
         if (w.empty() || w.size() > c.behaviour.quest_start_index.size()) return "expected 1 to 9 integers (per slot)";
         for (std::size_t i = 0; i < w.size(); ++i) {
           if (!to_int(w[i], c.behaviour.quest_start_index[i])) return "expected integers";
         }
         return "";
       }},
      {"key_point_reached", real(&B::key_point_reached)},
      {"key_point_covered", real(&B::key_point_covered)},
      {"key_point_timeout", integer(&B::key_point_timeout)},
      {"key_point_jam_cycles", integer(&B::key_point_jam_cycles)},
      {"key_point_follow_limit", integer(&B::key_point_follow_limit)},
      {"key_point_unreachable_cycles", integer(&B::key_point_unreachable_cycles)},
      {"key_point_explore", real(&B::key_point_explore)},
      {"border_hint_run", real(&B::border_hint_run)},
      {"border_hint_single_run", real(&B::border_hint_single_run)},
      {"border_hint_span", real(&B::border_hint_span)},
      {"border_hint_span_reach", real(&B::border_hint_span_reach)},
      {"key_point_explore_late", real(&B::key_point_explore_late)},
      {"key_point_explore_late_after", integer(&B::key_point_explore_late_after)},
      {"start_speed", real(&B::start_speed)},
      {"slow_start_cycles", integer(&B::slow_start_cycles)},
      {"start_stagger_cycles", integer(&B::start_stagger_cycles)},
      {"beacon_goal_distance", real(&B::beacon_goal_distance)},
      {"target_radius", real(&B::target_radius)},
      {"beacon_lost_timeout", integer(&B::beacon_lost_timeout)},
      {"fallback_cooldown", integer(&B::fallback_cooldown)},
      {"approach_margin", real(&B::approach_margin)},
      {"approach_speed", real(&B::approach_speed)},
      {"rim_blocked_cycles", integer(&B::rim_blocked_cycles)},
      {"messenger_wait_cycles", integer(&B::messenger_wait_cycles)},
      {"messenger_max_cycles", integer(&B::messenger_max_cycles)},
      {"ring_radius", real(&B::ring_radius)},
      {"hold_tolerance", real(&B::hold_tolerance)},
      {"access_speed", real(&B::access_speed)},
      {"visit_max_centre_distance", real(&B::visit_max_centre_distance)},
      {"visit_ground_streak", integer(&B::visit_ground_streak)},
      {"space_clear_angle", real(&B::space_clear_angle_rad)},
      {"blocked_distance", real(&B::blocked_distance)},
      {"ground_report_fresh", integer(&B::ground_report_fresh)},
      {"absent_teammate_cycles", integer(&B::absent_teammate_cycles)},
      {"quest_start_by_position",
       on_off_of([](AgentConfig& c) -> bool& { return c.behaviour.quest_start_by_position; })},
      {"quest_start_among_heard",
       on_off_of([](AgentConfig& c) -> bool& { return c.behaviour.quest_start_among_heard; })},
      {"quest_start_part_from_team",
       on_off_of([](AgentConfig& c) -> bool& { return c.behaviour.quest_start_part_from_team; })},
      {"quest_away_from_start",
       on_off_of([](AgentConfig& c) -> bool& { return c.behaviour.quest_away_from_start; })},
      {"planner", on_off(&AgentConfig::use_planner)},
      {"plan_between_cycles", on_off_of([](AgentConfig& c) -> bool& { return c.planner.defer_plans; })},
      {"share_walls", on_off_of([](AgentConfig& c) -> bool& { return c.walls.enabled; })},
      {"share_seen", on_off(&AgentConfig::share_seen)},
      {"share_frame", on_off(&AgentConfig::share_frame)},
      {"plan_turn_cost", real_of([](AgentConfig& c) -> double& { return c.planner.turn_cost; })},
      {"plan_replan_period", integer_of([](AgentConfig& c) -> Tick& { return c.planner.replan_period; })},
      {"plan_wall_continuation_cost",
       real_of([](AgentConfig& c) -> double& { return c.planner.continuation_cost; })},
      {"plan_wall_continuation_length",
       real_of([](AgentConfig& c) -> double& { return c.planner.continuation_length; })},
      {"plan_line_tie_break", real_of([](AgentConfig& c) -> double& { return c.target_line_tie_break; })},
      {"plan_border_stretch", real_of([](AgentConfig& c) -> double& { return c.plan_border.min_stretch; })},
      {"plan_border_margin", real_of([](AgentConfig& c) -> double& { return c.plan_border.margin; })},
      {"plan_border_goal_clearance",
       real_of([](AgentConfig& c) -> double& { return c.plan_border.goal_clearance; })},
      {"path_heading_gain", real_of([](AgentConfig& c) -> double& { return c.path_tracker.heading_gain; })},
      {"path_pursuit_min_distance",
       real_of([](AgentConfig& c) -> double& { return c.path_tracker.pursuit_min_distance; })},
      {"bug_heading_gain", real_of([](AgentConfig& c) -> double& { return c.bug.heading_gain; })},
      {"bug_goal_slow_distance", real_of([](AgentConfig& c) -> double& { return c.bug.goal_slow_distance; })},
      {"bug_wall_side_slow", real_of([](AgentConfig& c) -> double& { return c.bug.wall_side_slow_value; })},
      {"track_heading_deadband",
       [](AgentConfig& c, const std::vector<std::string_view>& w) -> std::string {
         double v = 0.0;
         if (w.size() != 1 || !to_double(w[0], v)) return "expected one number (radians)";
         c.tracker.heading_deadband_rad = v;
         c.path_tracker.heading_deadband_rad = v;
         return "";
       }},
      {"bug_hold_cycles", integer_of([](AgentConfig& c) -> Tick& { return c.bug_hold_cycles; })},
      {"map_reset_cycles", integer_of([](AgentConfig& c) -> Tick& { return c.map_reset_cycles; })},
      {"wall_persistence_cycles", integer_of([](AgentConfig& c) -> Tick& { return c.grid.persistence_span; })},
      {"teammate_free_radius", real_of([](AgentConfig& c) -> double& { return c.grid.teammate_free_radius; })},
      {"teammate_obstacle_cycles",
       integer_of([](AgentConfig& c) -> Tick& { return c.memory.teammate_max_age; })},
      {"stuck_cycles", integer_of([](AgentConfig& c) -> Tick& { return c.stuck.cycles; })},
      {"stuck_keep_right", real_of([](AgentConfig& c) -> double& { return c.stuck.keep_right; })},
      {"ir_side_angle", real_of([](AgentConfig& c) -> double& { return c.ir_side_angle_deg; })},
      {"grid_carve_half_angle",
       [](AgentConfig& c, const std::vector<std::string_view>& w) -> std::string {
         double v = 0.0;
         if (w.size() != 1 || !to_double(w[0], v)) return "expected one number (degrees)";
         c.grid.carve_half_angle_rad = deg_to_rad(v);
         return "";
       }},
  };
  return table;
}

}  // namespace

Result<AgentConfig> parse_agent_config(std::string_view text, std::string_view file_name, const AgentConfig& base) {
  AgentConfig config = base;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    const std::string where = std::string(file_name) + ":" + std::to_string(line_number);
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (line.rfind("key_point.", 0) == 0) {
      const auto eq = line.find('=');
      int k = 0;
      if (eq == std::string_view::npos || !to_int(trim(line.substr(10, eq - 10)), k) || k < 1 || k > 6) {
        return Error{where, "key_point.N = fx fy with N in 1..6"};
      }
      const auto w = words(trim(line.substr(eq + 1)));
      Vec2& p = config.behaviour.key_points[static_cast<std::size_t>(k - 1)];
      if (w.size() != 2 || !to_double(w[0], p.x) || !to_double(w[1], p.y)) {
        return Error{where + ": key_point." + std::to_string(k), "expected two fractions of the arena"};
      }
    } else {
      const auto eq = line.find('=');
      if (eq == std::string_view::npos) return Error{where, "expected 'key = value'"};
      const std::string_view key = trim(line.substr(0, eq));
      const auto it = setters().find(key);
      if (it == setters().end()) return Error{where + ": " + std::string(key), "unknown key"};
      const std::string why = it->second(config, words(trim(line.substr(eq + 1))));
      if (!why.empty()) return Error{where + ": " + std::string(key), why};
    }
    if (end == text.size()) break;
  }
  if (const Status s = config.validate(); !s.ok()) return Error{std::string(file_name) + ": " + s.error().where, s.error().what};
  return config;
}

Result<AgentConfig> load_agent_config(const std::string& path, const AgentConfig& base) {
  std::error_code ec;
  // An ifstream opens a folder without complaint and then reads nothing: that must not pass as an empty file.
  if (std::filesystem::is_directory(path, ec)) return Error{"", "cannot read " + path + ": a folder, not a file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"", "cannot open " + path};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_agent_config(text.str(), path, base);
}

}  // namespace tbots::agent
