// LabGeometry skips walls that cannot change a result (bounding boxes, cone sectors). This checks that the
// results are the same bits as those of the plain loops over every wall (the code before the culling, kept
// here as the reference): many seeded points and directions on every maze of ../shared/labs, on the
// project's default maze and on hand-made labs with slanted, concave and degenerate walls. The points are
// the hard cases as well as uniform ones: on and next to corners (down to one ulp), on faces, on the
// extensions of face lines, on the border; the directions include rays exactly through corners and along
// faces. Links the protocol module only to read the lab files.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/official_lab_files.hpp"
#include "sim/sim_fixtures.hpp"
#include "tbots/core/angles.hpp"
#include "tbots/core/rng.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim/lab_geometry.hpp"
#include "tbots/sim/world.hpp"

namespace tbots::sim {
namespace {

// ---- The reference: the plain loops, as lab_geometry.cpp computed them before the culling. ----
namespace ref {

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const double len = point_distance(a, b);
  const double ux = (b.x - a.x) / len;
  const double uy = (b.y - a.y) / len;
  if (ux * (p.x - a.x) + uy * (p.y - a.y) < 0.0) return point_distance(p, a);
  if (ux * (p.x - b.x) + uy * (p.y - b.y) > 0.0) return point_distance(p, b);
  return std::fabs(uy * (p.x - a.x) - ux * (p.y - a.y));
}

bool between(double theta, double alpha, double beta) {
  const double span = beta - alpha;
  if (span > Pi) return !(theta > alpha && theta < beta);
  if (span < -Pi) return !(theta > beta && theta < alpha);
  if (span > 0.0) return theta >= alpha && theta <= beta;
  if (span < 0.0) return theta >= beta && theta <= alpha;
  return true;
}

Vec2 line_intersection(Vec2 p, double theta, Vec2 a, Vec2 b) {
  if (theta == Pi / 2.0) {
    const double slope = (b.y - a.y) / (b.x - a.x);
    return {p.x, slope * (p.x - a.x) + a.y};
  }
  if (a.x == b.x) return {a.x, std::tan(theta) * (a.x - p.x) + p.y};
  const double m1 = std::tan(theta);
  const double c1 = p.y - m1 * p.x;
  const double m2 = (b.y - a.y) / (b.x - a.x);
  const double c2 = a.y - m2 * a.x;
  return {(c1 - c2) / (m2 - m1), (m2 * c1 - m1 * c2) / (m2 - m1)};
}

std::optional<double> face_hit(Vec2 p, double theta, Vec2 a, double alpha, double dist_a, Vec2 b, double beta,
                               double dist_b) {
  if (alpha == beta) {
    if (theta == alpha) return std::min(dist_a, dist_b);
    return std::nullopt;
  }
  if (!between(theta, alpha, beta)) return std::nullopt;
  return point_distance(p, line_intersection(p, theta, a, b));
}

std::optional<double> wall_ray_distance(const Wall& wall, Vec2 p, double theta) {
  std::optional<double> best;
  const std::size_t n = wall.corners.size();
  if (n == 0) return best;
  Vec2 a = wall.corners[n - 1];
  double alpha = direction_to(p, a);
  double dist_a = point_distance(p, a);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 b = wall.corners[i];
    const double beta = direction_to(p, b);
    const double dist_b = point_distance(p, b);
    const std::optional<double> d = face_hit(p, theta, a, alpha, dist_a, b, beta, dist_b);
    if (d && (!best || *d < *best)) best = d;
    a = b;
    alpha = beta;
    dist_a = dist_b;
  }
  return best;
}

double normalise(double theta) {
  while (theta > Pi) theta -= 2.0 * Pi;
  while (theta < -Pi) theta += 2.0 * Pi;
  return theta;
}

double edge_distance(const std::vector<Wall>& walls, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Wall& wall : walls) {
    const std::size_t n = wall.corners.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double d = segment_distance(p, wall.corners[(i + n - 1) % n], wall.corners[i]);
      if (d < best) best = d;
    }
  }
  return best;
}

