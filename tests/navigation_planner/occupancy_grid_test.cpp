// OccupancyGrid from IR readings of the truth world: walls become Occupied where they are, corridors Free,
// passing teammates fade, collisions mark the cells ahead. Deterministic: seeded noise, fixed cycle counts.
#include "tbots/navigation/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>

#include "navigation_planner/planner_world.hpp"

namespace tbots::navigation {
namespace {

using planner_testing::Box;
using planner_testing::World;

const Vec2 Offset{840.19, 394.38};

Pose2 gps(const Pose2& lab) {
  return {lab.position + Offset, lab.heading_rad};
}

// Occupied cells whose centre is farther than `tolerance` from every wall (outside the walls), ignoring those
// within `ignore_radius` of lab point `ignore` (the last readings' arcs, not yet seen from another pose).
int phantoms(const OccupancyGrid& grid, const World& world, double tolerance, Vec2 ignore = {-100.0, -100.0},
             double ignore_radius = 0.0) {
  int n = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.state({x, y}) != CellState::Occupied) continue;
      const Vec2 c = grid.centre({x, y}) - Offset;
      if (distance(c, ignore) < ignore_radius) continue;
      if (!world.inside_wall(c) && world.wall_distance(c) > tolerance) ++n;
    }
  }
  return n;
}

// True if an Occupied cell has its centre within `radius` of lab point p.
bool occupied_near(const OccupancyGrid& grid, Vec2 p, double radius) {
  const Vec2 g = p + Offset;
  const CellIndex lo = grid.clamped_cell_of(g - Vec2{radius, radius});
  const CellIndex hi = grid.clamped_cell_of(g + Vec2{radius, radius});
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      if (grid.state({x, y}) == CellState::Occupied && distance(grid.centre({x, y}), g) <= radius) {
        return true;
      }
    }
  }
  return false;
}

// Drive (teleport) along a straight line at 0.15 per cycle, heading along it, feeding all four IR (at the
// grid's mounting angles); `after_each` runs after each cycle's update.
Tick drive(OccupancyGrid& grid, const World& world, Vec2 from, Vec2 to, Tick tick, Rng* rng, double noise,
           Rng* pose_rng = nullptr, double pose_sigma = 0.0, const std::function<void()>& after_each = {}) {
  const double heading = angle_of(to - from);
  const int n = static_cast<int>(std::ceil(distance(from, to) / 0.15));
  for (int k = 0; k <= n; ++k) {
    const Pose2 truth{from + (to - from) * (static_cast<double>(k) / n), heading};
    Pose2 estimate = gps(truth);
    if (pose_rng != nullptr) {
      estimate.position += Vec2{pose_rng->normal(0.0, pose_sigma), pose_rng->normal(0.0, pose_sigma)};
      estimate.heading_rad += pose_rng->normal(0.0, deg_to_rad(2.0));
    }
    grid.update(estimate, world.ir(truth, rng, noise, {}, 0xFU, grid.config().ir_angles_rad), tick++);
    if (after_each) after_each();
  }
  return tick;
}

World corridor() {
  std::vector<Box> b = planner_testing::border(12.0, 4.0);
  b.push_back({0.0, 0.0, 12.0, 1.0});
  b.push_back({0.0, 3.0, 12.0, 4.0});
  return World(b);
}

TEST(OccupancyGridConfig, DefaultsValidAndBadValuesRejected) {
  EXPECT_TRUE(OccupancyGridConfig{}.validate().ok());
  OccupancyGridConfig c;
  c.resolution = 0.0;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.occupied_level = -1.0;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.hit_max_range = 0.5;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.decay_period = 0;
  EXPECT_FALSE(c.validate().ok());
  c = {};
  c.teammate_free_radius = -0.1;
  EXPECT_NE(c.validate().error().message().find("teammate_free_radius"), std::string::npos);
  c = {};
  c.carve_half_angle_rad = 2.0;
  EXPECT_NE(c.validate().error().message().find("half angles"), std::string::npos);
  c = {};
  c.continuation_gap = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(c.validate().error().message().find("continuation_gap"), std::string::npos);
  c.continuation_gap = 0.5;  // any finite value: negative is off
  EXPECT_TRUE(c.validate().ok());
}

