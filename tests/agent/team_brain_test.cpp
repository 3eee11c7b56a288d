// TeamBrain against scripted Measures: what it asks for, says and does.
#include "tbots/agent/team_brain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "tbots/team/team_message.hpp"

namespace tbots::agent {
namespace {

protocol::Measures measures(Tick time, Vec2 gps, bool running) {
  protocol::Measures m;
  m.time = time;
  m.gps = protocol::Gps{gps.x, gps.y, std::nullopt};
  m.collision = false;
  m.buttons.start = running;
  m.buttons.stop = !running;
  return m;
}

TEST(TeamBrain, BeforeTheStartItStandsAsksForTheCompassAndSays) {
  AgentConfig config;
  config.own_slot = 2;
  TeamBrain brain(config);
  brain.start(SimParameters{});
  const protocol::Actions a = brain.step(measures(0, {850, 400}, false));
  EXPECT_EQ(a.left_motor, 0.0);
  EXPECT_EQ(a.right_motor, 0.0);
  EXPECT_NE(std::find(a.sensor_requests.begin(), a.sensor_requests.end(), "Compass"), a.sensor_requests.end());
  EXPECT_LE(a.sensor_requests.size(), 4U);
  ASSERT_TRUE(a.say.has_value());
  const auto said = team::decode(*a.say);
  ASSERT_TRUE(said.ok()) << said.error().message();
  EXPECT_EQ(said->sender_slot, 2);
}

TEST(TeamBrain, TheIrMountingItRegistersIsTheOneItsMapsReadFrom) {
  EXPECT_EQ(TeamBrain(AgentConfig{}).ir_mounting_deg(), (IrMountingDeg{0.0, 45.0, -45.0, 180.0}));
  AgentConfig config;
  config.ir_side_angle_deg = 60.0;
  const TeamBrain brain(config);
  EXPECT_EQ(brain.ir_mounting_deg(), OfficialIrMountingDeg);
  for (const auto& angles :
       {brain.grid().config().ir_angles_rad, brain.obstacle_memory().config().ir_angles_rad}) {
    EXPECT_DOUBLE_EQ(angles[0], 0.0);
    EXPECT_DOUBLE_EQ(angles[1], deg_to_rad(60.0));
    EXPECT_DOUBLE_EQ(angles[2], -deg_to_rad(60.0));
    EXPECT_DOUBLE_EQ(angles[3], Pi);
  }
  config.ir_side_angle_deg = 180.0;
  EXPECT_FALSE(config.validate().ok());
}

TEST(TeamBrain, NeverRequestsMoreThanTheBudget) {
  TeamBrain brain(AgentConfig{});
  SimParameters p;
  p.n_requests_per_cycle = 2;
  brain.start(p);
  for (Tick t = 0; t < 50; ++t) {
    auto m = measures(t, {850 + 0.01 * t, 400}, t > 2);
    m.compass_deg = 0.0;
    const auto a = brain.step(m);
    EXPECT_LE(a.sensor_requests.size(), 2U) << "t=" << t;
  }
}

TEST(TeamBrain, ReturningLedFinishesWithEndLed) {
  TeamBrain brain(AgentConfig{});
  brain.start(SimParameters{});
  auto m = measures(100, {850, 400}, true);
  m.leds.returning = true;
  const auto a = brain.step(m);
  EXPECT_EQ(brain.mode(), behaviour::Mode::Done);
  EXPECT_EQ(a.end_led, std::optional<bool>(true));
  EXPECT_EQ(a.left_motor, 0.0);
}

TEST(TeamBrain, ATeammatesGroundReportSendsItToGroundFound) {
  AgentConfig c1;
  c1.own_slot = 1;
  TeamBrain brain(c1);
  brain.start(SimParameters{});
  team::TeamMessage mate;
  mate.sender_slot = 3;
  mate.sequence = 9;
  mate.position = {860, 405};
  mate.on_ground = true;
  mate.ground = team::GroundFix{{860, 405}, 0, 3, 10};
  mate.knows_ground_mask = 1U << 2U;
  auto m = measures(10, {850, 400}, true);
  m.compass_deg = 0.0;
  m.messages.push_back({3, team::encode(mate)});
  (void)brain.step(m);
  EXPECT_EQ(brain.mode(), behaviour::Mode::GroundFound);
  ASSERT_FALSE(brain.machine().transitions().empty());
  EXPECT_FALSE(brain.take_notes().empty());
}

// Teammates in range Say the frame offsets their own border hints give (share_frame).
protocol::Measures with_frame_offsets(Tick t, const std::vector<std::pair<int, double>>& x_offsets) {
  auto m = measures(t, {850, 400}, true);
  m.compass_deg = 0.0;
  for (const auto& [slot, offset] : x_offsets) {
    team::TeamMessage mate;
    mate.sender_slot = slot;
    mate.sequence = static_cast<int>(t - 1);
    mate.position = {845.0, 401.0};
    mate.frame_offset[0] = offset;
    m.messages.push_back({slot, team::encode(mate)});
  }
  return m;
}

TEST(TeamBrain, ItTakesTheFrameOffsetMostTeammatesSayWhereItHasNoneOfItsOwn) {
  AgentConfig config;
  config.own_slot = 1;
  TeamBrain brain(config);
  brain.start(SimParameters{});
  // x offset feasible for it: about [822.5, 844.5] (its body and the teammates' at 845).
  const auto a = brain.step(with_frame_offsets(10, {{2, 840.0}, {3, 830.0}, {4, 840.4}}));
  ASSERT_TRUE(brain.arena().hinted(0));
  EXPECT_NEAR(brain.arena().offset_estimate().x, 840.0, 0.1);  // two of three agree on 840
  EXPECT_FALSE(brain.arena().hinted(1));
  // It passes on only what its own hints give: none.
  ASSERT_TRUE(a.say.has_value());
  const auto said = team::decode(*a.say);
  ASSERT_TRUE(said.ok()) << said.error().message();
  EXPECT_FALSE(said->frame_offset[0].has_value());
  // Teammates no longer heard: the estimate is its own again.
  for (Tick t = 11; t < 16; ++t) (void)brain.step(with_frame_offsets(t, {}));
  EXPECT_FALSE(brain.arena().hinted(0));
}

TEST(TeamBrain, WithShareFrameOffItKeepsToItsOwnFrame) {
  AgentConfig config;
  config.own_slot = 1;
  config.share_frame = false;
  TeamBrain brain(config);
  brain.start(SimParameters{});
  (void)brain.step(with_frame_offsets(10, {{2, 840.0}, {3, 840.0}}));
  EXPECT_FALSE(brain.arena().hinted(0));
}

// Cycles t .. end - 1 of a running robot standing at (850, 400), heading 0, with its plans made between them.
void run_standing(TeamBrain& brain, Tick& t, Tick end) {
  for (; t < end; ++t) {
    auto m = measures(t, {850, 400}, true);
    m.compass_deg = 0.0;
    (void)brain.step(m);
    brain.between_cycles();
  }
}

TEST(TeamBrain, PlansKeepToTheStraightLineOnlyOnTheWayToTheTarget) {
  AgentConfig config;
  config.own_slot = 1;
  config.target_line_tie_break = 0.07;
  TeamBrain brain(config);
  brain.start(SimParameters{});
  Tick t = 0;
  const auto run_until = [&](Tick end) { run_standing(brain, t, end); };
  run_until(5);
  ASSERT_EQ(brain.mode(), behaviour::Mode::Quest);
  EXPECT_DOUBLE_EQ(brain.planner().line_tie_break(), config.planner.line_tie_break);  // 0: QUEST as before
  brain.give_target({860, 405}, t);
  run_until(8);
  ASSERT_NE(brain.mode(), behaviour::Mode::Quest);
  EXPECT_DOUBLE_EQ(brain.planner().line_tie_break(), 0.07);
  // The shipped weight, and a negative one refused.
  EXPECT_DOUBLE_EQ(AgentConfig{}.target_line_tie_break, 0.05);
  config.target_line_tie_break = -0.1;
  EXPECT_FALSE(config.validate().ok());
}

// A robot that knows the target but reads walls close on every side: its map has no way out, so after
// map_reset_cycles of "unreachable" plans it forgets the map (and again if the walls stay).
int map_resets_when_boxed_in(Tick map_reset_cycles, Tick cycles) {
  AgentConfig config;
  config.own_slot = 1;
  config.map_reset_cycles = map_reset_cycles;
  TeamBrain brain(config);
  brain.start(SimParameters{});
  team::TeamMessage mate;
  mate.sender_slot = 3;
  mate.position = {870, 405};
  mate.on_ground = true;
  mate.ground = team::GroundFix{{870, 405}, 0, 3, 10};
  mate.knows_ground_mask = 1U << 2U;
  for (Tick t = 0; t < cycles; ++t) {
    auto m = measures(t, {850, 400}, true);
    m.compass_deg = 0.0;
    m.ir = {4.0, 4.0, 4.0, 4.0};  // d = 0.25 all round
    mate.sequence = static_cast<int>(t % 100);
    m.messages.push_back({3, team::encode(mate)});
    (void)brain.step(m);
    brain.between_cycles();
  }
  EXPECT_EQ(brain.mode(), behaviour::Mode::GroundFound);
  // Boxed in indeed: with the map kept, the plan is unreachable (a fresh map has no walls for a while).
  if (brain.map_resets() == 0) {
    EXPECT_EQ(brain.planner().last_plan().status, navigation::PlanStatus::Unreachable);
  }
  return brain.map_resets();
}

// tbots-trial --know-map: the true walls handed over once the map is placed, kept as walls.
TEST(TeamBrain, GivenWallsAreOnItsMapOnceItHasOne) {
  AgentConfig config;
  config.own_slot = 1;
  TeamBrain brain(config);
  brain.start(SimParameters{});
  const auto east_of_855 = [](Vec2 gps) { return gps.x > 855.0; };
  EXPECT_FALSE(brain.give_walls(east_of_855));  // no map yet: nothing to put them on
  Tick t = 0;
  const auto run_until = [&](Tick end) { run_standing(brain, t, end); };
  run_until(10);
  ASSERT_TRUE(brain.grid().initialised());
  EXPECT_EQ(brain.grid().occupied_count(), 0);
  ASSERT_TRUE(brain.give_walls(east_of_855));
  const navigation::OccupancyGrid& grid = brain.grid();
  EXPECT_EQ(grid.state_at({856.0, 400.0}), navigation::CellState::Occupied);
  EXPECT_EQ(grid.state_at({870.0, 390.0}), navigation::CellState::Occupied);
  EXPECT_NE(grid.state_at({854.0, 400.0}), navigation::CellState::Occupied);
  EXPECT_NE(grid.state_at({850.0, 400.0}), navigation::CellState::Occupied);
  const auto cell = grid.cell_of({856.0, 400.0});
  ASSERT_TRUE(cell.has_value());
  EXPECT_TRUE(grid.persistent(*cell));
  EXPECT_FLOAT_EQ(grid.log_odds(*cell), static_cast<float>(grid.config().max_level));
  // Every cell east of the line and none west of it.
  int expected = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) expected += grid.centre({x, y}).x > 855.0 ? 1 : 0;
  }
  EXPECT_EQ(grid.occupied_count(), expected);
  // Walls stay: 200 cycles later (no reading near them) they are still there.
  run_until(200);
  EXPECT_EQ(brain.grid().state_at({856.0, 400.0}), navigation::CellState::Occupied);
}

TEST(TeamBrain, AGoalUnreachableForLongMakesItForgetItsMap) {
  EXPECT_EQ(map_resets_when_boxed_in(100, 90), 0);
  EXPECT_EQ(map_resets_when_boxed_in(100, 150), 1);
  EXPECT_EQ(map_resets_when_boxed_in(100, 260), 2);
  EXPECT_EQ(map_resets_when_boxed_in(0, 260), 0);  // 0 = never
}

}  // namespace
}  // namespace tbots::agent