std::optional<double> ray_distance(const std::vector<Wall>& walls, Vec2 p, double dir_rad,
                                   double min_height) {
  const double theta = normalise(dir_rad);
  std::optional<double> best;
  for (const Wall& wall : walls) {
    if (wall.height < min_height) continue;
    const auto d = wall_ray_distance(wall, p, theta);
    if (d && (!best || *d < *best)) best = d;
  }
  return best;
}

std::optional<double> cone_distance(const std::vector<Wall>& walls, Vec2 p, double dir_rad,
                                    double half_angle_rad) {
  const double thetas[3] = {normalise(dir_rad), normalise(dir_rad + half_angle_rad),
                            normalise(dir_rad - half_angle_rad)};
  std::vector<double> dirs;
  std::vector<double> dists;
  std::optional<double> best;
  const auto consider = [&best](std::optional<double> d) {
    if (d && (!best || *d < *best)) best = d;
  };
  for (const Wall& wall : walls) {
    const std::size_t n = wall.corners.size();
    if (n == 0) continue;
    dirs.resize(n);
    dists.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      dirs[i] = direction_to(p, wall.corners[i]);
      dists[i] = point_distance(p, wall.corners[i]);
    }
    for (const double theta : thetas) {
      std::size_t a = n - 1;
      for (std::size_t b = 0; b < n; ++b) {
        consider(face_hit(p, theta, wall.corners[a], dirs[a], dists[a], wall.corners[b], dirs[b], dists[b]));
        a = b;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      double delta = std::fabs(dirs[i] - dir_rad);
      if (delta > Pi) delta = 2.0 * Pi - delta;
      if (delta <= half_angle_rad) consider(dists[i]);
    }
  }
  return best;
}

}  // namespace ref

// ---- The comparison. ----

// The same bits (so also NaN against NaN, and +0 against -0 counts as a difference).
bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same(std::optional<double> a, std::optional<double> b) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

std::string show(std::optional<double> d) {
  if (!d) return "nullopt";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", *d);
  return buf;
}

double nudge(double x, int ulps) {
  const double towards =
      ulps > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(ulps); ++i) x = std::nextafter(x, towards);
  return x;
}

// A query point, with the face of a wall it was placed at (wall nullptr: anywhere).
struct Point {
  Vec2 p;
  const Wall* wall = nullptr;
  std::size_t face = 0;  ///< the face from corner face - 1 to corner face
};

// Query points: uniform over the lab and a little beyond, and the hard places of every wall.
std::vector<Point> query_points(const Lab& lab, const std::vector<Wall>& walls, Rng& rng, int uniform_count) {
  std::vector<Point> points;
  const double w = lab.width;
  const double h = lab.height;
  for (int i = 0; i < uniform_count; ++i)
    points.push_back({{rng.uniform(-0.5, w + 0.5), rng.uniform(-0.5, h + 0.5)}});
  const double offsets[] = {1e-15, 1e-12, 1e-9, 1e-6, 1e-3, 0.05, 0.5};
  for (const Wall& wall : walls) {
    const std::size_t n = wall.corners.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = wall.corners[(i + n - 1) % n];
      const Vec2 b = wall.corners[i];
      const auto add = [&](Vec2 p) { points.push_back({p, &wall, i}); };
      // On and next to the corner (by ulps and by small offsets in random directions).
      add(b);
      add({nudge(b.x, 1), b.y});
      add({b.x, nudge(b.y, -1)});
      add({nudge(b.x, -2), nudge(b.y, 2)});
      for (const double o : offsets) {
        const double angle = rng.uniform(-Pi, Pi);
        add({b.x + o * std::cos(angle), b.y + o * std::sin(angle)});
      }
      const Vec2 d = b - a;
      const double len = std::sqrt(d.x * d.x + d.y * d.y);
      if (len == 0.0) continue;
      const Vec2 normal{-d.y / len, d.x / len};
      // On the face or on its line beyond one end, and just beside (by offsets and by ulps).
      const double ts[] = {rng.uniform(0.0, 1.0), rng.uniform(-3.0, -0.01), rng.uniform(1.01, 4.0)};
      const double t = ts[rng.next_u64() % 3];
      const Vec2 on{a.x + t * d.x, a.y + t * d.y};
      add(on);
      for (const double o : offsets) {
        const double side = rng.bernoulli(0.5) ? o : -o;
        add({on.x + side * normal.x, on.y + side * normal.y});
      }
      for (const int ulps : {1, -1, 3, -3})
        add({nudge(on.x, ulps), nudge(on.y, rng.bernoulli(0.5) ? ulps : -ulps)});
    }
  }
  // On the border lines, and one ulp either side of them.
  for (int i = 0; i < 40; ++i) {
    const double x = rng.uniform(0.0, w);
    const double y = rng.uniform(0.0, h);
    for (const Vec2 p : {Vec2{0.0, y}, Vec2{w, y}, Vec2{x, 0.0}, Vec2{x, h}}) {
      points.push_back({p});
      points.push_back({{nudge(p.x, 1), nudge(p.y, 1)}});
      points.push_back({{nudge(p.x, -1), nudge(p.y, -1)}});
    }
  }
  return points;
}