TEST(OccupancyGrid, CreatedAroundFirstPoseLargeEnoughForTheArena) {
  OccupancyGrid grid;
  EXPECT_FALSE(grid.initialised());
  const Pose2 start = gps({{1.0, 1.0}, 0.0});
  grid.update(start, {}, 0);
  ASSERT_TRUE(grid.initialised());
  // Whatever the start, the arena is within 28 x 14 of it in every direction.
  for (const Vec2 d : {Vec2{27.5, 13.5}, Vec2{-27.5, -13.5}, Vec2{27.5, -13.5}, Vec2{-27.5, 13.5}}) {
    EXPECT_TRUE(grid.cell_of(start.position + d).has_value());
  }
  EXPECT_EQ(grid.width(), 300);
  EXPECT_EQ(grid.height(), 160);
  // The body is free after one cycle, the rest is unknown.
  EXPECT_EQ(grid.state_at(start.position), CellState::Free);
  EXPECT_EQ(grid.state_at(start.position + Vec2{3.0, 0.0}), CellState::Unknown);
  EXPECT_EQ(grid.state_at(start.position + Vec2{100.0, 0.0}), CellState::Unknown);  // off the grid
}

// A 12 x 12 box with a wall across x = 5.
World wall_across_x5() {
  std::vector<Box> b = planner_testing::border(12.0, 12.0);
  b.push_back({5.0, 0.0, 5.2, 12.0});
  return World(b);
}

// One noise-free update per pose, ticks 0, 1, ...
void see_from(OccupancyGrid& grid, const World& world, const std::vector<Pose2>& poses) {
  Tick t = 0;
  for (const Pose2& p : poses) grid.update(gps(p), world.ir(p, nullptr, 0.0), t++);
}

TEST(OccupancyGrid, WallSeenFromAFewPosesIsOccupiedWhereItIs) {
  // Six poses approaching the wall (face 2.0 down to 1.0 ahead of the centre), no noise.
  const World world = wall_across_x5();
  OccupancyGrid grid;
  see_from(grid, world,
           {{{3.0, 6.0}, 0.0}, {{3.2, 5.8}, 0.25}, {{3.4, 6.1}, -0.2}, {{3.6, 6.3}, -0.35}, {{3.8, 5.9}, 0.3},
            {{4.0, 6.0}, 0.0}});
  int seen = 0;
  for (double y = 5.2; y <= 6.81; y += 0.2) seen += occupied_near(grid, {5.0, y}, 0.25) ? 1 : 0;
  EXPECT_GE(seen, 7) << "of 9 points of the wall face in front of the robot";
  // Free in front of it along the robot's line of sight; away from the wall at most one cell of the last
  // readings' arcs (an edge-ray end 0.5 in front of the oblique face, not yet seen from another pose).
  for (double x = 3.6; x <= 4.4; x += 0.2) {
    EXPECT_EQ(grid.state_at(Vec2{x, 6.0} + Offset), CellState::Free) << x;
  }
  EXPECT_LE(phantoms(grid, world, 0.3), 1);
}

TEST(OccupancyGrid, ForgetClearsEverythingAndKeepsThePlace) {
  OccupancyGrid grid;
  see_from(grid, wall_across_x5(), {{{3.0, 6.0}, 0.0}, {{3.5, 6.0}, 0.1}, {{4.0, 6.0}, 0.0}});
  ASSERT_TRUE(occupied_near(grid, Vec2{5.0, 6.0}, 0.25));
  const Vec2 origin = grid.origin();
  grid.forget();
  EXPECT_EQ(grid.origin().x, origin.x);
  EXPECT_EQ(grid.origin().y, origin.y);
  EXPECT_FALSE(occupied_near(grid, Vec2{5.0, 6.0}, 0.5));
  EXPECT_EQ(grid.state_at(Vec2{4.0, 6.0} + Offset), CellState::Unknown);  // the body's cells too
}

