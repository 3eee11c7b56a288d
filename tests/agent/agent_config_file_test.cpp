#include "tbots/agent/agent_config_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <fstream>
#include <sstream>

namespace tbots::agent {
namespace {

TEST(AgentConfigFile, ShippedFileIsTheDefaults) {
  const auto loaded = load_agent_config(std::string(TBOTS_CONFIG_DIR) + "/tbot.conf", AgentConfig{});
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  const behaviour::BehaviourConfig defaults;
  EXPECT_EQ(loaded->behaviour.quest_sequence, defaults.quest_sequence);
  EXPECT_EQ(loaded->behaviour.quest_start_index, defaults.quest_start_index);
  for (std::size_t k = 0; k < defaults.key_points.size(); ++k) {
    EXPECT_EQ(loaded->behaviour.key_points[k].x, defaults.key_points[k].x) << "key point " << k + 1;
    EXPECT_EQ(loaded->behaviour.key_points[k].y, defaults.key_points[k].y) << "key point " << k + 1;
  }
  EXPECT_DOUBLE_EQ(loaded->behaviour.start_speed, defaults.start_speed);
  EXPECT_DOUBLE_EQ(loaded->behaviour.ring_radius, defaults.ring_radius);
  EXPECT_DOUBLE_EQ(loaded->behaviour.key_point_explore, defaults.key_point_explore);
  EXPECT_DOUBLE_EQ(loaded->behaviour.key_point_covered, defaults.key_point_covered);
  EXPECT_EQ(loaded->behaviour.key_point_unreachable_cycles, defaults.key_point_unreachable_cycles);
  EXPECT_DOUBLE_EQ(loaded->behaviour.key_point_explore_late, defaults.key_point_explore_late);
  EXPECT_EQ(loaded->behaviour.key_point_explore_late_after, defaults.key_point_explore_late_after);
  EXPECT_EQ(loaded->behaviour.rim_blocked_cycles, defaults.rim_blocked_cycles);
  EXPECT_EQ(loaded->behaviour.messenger_wait_cycles, defaults.messenger_wait_cycles);
  EXPECT_EQ(loaded->behaviour.messenger_max_cycles, defaults.messenger_max_cycles);
  EXPECT_EQ(loaded->use_planner, AgentConfig{}.use_planner);
  EXPECT_EQ(loaded->planner.defer_plans, AgentConfig{}.planner.defer_plans);
  EXPECT_DOUBLE_EQ(loaded->planner.turn_cost, AgentConfig{}.planner.turn_cost);
  EXPECT_EQ(loaded->planner.replan_period, AgentConfig{}.planner.replan_period);
  EXPECT_DOUBLE_EQ(loaded->planner.continuation_cost, AgentConfig{}.planner.continuation_cost);
  EXPECT_DOUBLE_EQ(loaded->planner.continuation_length, AgentConfig{}.planner.continuation_length);
  EXPECT_EQ(loaded->stuck.cycles, AgentConfig{}.stuck.cycles);
  EXPECT_DOUBLE_EQ(loaded->path_tracker.heading_gain, AgentConfig{}.path_tracker.heading_gain);
  EXPECT_DOUBLE_EQ(loaded->bug.heading_gain, AgentConfig{}.bug.heading_gain);
  EXPECT_DOUBLE_EQ(loaded->bug.goal_slow_distance, AgentConfig{}.bug.goal_slow_distance);
  EXPECT_EQ(loaded->bug_hold_cycles, AgentConfig{}.bug_hold_cycles);
  EXPECT_EQ(loaded->map_reset_cycles, AgentConfig{}.map_reset_cycles);
  EXPECT_EQ(loaded->memory.teammate_max_age, AgentConfig{}.memory.teammate_max_age);
  EXPECT_EQ(loaded->grid.persistence_span, AgentConfig{}.grid.persistence_span);
  EXPECT_DOUBLE_EQ(loaded->stuck.keep_right, AgentConfig{}.stuck.keep_right);
  EXPECT_EQ(loaded->behaviour.slow_start_cycles, defaults.slow_start_cycles);
  EXPECT_EQ(loaded->behaviour.start_stagger_cycles, defaults.start_stagger_cycles);
  EXPECT_DOUBLE_EQ(loaded->target_line_tie_break, AgentConfig{}.target_line_tie_break);
  EXPECT_DOUBLE_EQ(loaded->plan_border.min_stretch, AgentConfig{}.plan_border.min_stretch);
  EXPECT_DOUBLE_EQ(loaded->plan_border.margin, AgentConfig{}.plan_border.margin);
  EXPECT_DOUBLE_EQ(loaded->plan_border.goal_clearance, AgentConfig{}.plan_border.goal_clearance);
}

TEST(AgentConfigFile, OverridesAndComments) {
  const auto c = parse_agent_config("# comment\nstart_speed = 0.05  # slower\nquest_sequence = 1 2 3\n"
                                    "key_point.4 = 0.1 0.2\nkey_point_unreachable_cycles = 0\n"
                                    "key_point_covered = 0\n",
                                    "x.conf", AgentConfig{});
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_DOUBLE_EQ(c->behaviour.start_speed, 0.05);
  EXPECT_EQ(c->behaviour.quest_sequence, (std::vector<int>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(c->behaviour.key_points[3].y, 0.2);
  EXPECT_EQ(c->behaviour.key_point_unreachable_cycles, 0);
  EXPECT_DOUBLE_EQ(c->behaviour.key_point_covered, 0.0);
  EXPECT_FALSE(parse_agent_config("key_point_covered = -1\n", "x.conf", AgentConfig{}).ok());
}

TEST(AgentConfigFile, PlannerOnOff) {
  EXPECT_TRUE(AgentConfig{}.use_planner) << "the planner is the default (README, the team)";
  const auto off = parse_agent_config("planner = off\n", "p.conf", AgentConfig{});
  ASSERT_TRUE(off.ok()) << off.error().message();
  EXPECT_FALSE(off->use_planner);
  const auto on = parse_agent_config("planner = on\n", "p.conf", *off);
  ASSERT_TRUE(on.ok()) << on.error().message();
  EXPECT_TRUE(on->use_planner);
  const auto bad = parse_agent_config("\nplanner = yes\n", "p.conf", AgentConfig{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "p.conf:2: planner");
  EXPECT_EQ(bad.error().what, "expected on or off");
}

TEST(AgentConfigFile, PlansBetweenCyclesOnOff) {
  EXPECT_TRUE(AgentConfig{}.planner.defer_plans) << "plans between cycles are the default (README, the team)";
  const auto off = parse_agent_config("plan_between_cycles = off\n", "p.conf", AgentConfig{});
  ASSERT_TRUE(off.ok()) << off.error().message();
  EXPECT_FALSE(off->planner.defer_plans);
  const auto on = parse_agent_config("plan_between_cycles = on\n", "p.conf", *off);
  ASSERT_TRUE(on.ok()) << on.error().message();
  EXPECT_TRUE(on->planner.defer_plans);
  const auto bad = parse_agent_config("plan_between_cycles = 1\n", "p.conf", AgentConfig{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "p.conf:1: plan_between_cycles");
  EXPECT_EQ(bad.error().what, "expected on or off");
}

TEST(AgentConfigFile, ShareWallsOnOff) {
  EXPECT_TRUE(AgentConfig{}.walls.enabled) << "walls are shared by default (README, the team)";
  const auto off = parse_agent_config("share_walls = off\n", "p.conf", AgentConfig{});
  ASSERT_TRUE(off.ok()) << off.error().message();
  EXPECT_FALSE(off->walls.enabled);
  const auto bad = parse_agent_config("share_walls = maybe\n", "p.conf", AgentConfig{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "p.conf:1: share_walls");
}

TEST(AgentConfigFile, ShareSeenOnOff) {
  EXPECT_TRUE(AgentConfig{}.share_seen) << "seen boxes are shared by default (README, the team)";
  const auto off = parse_agent_config("share_seen = off\n", "p.conf", AgentConfig{});
  ASSERT_TRUE(off.ok()) << off.error().message();
  EXPECT_FALSE(off->share_seen);
  const auto bad = parse_agent_config("share_seen = 2\n", "p.conf", AgentConfig{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "p.conf:1: share_seen");
}

TEST(AgentConfigFile, ShareFrameOnOff) {
  EXPECT_TRUE(AgentConfig{}.share_frame) << "frame offsets are shared by default (README, session 34)";
  const auto off = parse_agent_config("share_frame = off\n", "p.conf", AgentConfig{});
  ASSERT_TRUE(off.ok()) << off.error().message();
  EXPECT_FALSE(off->share_frame);
  const auto bad = parse_agent_config("share_frame = x\n", "p.conf", AgentConfig{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "p.conf:1: share_frame");
}

TEST(AgentConfigFile, WallContinuationCostAndLength) {
  const auto c = parse_agent_config("plan_wall_continuation_cost = 0\nplan_wall_continuation_length = 2.5\n",
                                    "p.conf", AgentConfig{});
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_DOUBLE_EQ(c->planner.continuation_cost, 0.0);
  EXPECT_DOUBLE_EQ(c->planner.continuation_length, 2.5);
  const auto bad = parse_agent_config("plan_wall_continuation_length = 0\n", "p.conf", AgentConfig{});
  ASSERT_FALSE(bad.ok()) << "a continuation of no length is refused";
  const auto negative = parse_agent_config("plan_wall_continuation_cost = -1\n", "p.conf", AgentConfig{});
  ASSERT_FALSE(negative.ok());
}

TEST(AgentConfigFile, StuckCycles) {
  EXPECT_EQ(AgentConfig{}.stuck.cycles, 150);
  const auto off = parse_agent_config("stuck_cycles = 0\n", "p.conf", AgentConfig{});
  ASSERT_TRUE(off.ok()) << off.error().message();
  EXPECT_EQ(off->stuck.cycles, 0);
  const auto negative = parse_agent_config("stuck_cycles = -5\n", "p.conf", AgentConfig{});
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error().message().find("stuck_cycles"), std::string::npos) << negative.error().message();
  EXPECT_FALSE(parse_agent_config("stuck_cycles = soon\n", "p.conf", AgentConfig{}).ok());
}

TEST(AgentConfigFile, IrMountingKeys) {
  const auto c =
      parse_agent_config("ir_side_angle = 60\ngrid_carve_half_angle = 25\n", "s.conf", AgentConfig{});
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_DOUBLE_EQ(c->ir_side_angle_deg, 60.0);
  EXPECT_DOUBLE_EQ(c->grid.carve_half_angle_rad, deg_to_rad(25.0));
  EXPECT_DOUBLE_EQ(AgentConfig{}.ir_side_angle_deg, 45.0);  // session 27 (the official mounting: 60)
  EXPECT_DOUBLE_EQ(AgentConfig{}.grid.carve_half_angle_rad, deg_to_rad(28.0));
  EXPECT_FALSE(parse_agent_config("grid_carve_half_angle = wide\n", "s.conf", AgentConfig{}).ok());
}

TEST(AgentConfigFile, PlanLineTieBreakKey) {
  const auto c = parse_agent_config("plan_line_tie_break = 0.2\n", "t.conf", AgentConfig{});
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_DOUBLE_EQ(c->target_line_tie_break, 0.2);
  EXPECT_DOUBLE_EQ(c->planner.line_tie_break, 0.0);  // QUEST's stays off
  const auto bad = parse_agent_config("plan_line_tie_break = -0.2\n", "t.conf", AgentConfig{});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("plan_line_tie_break"), std::string::npos) << bad.error().message();
}

TEST(AgentConfigFile, PlanBorderKeys) {
  const auto c = parse_agent_config(
      "plan_border_stretch = 0\nplan_border_margin = 0.25\n"
      "plan_border_goal_clearance = 2\n",
      "b.conf", AgentConfig{});
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_DOUBLE_EQ(c->plan_border.min_stretch, 0.0);
  EXPECT_DOUBLE_EQ(c->plan_border.margin, 0.25);
  EXPECT_DOUBLE_EQ(c->plan_border.goal_clearance, 2.0);
  for (const char* bad :
       {"plan_border_stretch = -1\n", "plan_border_margin = -0.1\n", "plan_border_goal_clearance = -1\n"}) {
    const auto refused = parse_agent_config(bad, "b.conf", AgentConfig{});
    ASSERT_FALSE(refused.ok()) << bad;
    const std::string key(bad, std::string_view(bad).find(' '));
    EXPECT_NE(refused.error().message().find(key), std::string::npos) << refused.error().message();
  }
}

TEST(AgentConfigFile, MotionKeys) {
  const auto c = parse_agent_config(
      "path_heading_gain = 0.7\nbug_heading_gain = 0.6\nbug_hold_cycles = 12\n"
      "teammate_obstacle_cycles = 30\nmap_reset_cycles = 0\nbug_goal_slow_distance = 0.8\n"
      "wall_persistence_cycles = 25\nstuck_keep_right = 0.5\nbug_wall_side_slow = 7.5\n"
      "track_heading_deadband = 0.02\n",
      "m.conf", AgentConfig{});
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_DOUBLE_EQ(c->path_tracker.heading_gain, 0.7);
  EXPECT_DOUBLE_EQ(c->bug.heading_gain, 0.6);
  EXPECT_DOUBLE_EQ(c->bug.goal_slow_distance, 0.8);
  EXPECT_DOUBLE_EQ(AgentConfig{}.bug.goal_slow_distance, 0.3);  // the team's bug, not the paper's 1.5
  EXPECT_DOUBLE_EQ(c->bug.wall_side_slow_value, 7.5);
  EXPECT_DOUBLE_EQ(AgentConfig{}.bug.wall_side_slow_value, 6.0);  // the team's bug; teammates still at 4
  EXPECT_DOUBLE_EQ(AgentConfig{}.bug.side_slow_value, 4.0);
  EXPECT_DOUBLE_EQ(c->tracker.heading_deadband_rad, 0.02);  // one key, both trackers
  EXPECT_DOUBLE_EQ(c->path_tracker.heading_deadband_rad, 0.02);
  EXPECT_DOUBLE_EQ(AgentConfig{}.path_tracker.heading_deadband_rad, 0.0);  // tried, not adopted (README)
  EXPECT_EQ(c->bug_hold_cycles, 12);
  EXPECT_EQ(c->memory.teammate_max_age, 30);
  EXPECT_EQ(c->map_reset_cycles, 0);
  EXPECT_EQ(c->grid.persistence_span, 25);
  EXPECT_DOUBLE_EQ(c->stuck.keep_right, 0.5);
  EXPECT_EQ(AgentConfig{}.grid.persistence_span, 6);           // the team's grid, not the grid's own 30
  EXPECT_EQ(c->memory.max_age, AgentConfig{}.memory.max_age);  // walls keep theirs
  for (const char* bad :
       {"path_heading_gain = 0\n", "bug_heading_gain = -1\n", "bug_hold_cycles = -1\n",
        "teammate_obstacle_cycles = -2\n", "map_reset_cycles = -1\n", "bug_hold_cycles = 1.5\n",
        "bug_goal_slow_distance = 0\n", "wall_persistence_cycles = 0\n", "stuck_keep_right = -1\n",
        "bug_wall_side_slow = 0\n", "track_heading_deadband = -0.1\n", "track_heading_deadband = 0.6\n"}) {
    const auto r = parse_agent_config(bad, "m.conf", AgentConfig{});
    EXPECT_FALSE(r.ok()) << bad;
  }
}

TEST(AgentConfigFile, ErrorsNameFileLineAndKey) {
  const auto unknown = parse_agent_config("\n\nwarp_speed = 9\n", "a.conf", AgentConfig{});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().where, "a.conf:3: warp_speed");
  const auto bad = parse_agent_config("start_speed = fast\n", "b.conf", AgentConfig{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where, "b.conf:1: start_speed");
  const auto range = parse_agent_config("quest_sequence = 1 7\n", "c.conf", AgentConfig{});
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().message().find("not in 1..6"), std::string::npos);
  EXPECT_FALSE(parse_agent_config("no equals sign\n", "d.conf", AgentConfig{}).ok());
  EXPECT_FALSE(load_agent_config("/nonexistent/tbot.conf", AgentConfig{}).ok());
}

TEST(AgentConfigFile, AFolderIsNotAnEmptyFile) {
  // An ifstream opens a folder and reads nothing: that used to load as an empty file, i.e. the defaults.
  const std::string folder = std::filesystem::temp_directory_path().string();
  const auto loaded = load_agent_config(folder, AgentConfig{});
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().message(), "cannot read " + folder + ": a folder, not a file");
}

}  // namespace
}  // namespace tbots::agent
