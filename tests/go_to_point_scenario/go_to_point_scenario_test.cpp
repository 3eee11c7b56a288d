// The go-to-point controller (navigation::GoToPoint) driving one robot in the real simulator core with V22
// noise and requests: open room, around a wall, out of a U-shaped trap, along a corridor, an enclosed goal.
#include <gtest/gtest.h>

#include <memory>

#include "tbots/match/in_process_match.hpp"
#include "tbots/navigation/go_to_point.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim_server/translate.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace tbots {
namespace {

constexpr Vec2 Offset{500.0, 300.0};  // a fixed GPS offset, so that the test can give goals in the GPS frame

Wall box(double x0, double y0, double x1, double y1) { return Wall{3.0, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

// A Brain that only drives to one goal and remembers the outcome.
class GoToBrain final : public agent::Brain {
 public:
  explicit GoToBrain(Vec2 goal_lab) { go_.set_goal(goal_lab + Offset); }
  void start(const SimParameters& /*p*/) override {}
  void between_cycles() override {}
  [[nodiscard]] agent::IrMountingDeg ir_mounting_deg() const override { return agent::OfficialIrMountingDeg; }
  protocol::Actions step(const protocol::Measures& m) override {
    navigation::CycleInput in;
    in.time = m.time;
    if (m.gps) in.gps = Vec2{m.gps->x, m.gps->y};
    if (m.compass_deg) in.compass_rad = deg_to_rad(*m.compass_deg);
    in.ir = m.ir;
    in.collision = m.collision;
    in.last_command = last_;
    protocol::Actions a;
    if (!m.buttons.start || status_ != navigation::NavStatus::Running) {
      last_ = {};
      a.left_motor = 0.0;
      a.right_motor = 0.0;
      go_.observe(in);
      a.sensor_requests = go_.requests({});
      return a;
    }
    const auto out = go_.step(in);
    status_ = out.status;
    reason_ = out.reason;
    if (out.status == navigation::NavStatus::Reached && !reached_at_) reached_at_ = m.time;
    last_ = out.status == navigation::NavStatus::Running ? out.motors : navigation::MotorCommand{};
    a.left_motor = last_.left;
    a.right_motor = last_.right;
    a.sensor_requests = out.requests;
    return a;
  }
  navigation::NavStatus status_ = navigation::NavStatus::Running;
  std::string reason_;
  std::optional<Tick> reached_at_;

 private:
  navigation::GoToPoint go_;
  navigation::MotorCommand last_;
};

struct Trial {
  navigation::NavStatus status;
  std::optional<Tick> reached_at;
  long collisions;
  Vec2 end;
};

Trial run(const Lab& lab, GridPosition start, Vec2 goal, std::uint64_t seed, Tick budget) {
  Grid grid;
  grid.positions = {start};
  GoToBrain* brain = nullptr;
  match::InProcessOptions options;
  options.robots = 1;
  options.seed = seed;
  options.max_cycles = budget;
  options.gps_offset = Offset;
  const auto outcome = match::run_in_process_match(
      lab, grid, SimParameters{},
      [&](int /*slot*/) {
        auto b = std::make_unique<GoToBrain>(goal);
        brain = b.get();
        return std::unique_ptr<agent::Brain>(std::move(b));
      },
      options);
  return {brain->status_, brain->reached_at_, outcome.result.robots[0].collisions,
          outcome.final_status[0].pose.position};
}

Lab room(double w, double h) {
  Lab lab;
  lab.name = "test room";
  lab.width = w;
  lab.height = h;
  lab.targets.push_back(Target{{w - 2, h / 2}, 2.0});
  lab.beacons.push_back(Beacon{{w - 2, h / 2}, 2.0});
  return lab;
}

void expect_reached(const Lab& lab, GridPosition start, Vec2 goal, Tick budget, const char* what) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Trial t = run(lab, start, goal, seed, budget);
    EXPECT_EQ(t.status, navigation::NavStatus::Reached) << what << " seed " << seed;
    EXPECT_LT(distance(t.end, goal), 0.8) << what << " seed " << seed;
    EXPECT_LE(t.collisions, 3) << what << " seed " << seed;
  }
}

TEST(GoToPointScenario, OpenRoom) { expect_reached(room(20, 10), {{2, 5}, 0.0}, {16, 7}, 400, "open room"); }

TEST(GoToPointScenario, AroundAWall) {
  Lab lab = room(20, 10);
  lab.walls.push_back(box(9.5, 2, 10, 10));
  expect_reached(lab, {{3, 6}, 0.0}, {16, 6}, 1200, "around a wall");
}

TEST(GoToPointScenario, OutOfAUShapedTrap) {
  Lab lab = room(24, 14);
  lab.walls.push_back(box(10, 4, 10.5, 10));  // the bottom of the U, facing the goal
  lab.walls.push_back(box(6, 4, 10.5, 4.5));
  lab.walls.push_back(box(6, 9.5, 10.5, 10));
  expect_reached(lab, {{8, 7}, 0.0}, {18, 7}, 1500, "U-shaped trap");
}

TEST(GoToPointScenario, AlongACorridor) {
  Lab lab = room(24, 10);
  lab.walls.push_back(box(4, 0, 20, 3.8));
  lab.walls.push_back(box(4, 6.2, 20, 10));  // a corridor 2.4 wide
  expect_reached(lab, {{2, 5}, 0.0}, {22, 5}, 800, "corridor");
}

TEST(GoToPointScenario, EnclosedGoalIsReportedAsNoPath) {
  Lab lab = room(24, 12);
  lab.walls.push_back(box(14, 3, 14.5, 9));
  lab.walls.push_back(box(19.5, 3, 20, 9));
  lab.walls.push_back(box(14, 2.5, 20, 3));
  lab.walls.push_back(box(14, 9, 20, 9.5));
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Trial t = run(lab, {{3, 6}, 0.0}, {17, 6}, seed, 1790);
    EXPECT_EQ(t.status, navigation::NavStatus::NoPath) << "seed " << seed;
  }
}

}  // namespace
}  // namespace tbots