TEST(OccupancyGrid, CorridorWallsOccupiedCentreFreeNoNoise) {
  const World world = corridor();
  OccupancyGrid grid;
  drive(grid, world, {1.5, 2.0}, {10.5, 2.0}, 0, nullptr, 0.0);
  int seen = 0;
  int total = 0;
  for (double x = 2.5; x <= 9.5; x += 0.2) {
    for (const double y : {1.0, 3.0}) {
      ++total;
      if (occupied_near(grid, {x, y}, 0.2)) ++seen;
    }
  }
  const int ph = phantoms(grid, world, 0.3, {10.5, 2.0}, 1.5);
  std::printf("corridor (no noise): wall recall %d/%d, phantoms %d, occupied %d\n", seen, total, ph,
              grid.occupied_count());
  EXPECT_GE(seen, total * 9 / 10);
  EXPECT_EQ(ph, 0);
  for (double x = 2.0; x <= 10.0; x += 0.2) {
    EXPECT_EQ(grid.state_at(Vec2{x, 2.0} + Offset), CellState::Free) << x;
    // Nothing that would block the planner in the middle of the corridor.
    EXPECT_FALSE(occupied_near(grid, {x, 2.0}, 0.55)) << x;
  }
}

TEST(OccupancyGrid, CorridorWithIrAndPoseNoise) {
  const World world = corridor();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    OccupancyGrid grid;
    Rng rng = Rng::derive(seed, "ir");
    Rng pose_rng = Rng::derive(seed, "pose");
    Tick t = drive(grid, world, {1.5, 2.0}, {10.5, 2.0}, 0, &rng, 0.1, &pose_rng, 0.05);
    drive(grid, world, {10.5, 2.0}, {1.5, 2.0}, t, &rng, 0.1, &pose_rng, 0.05);
    int seen = 0;
    int total = 0;
    for (double x = 2.5; x <= 9.5; x += 0.2) {
      for (const double y : {1.0, 3.0}) {
        ++total;
        if (occupied_near(grid, {x, y}, 0.25)) ++seen;
      }
    }
    int centre_free = 0;
    int centre_blocked = 0;
    int centre_total = 0;
    for (double x = 2.0; x <= 10.0; x += 0.2) {
      ++centre_total;
      if (grid.state_at(Vec2{x, 2.0} + Offset) == CellState::Free) ++centre_free;
      if (occupied_near(grid, {x, 2.0}, 0.55)) ++centre_blocked;
    }
    const int ph = phantoms(grid, world, 0.35);
    std::printf(
        "corridor (noise, seed %llu): wall recall %d/%d, centre free %d/%d, centre blocked %d, phantoms %d\n",
        static_cast<unsigned long long>(seed), seen, total, centre_free, centre_total, centre_blocked, ph);
    EXPECT_GE(seen, total * 8 / 10);
    EXPECT_GE(centre_free, centre_total * 9 / 10);
    EXPECT_EQ(centre_blocked, 0);
    EXPECT_LE(ph, 3);
  }
}

// Side sensors at 45 degrees, as the team mounts them. The team's grid: walls continue (gap 0.5) and every
// point of a reading's arc is a candidate about as likely as the ray ends (arc weight 3; README, "Session
// 32"); the grid's defaults are no continuation and 0.05 (RayEndsArcWeight).
const double RayEndsArcWeight = OccupancyGridConfig{}.arc_weight;
constexpr double TeamArcWeight = 3.0;
OccupancyGridConfig side_config(double arc_weight, double continuation_gap = 0.5) {
  OccupancyGridConfig config;
  config.ir_angles_rad = {0.0, deg_to_rad(45.0), deg_to_rad(-45.0), Pi};
  config.continuation_gap = continuation_gap;
  config.arc_weight = arc_weight;
  return config;
}

// Walls continue (continuation_gap). A robot runs along a wall at y = 3, one unit away, and its map holds the
// wall up to x = 5.4. Its left sensor (45 degrees, as the team's) reads the wall at its cone's outer edge,
// just beyond the known part; the inner edge's end lies in the corridor, 0.47 from the wall. Both ends are
// Unknown, so without the prior they share the reading alike; with it the end next to the known wall takes
// nearly all of it.
struct EdgeEnds {
  float outer = 0.0F;  // log-odds of the cell at the outer edge's end (on the wall)
  float inner = 0.0F;  // ... at the inner edge's end (in the corridor)
};