// Directions from p: uniform, the axes, and for the point's face (or a random one) exactly (and a few ulps
// beside) towards its corner, along it, and through it; each also as a cone edge.
std::vector<double> query_directions(const Point& q, const std::vector<Wall>& walls, double half, Rng& rng) {
  const Vec2 p = q.p;
  std::vector<double> dirs = {rng.uniform(-Pi, Pi)};
  const double axes[] = {0.0, Pi / 2.0, -Pi / 2.0, Pi, -Pi, Pi / 6.0, -Pi / 3.0, deg_to_rad(60.0)};
  dirs.push_back(axes[rng.next_u64() % std::size(axes)]);
  const Wall& wall = q.wall ? *q.wall : walls[rng.next_u64() % walls.size()];
  const std::size_t n = wall.corners.size();
  if (n == 0) return dirs;
  const std::size_t i = q.wall ? q.face : rng.next_u64() % n;
  const Vec2 b = wall.corners[i];
  const Vec2 a = wall.corners[(i + n - 1) % n];
  const int ulps = static_cast<int>(rng.next_u64() % 7) - 3;
  const auto add_with_edges = [&](double theta) {
    dirs.push_back(nudge(theta, ulps));
    dirs.push_back(nudge(ref::normalise(theta - half), ulps));  // the edge dir + half is theta
    dirs.push_back(nudge(ref::normalise(theta + half), ulps));
  };
  add_with_edges(direction_to(p, b));
  if (a == b) return dirs;
  add_with_edges(std::atan2(b.y - a.y, b.x - a.x));  // parallel to the face
  // Through the face: midway between its end directions (nearly parallel to it for points on its line).
  const double alpha = direction_to(p, a);
  double span = direction_to(p, b) - alpha;
  if (span > Pi) span -= 2.0 * Pi;
  if (span < -Pi) span += 2.0 * Pi;
  add_with_edges(ref::normalise(alpha + 0.5 * span));
  return dirs;
}