namespace tbots {
namespace {

struct TrialSet {
  int trials = 0;
  int reached = 0;
  int no_path = 0;
  long collisions = 0;
  std::vector<double> ratios;  ///< cycles to reach / straight-line bound at full speed (0.15 per cycle)
};

// Every start pose of the grid to the centre of target 0, seeds first_seed .. first_seed + seeds - 1.
TrialSet trials_to_target(const Lab& lab, const Grid& grid, std::uint64_t first_seed, int seeds) {
  TrialSet set;
  const Vec2 goal = lab.targets[0].position;
  for (const auto& start : grid.positions) {
    for (std::uint64_t seed = first_seed; seed < first_seed + static_cast<std::uint64_t>(seeds); ++seed) {
      const Trial t = run(lab, start, goal, seed, 1800);
      ++set.trials;
      set.collisions += t.collisions;
      if (t.status == navigation::NavStatus::NoPath) ++set.no_path;
      if (t.status == navigation::NavStatus::Reached && t.reached_at) {
        ++set.reached;
        set.ratios.push_back(static_cast<double>(*t.reached_at) / (distance(start.position, goal) / 0.15));
      } else {
        std::printf("  %s: not reached from (%.1f, %.1f) with seed %llu: %s at (%.2f, %.2f)\n", lab.name.c_str(),
                    start.position.x, start.position.y, static_cast<unsigned long long>(seed),
                    navigation::to_string(t.status), t.end.x, t.end.y);
      }
    }
  }
  return set;
}

void print(const char* what, TrialSet set) {
  std::sort(set.ratios.begin(), set.ratios.end());
  const double median = set.ratios.empty() ? 0.0 : set.ratios[set.ratios.size() / 2];
  std::printf("go-to-point on %s: %d/%d reached, %d NoPath, median cycles / straight-line bound %.2f, collisions "
              "per trial %.2f\n",
              what, set.reached, set.trials, set.no_path, median,
              static_cast<double>(set.collisions) / std::max(1, set.trials));
}

// The bar: >= 98 % reached and no NoPath on reachable goals, over 50 seeded trials on the project's
// maze (5 starts x 10 seeds). Before boundary following could turn round (TangentBugConfig::
// reverse_follow_length) this was 45/50: a robot that picked the wrong side of the target room's wall
// followed the arena border all the way round.
TEST(GoToPointScenario, FiftyTrialsOnTheDefaultMaze) {
  const auto lab = protocol::load_lab(std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-lab.xml");
  const auto grid = protocol::load_grid(std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-grid.xml");
  ASSERT_TRUE(lab.ok() && grid.ok());
  const TrialSet set = trials_to_target(*lab, *grid, 1, 10);
  print("the default maze", set);
  EXPECT_EQ(set.no_path, 0) << "the target is reachable from every start";
  EXPECT_GE(set.reached, 49) << "the bar: 98 % of 50";
}

// The same on five official mazes (shared labs: data the tests may read), 5 starts x 10 seeds each.
TEST(GoToPointScenario, TwoHundredFiftyTrialsOnOfficialMazes) {
  const std::string dir = std::string(TBOTS_SHARED_DIR) + "/labs/";
  const std::vector<std::pair<std::string, std::string>> mazes{
      {"CiberRTSS2008/CiberRTSS08_Leg1Lab.xml", "CiberRTSS2008/CiberRTSS08_Leg1Grid.xml"},
      {"CiberRTSS2008/CiberRTSS08_Leg2Lab.xml", "CiberRTSS2008/CiberRTSS08_Leg2Grid.xml"},
      {"CiberRato2012/Ciber2012-final-lab.xml", "CiberRato2012/Ciber2012-final-grd.xml"},
      {"CiberRato2013/Ciber2013-m2-lab.xml", "CiberRato2013/Ciber2013-m2-grd.xml"},
      {"CiberRato2014/Ciber2014-m1-lab.xml", "CiberRato2014/Ciber2014-m1-grd.xml"}};
  if (!std::filesystem::exists(dir + mazes[0].first)) GTEST_SKIP() << "shared labs not found under " << dir;
  TrialSet all;
  for (const auto& [lab_file, grid_file] : mazes) {
    const auto lab = protocol::load_lab(dir + lab_file);
    const auto grid = protocol::load_grid(dir + grid_file);
    ASSERT_TRUE(lab.ok() && grid.ok()) << lab_file;
    const TrialSet set = trials_to_target(*lab, *grid, 1, 10);
    print(lab->name.c_str(), set);
    all.trials += set.trials;
    all.reached += set.reached;
    all.no_path += set.no_path;
    all.collisions += set.collisions;
    all.ratios.insert(all.ratios.end(), set.ratios.begin(), set.ratios.end());
  }
  print("five official mazes", all);
  EXPECT_EQ(all.no_path, 0);
  EXPECT_GE(all.reached * 100, all.trials * 98) << "the bar: 98 %";
}

}  // namespace
}  // namespace tbots