EdgeEnds one_side_reading(double continuation_gap) {
  const World world = corridor();
  const OccupancyGridConfig config = side_config(RayEndsArcWeight, continuation_gap);
  OccupancyGrid grid(config);
  const Pose2 pose{{5.0, 2.0}, 0.0};
  grid.initialise(gps(pose).position);
  for (double x = 0.1; x < 5.4; x += grid.resolution()) {
    grid.set_log_odds(*grid.cell_of(Vec2{x, 3.1} + Offset), 3.0F);
  }
  const IrReadings ir = world.ir(pose, nullptr, 0.0, {}, 0b0010U, config.ir_angles_rad);
  const double d = 1.0 / *ir[1];
  const Vec2 sensor = pose.position + unit(deg_to_rad(45.0)) * RobotRadius;
  const Vec2 outer = sensor + unit(deg_to_rad(75.0)) * (d + config.hit_depth);
  const Vec2 inner = sensor + unit(deg_to_rad(15.0)) * (d + config.hit_depth);
  grid.update(gps(pose), ir, 1);
  return {grid.log_odds(*grid.cell_of(outer + Offset)), grid.log_odds(*grid.cell_of(inner + Offset))};
}

TEST(OccupancyGrid, WallsContinueTheReadingGoesToTheEndNextToTheKnownWall) {
  const EdgeEnds off = one_side_reading(-1.0);
  const EdgeEnds on = one_side_reading(0.5);
  std::printf("edge ends (outer on the wall / inner in the corridor): off %.2f / %.2f, on %.2f / %.2f\n",
              off.outer, off.inner, on.outer, on.inner);
  EXPECT_NEAR(off.outer, off.inner, 0.05);  // alike without the prior
  EXPECT_GE(off.inner, 0.6F);               // Occupied: the corridor's middle is blocked by one reading
  EXPECT_GT(on.outer, off.outer);
  EXPECT_LT(on.inner, off.inner / 4.0F);  // far from Occupied
}

TEST(OccupancyGrid, ArcSpreadOneReadingOfANewWallBlocksNothingAndDrivingMapsTheWalls) {
  const World world = corridor();  // walls at y <= 1 and y >= 3
  for (const double arc_weight : {RayEndsArcWeight, TeamArcWeight}) {
    OccupancyGrid grid(side_config(arc_weight));
    const Pose2 pose{{5.0, 2.0}, 0.0};
    grid.initialise(gps(pose).position);
    const IrReadings ir = world.ir(pose, nullptr, 0.0, {}, 0b0010U, grid.config().ir_angles_rad);
    grid.update(gps(pose), ir, 1);
    float strongest = 0.0F;
    for (const float l : grid.cells()) strongest = std::max(strongest, l);
    std::printf("arc weight %.2f: one reading, %d Occupied, strongest %.2f\n", arc_weight,
                grid.occupied_count(), strongest);
    if (arc_weight == RayEndsArcWeight) {
      EXPECT_GE(phantoms(grid, world, 0.4), 1) << "the ray ends alone: one reading blocks the corridor";
    } else {
      EXPECT_EQ(grid.occupied_count(), 0) << "spread over the arc, one reading makes no cell Occupied";
    }
  }
  // Driving the corridor with value and pose noise: both walls mapped all along, and fewer cells in the
  // corridor on the way (cell-cycles: what the planner meets) than with the ray ends alone.
  int phantom_cells[2] = {0, 0};  // over five noise seeds
  for (int k = 0; k < 2; ++k) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      OccupancyGrid grid(side_config(k == 0 ? RayEndsArcWeight : TeamArcWeight));
      Rng rng = Rng::derive(seed, "ir");
      Rng pose_rng = Rng::derive(seed, "pose");
      drive(grid, world, {1.5, 2.0}, {10.5, 2.0}, 0, &rng, 0.1, &pose_rng, 0.05,
            [&] { phantom_cells[k] += phantoms(grid, world, 0.4); });
      if (k == 1) {
        for (double x = 3.0; x <= 9.0; x += 1.0) {
          EXPECT_TRUE(occupied_near(grid, {x, 1.0}, 0.3)) << "south wall at x " << x << ", seed " << seed;
          EXPECT_TRUE(occupied_near(grid, {x, 3.0}, 0.3)) << "north wall at x " << x << ", seed " << seed;
        }
      }
    }
  }
  std::printf("cell-cycles more than 0.4 from the walls on the way: arc weight 0.05 %d, 3.0 %d\n",
              phantom_cells[0], phantom_cells[1]);
  EXPECT_LT(phantom_cells[1], phantom_cells[0] * 3 / 4);
}