// Compares every query on one lab; returns the number of cone queries made (the test checks it is not 0).
int compare_on(const Lab& lab, const std::string& name, std::uint64_t seed, int uniform_count) {
  const LabGeometry g(lab);
  std::vector<Wall> walls{border_wall(lab)};
  walls.insert(walls.end(), lab.walls.begin(), lab.walls.end());
  Rng rng(seed);
  const double halves[] = {IrHalfAperture, IrHalfAperture, IrHalfAperture, 0.0, 0.3, 1.2, 1.5, Pi / 2.0, 2.0};
  const double heights[] = {-std::numeric_limits<double>::infinity(), 1.0, 2.0, 3.0, 4.5};
  int failures = 0;
  int cones = 0;
  const auto fail = [&](const char* what, Vec2 p, double dir, std::optional<double> got,
                        std::optional<double> want) {
    if (++failures > 10) return;
    ADD_FAILURE() << name << ": " << what << " at p = (" << show(p.x) << ", " << show(p.y) << "), dir "
                  << show(dir) << ": culled " << show(got) << ", plain " << show(want);
  };
  for (const Point& q : query_points(lab, walls, rng, uniform_count)) {
    const Vec2 p = q.p;
    const double e = g.edge_distance(p);
    const double e_ref = ref::edge_distance(walls, p);
    if (!same(e, e_ref)) fail("edge_distance", p, 0.0, e, e_ref);
    const double half = halves[rng.next_u64() % std::size(halves)];
    for (const double dir : query_directions(q, walls, half, rng)) {
      // cone_distance wants dir in [-pi, pi] (its precondition); the ray wraps any angle.
      const auto c = g.cone_distance(p, dir, half);
      const auto c_ref = ref::cone_distance(walls, p, dir, half);
      if (!same(c, c_ref)) fail("cone_distance", p, dir, c, c_ref);
      ++cones;
      const double height = heights[rng.next_u64() % std::size(heights)];
      const double ray_dir = rng.bernoulli(0.2) ? dir + 2.0 * Pi : dir;
      const auto r = g.ray_distance(p, ray_dir, height);
      const auto r_ref = ref::ray_distance(walls, p, ray_dir, height);
      if (!same(r, r_ref)) fail("ray_distance", p, ray_dir, r, r_ref);
    }
  }
  EXPECT_EQ(failures, 0) << name;
  return cones;
}

TEST(GeometryCulling, SameBitsOnEveryOfficialMaze) {
  const std::filesystem::path dir = std::filesystem::path(TBOTS_SHARED_DIR) / "labs";
  if (!std::filesystem::is_directory(dir)) {
    GTEST_SKIP() << "shared folder " << dir.string() << " is missing; the official mazes are not checked";
  }
  const std::vector<std::filesystem::path> files = testing::official_lab_files();
  ASSERT_GE(files.size(), 10u) << "expected the official mazes under " << dir.string();
  std::uint64_t seed = 1;
  for (const auto& file : files) {
    const auto lab = protocol::load_lab(file.string());
    ASSERT_TRUE(lab.ok()) << file.string();
    EXPECT_GT(compare_on(*lab, file.filename().string(), seed++, 300), 0);
  }
}

TEST(GeometryCulling, SameBitsOnTheDefaultMaze) {
  const std::string file = std::string(TBOTS_CONFIG_DIR) + "/labs/tbots-default-lab.xml";
  const auto lab = protocol::load_lab(file);
  ASSERT_TRUE(lab.ok()) << file;
  EXPECT_GT(compare_on(*lab, "tbots-default-lab.xml", 100, 2000), 0);
}

// Slanted faces (the slope-intercept intersection is ill-conditioned near their lines), a concave wall, a
// wall touching the border, a zero-length face, a single-corner wall and an empty one.
TEST(GeometryCulling, SameBitsOnHandMadeLabs) {
  using testing::empty_lab;
  using testing::rect;
  Lab lab = empty_lab();
  lab.walls.push_back(Wall{3.0, {{5, 5}, {7, 6}, {6, 8}}});                                  // triangle
  lab.walls.push_back(Wall{1.0, {{10, 2}, {14, 2}, {14, 6}, {13, 6}, {13, 3}, {10, 3}}});    // L
  lab.walls.push_back(Wall{2.0, {{17.25, 9.1}, {17.75, 9.1}, {21.3, 12.7}, {20.8, 12.7}}});  // slanted bar
  lab.walls.push_back(rect(24, 0, 24.5, 5));                                                 // on the border
  lab.walls.push_back(Wall{3.0, {{3, 11}, {4, 11}, {4, 11}, {4, 12}}});  // repeated corner
  lab.walls.push_back(Wall{3.0, {{8, 12}}});                             // one corner
  lab.walls.push_back(Wall{3.0, {}});                                    // none
  lab.walls.push_back(rect(15.5, 2, 16, 12, 1.0));
  EXPECT_GT(compare_on(lab, "hand-made", 200, 2000), 0);

  Lab small = empty_lab(3.0, 2.0);  // a lab smaller than the robot's reach, one wall in the middle
  small.walls.push_back(rect(1.4, 0.9, 1.6, 1.1));
  EXPECT_GT(compare_on(small, "small", 300, 1000), 0);
}

}  // namespace
}  // namespace tbots::sim