TEST(OccupancyGrid, PassingTeammateIsCarvedWhenTheRobotKeepsLooking) {
  std::vector<Box> b = planner_testing::border(12.0, 12.0);
  b.push_back({5.5, 0.0, 5.7, 12.0});
  const World world(b);
  OccupancyGrid grid;
  const Pose2 me{{3.0, 6.0}, 0.0};  // front sensor at 3.5, wall 2.0 ahead
  Tick t = 0;
  int max_occupied_near_mate = 0;
  for (int k = 0; k <= 60; ++k) {  // the mate crosses at x = 4.5 from y = 3 to y = 9
    const Vec2 mate{4.5, 3.0 + 0.1 * k};
    grid.update(gps(me), world.ir(me, nullptr, 0.0, {mate}), t++);
    int n = 0;
    for (double y = 3.0; y <= 9.0; y += 0.2) n += occupied_near(grid, {4.0, y}, 0.2) ? 1 : 0;
    max_occupied_near_mate = std::max(max_occupied_near_mate, n);
  }
  EXPECT_GT(max_occupied_near_mate, 0) << "the teammate was never in the map";
  // The robot looks around (as it does while driving): every cell the mate left is seen free again.
  for (int k = 0; k < 40; ++k) {
    const Pose2 looking{me.position, 0.5 * std::sin(2.0 * Pi * k / 20.0)};
    grid.update(gps(looking), world.ir(looking, nullptr, 0.0), t++);
  }
  for (double y = 4.6; y <= 7.4; y += 0.2) EXPECT_FALSE(occupied_near(grid, {4.0, y}, 0.3)) << y;
}

TEST(OccupancyGrid, TeammateFadesUnseenWallsReseenStay) {
  std::vector<Box> b = planner_testing::border(12.0, 12.0);
  b.push_back({4.5, 0.0, 4.7, 12.0});
  const World world(b);
  OccupancyGrid grid;
  const Pose2 me{{3.0, 6.0}, 0.0};  // front sensor at 3.5, wall 1.0 ahead
  Tick t = 0;
  for (int k = 0; k < 100; ++k) grid.update(gps(me), world.ir(me, nullptr, 0.0, {}, 0x1), t++);
  EXPECT_TRUE(occupied_near(grid, {4.5, 6.0}, 0.2));
  // A teammate passes behind, seen by the back sensor only, 0.1 per cycle.
  int seen_cycles = 0;
  for (int k = 0; k <= 40; ++k) {
    const Vec2 mate{1.6, 4.0 + 0.1 * k};
    const IrReadings ir = world.ir(me, nullptr, 0.0, {mate}, 0x9);
    grid.update(gps(me), ir, t++);
    if (occupied_near(grid, {1.6, 6.0}, 0.6)) ++seen_cycles;
  }
  EXPECT_GT(seen_cycles, 0);
  // Blind from now on (e.g. the requests go elsewhere): the mate's cells fade within some tens of cycles,
  // the wall seen a hundred times stays.
  Tick faded_after = -1;
  for (int k = 1; k <= 150; ++k) {
    grid.update(gps(me), {}, t++);
    bool any = false;
    for (double y = 4.0; y <= 8.0; y += 0.2) any = any || occupied_near(grid, {1.6, y}, 0.6);
    if (!any && faded_after < 0) faded_after = k;
  }
  std::printf("teammate faded %lld cycles after it was last seen\n", static_cast<long long>(faded_after));
  EXPECT_GT(faded_after, 0);
  EXPECT_LE(faded_after, 90);
  EXPECT_TRUE(occupied_near(grid, {4.5, 6.0}, 0.2)) << "a wall seen for 100 cycles forgotten after 150";
}

// A teammate standing 1.0 ahead of the robot for 60 cycles, its position known (free_body_at each cycle as
// the agent does): whether cells on its surface (centres within 0.6 of the teammate's) are Occupied at the
// end.
bool teammate_surface_left(double teammate_free_radius) {
  const World world(planner_testing::border(12.0, 12.0));
  OccupancyGridConfig config;
  config.persistence_span = 6;  // as config/tbot.conf
  config.teammate_free_radius = teammate_free_radius;
  OccupancyGrid grid(config);
  const Pose2 me{{3.0, 6.0}, 0.0};
  const Vec2 mate{4.5, 6.0};  // its surface 0.5 from the front sensor
  for (Tick t = 0; t < 60; ++t) {
    grid.update(gps(me), world.ir(me, nullptr, 0.0, {mate}), t);
    grid.free_body_at(mate + Offset);
  }
  return occupied_near(grid, mate, 0.6);
}

TEST(OccupancyGrid, AKnownTeammatesSurfaceIsFreedNotOnlyItsMiddle) {
  // The readings that meet the teammate mark cells about 0.5 from its centre; the own body's 0.45 disc leaves
  // them (a lasting wall, since the teammate is seen again and again), the teammate's 0.7 disc frees them
  // (the cone edges' ends, about 0.65 off, may stay).
  EXPECT_TRUE(teammate_surface_left(0.45));
  EXPECT_FALSE(teammate_surface_left(0.7));
  EXPECT_DOUBLE_EQ(OccupancyGridConfig{}.teammate_free_radius, 0.7);
}

TEST(OccupancyGrid, CollisionMarksTheCellsAheadInTheDirectionOfMotion) {
  OccupancyGrid grid;
  const Pose2 p = gps({{3.0, 6.0}, 0.0});
  grid.update(p, {}, 0, true);
  EXPECT_EQ(grid.state_at(p.position + Vec2{0.6, 0.0}), CellState::Occupied);
  EXPECT_NE(grid.state_at(p.position + Vec2{-0.6, 0.0}), CellState::Occupied);
  EXPECT_EQ(grid.state_at(p.position), CellState::Free);
  OccupancyGrid back;
  back.update(p, {}, 0, true, true);
  EXPECT_EQ(back.state_at(p.position + Vec2{-0.6, 0.0}), CellState::Occupied);
  EXPECT_NE(back.state_at(p.position + Vec2{0.6, 0.0}), CellState::Occupied);
}

TEST(OccupancyGrid, DeterministicAndCountsConsistent) {
  const World world = planner_testing::maze28x14();
  OccupancyGrid a;
  OccupancyGrid b;
  Rng ra(7);
  Rng rb(7);
  drive(a, world, {1.5, 3.0}, {1.5, 11.0}, 0, &ra, 0.1);
  drive(b, world, {1.5, 3.0}, {1.5, 11.0}, 0, &rb, 0.1);
  EXPECT_EQ(a.cells(), b.cells());
  int n = 0;
  for (std::size_t i = 0; i < a.cells().size(); ++i) n += a.occupied(static_cast<int>(i)) ? 1 : 0;
  EXPECT_EQ(n, a.occupied_count());
  EXPECT_GT(n, 0);
}

TEST(OccupancyGrid, NonFinitePoseIsIgnored) {
  OccupancyGrid grid;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  grid.update({{nan, 1.0}, 0.0}, {}, 0);
  EXPECT_FALSE(grid.initialised());
  const Pose2 p = gps({{3.0, 6.0}, 0.0});
  grid.update(p, {}, 1);
  const std::vector<float> before = grid.cells();
  IrReadings ir{};
  ir[0] = 2.0;
  grid.update({p.position, nan}, ir, 2, true);
  EXPECT_EQ(grid.cells(), before);
}

TEST(OccupancyGrid, IgnoresMissingNonFiniteAndClipsExtremeValues) {
  OccupancyGrid grid;
  const Pose2 p = gps({{3.0, 6.0}, 0.0});
  IrReadings ir{};
  ir[0] = std::numeric_limits<double>::quiet_NaN();
  ir[1] = -0.3;   // noise below zero: nothing near, carve only
  ir[2] = 100.0;  // touching: d clipped to 0.04
  grid.update(p, ir, 0);
  const Vec2 right = p.position + unit(-Pi / 3.0) * 0.54;
  EXPECT_EQ(grid.state_at(right), CellState::Occupied);
  EXPECT_EQ(grid.state_at(p.position + unit(Pi / 3.0) * 1.5), CellState::Free);
  EXPECT_EQ(grid.state_at(p.position + Vec2{1.5, 0.0}), CellState::Unknown);  // NaN ignored
}

}  // namespace
}  // namespace tbots::navigation
