#include "tbots/navigation/pose_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "navigation/test_world.hpp"
#include "tbots/core/rng.hpp"

namespace tbots::navigation {
namespace {

using testing::TestWorld;
using testing::WorldConfig;

// A random open-field drive of straight runs, arcs, spins and stops (seeded).
std::vector<MotorCommand> random_drive(std::uint64_t seed, int cycles) {
  Rng rng = Rng::derive(seed, "drive");
  std::vector<MotorCommand> out;
  while (static_cast<int>(out.size()) < cycles) {
    const int kind = static_cast<int>(rng.uniform(0.0, 4.0));
    const int length = static_cast<int>(rng.uniform(10.0, 60.0));
    MotorCommand c;
    if (kind == 0) {
      const double u = rng.uniform(0.05, 0.15);
      c = {u, u};
    } else if (kind == 1) {
      const double u = rng.uniform(0.04, 0.12);
      const double d = rng.uniform(-0.06, 0.06);
      c = {u - d / 2, u + d / 2};
    } else if (kind == 2) {
      const double s = rng.uniform(0.03, 0.12) * (rng.bernoulli(0.5) ? 1.0 : -1.0);
      c = {-s, s};
    }
    for (int i = 0; i < length; ++i) out.push_back(c);
  }
  out.resize(static_cast<std::size_t>(cycles));
  return out;
}

struct Errors {
  double ekf_pos2 = 0, gps_pos2 = 0, avg_pos2 = 0, ekf_head2 = 0, avg_head2 = 0;
  int n = 0;
  int unknown = 0;  // scored cycles skipped because the heading was not known yet
  void add(Vec2 truth, double truth_heading, Pose2 ekf, Vec2 gps, Vec2 avg, double avg_heading) {
    ekf_pos2 += dot(ekf.position - truth, ekf.position - truth);
    gps_pos2 += dot(gps - truth, gps - truth);
    avg_pos2 += dot(avg - truth, avg - truth);
    const double eh = wrap_pi(ekf.heading_rad - truth_heading);
    const double ah = wrap_pi(avg_heading - truth_heading);
    ekf_head2 += eh * eh;
    avg_head2 += ah * ah;
    ++n;
  }
  void merge(const Errors& o) {
    ekf_pos2 += o.ekf_pos2;
    gps_pos2 += o.gps_pos2;
    avg_pos2 += o.avg_pos2;
    ekf_head2 += o.ekf_head2;
    avg_head2 += o.avg_head2;
    n += o.n;
    unknown += o.unknown;
  }
  [[nodiscard]] double rms(double s) const { return std::sqrt(s / n); }
};

struct RunOptions {
  int compass_every = 2;  // 0 = no compass
  int filter_latency = 4;
  std::optional<double> start_heading_known;
};

// Closed loop of truth simulator + filter + baseline; errors after a warm-up of 30 cycles, over the cycles in
// which the filter knows its heading (the same cycles for every estimator).
Errors run(std::uint64_t seed, const RunOptions& opt, int cycles = 800) {
  Rng start_rng = Rng::derive(seed, "start");
  const Pose2 start{{start_rng.uniform(-5, 5), start_rng.uniform(-5, 5)}, start_rng.uniform(-Pi, Pi)};
  WorldConfig wc = testing::noisy_world_config();
  TestWorld world({}, start, wc, seed);
  PoseFilterConfig fc;
  fc.compass_latency = opt.filter_latency;
  if (opt.start_heading_known) fc.initial_heading_rad = start.heading_rad;
  PoseFilter filter(fc);
  GpsAverageEstimator avg;
  const std::vector<MotorCommand> drive = random_drive(seed, cycles);
  Errors e;
  MotorCommand last;
  for (int t = 0; t < cycles; ++t) {
    bool hit = false;
    if (t > 0) hit = world.step(last);
    world.update_sensors();
    FilterInput in;
    in.tick = t;
    in.command = last;
    in.collided = hit;
    in.gps = world.gps();
    if (opt.compass_every > 0 && t % opt.compass_every == 0) in.compass_rad = world.compass_rad();
    filter.step(in);
    avg.add(*in.gps);
    if (t >= 30 && !filter.heading_known()) ++e.unknown;
    if (t >= 30 && filter.heading_known()) {
      const Pose2 truth = world.truth_gps_frame();
      e.add(truth.position, truth.heading_rad, filter.pose(), *in.gps, avg.position(), avg.heading_rad());
    }
    last = drive[static_cast<std::size_t>(t)];
  }
  return e;
}

TEST(PoseFilter, PredictionFollowsExactKinematicsWithoutNoise) {
  PoseFilterConfig fc;
  fc.initial_heading_rad = 0.3;
  PoseFilter filter(fc);
  TestWorld world({}, {{0, 0}, 0.3}, WorldConfig{}, 1);
  filter.step({0, {}, false, Vec2{0, 0}, std::nullopt});
  const MotorCommand c{0.1, 0.14};
  for (int t = 1; t <= 40; ++t) {
    world.step(c);
    filter.step({t, c, false, std::nullopt, std::nullopt});
  }
  EXPECT_NEAR(filter.pose().position.x, world.truth().position.x, 1e-9);
  EXPECT_NEAR(filter.pose().position.y, world.truth().position.y, 1e-9);
  EXPECT_NEAR(wrap_pi(filter.pose().heading_rad - world.truth().heading_rad), 0.0, 1e-9);
  EXPECT_NEAR(filter.motor_outputs().right, 0.14, 1e-9);
}

TEST(PoseFilter, RepeatedTickMeansNoMotion) {
  PoseFilterConfig fc;
  fc.initial_heading_rad = 0.0;
  PoseFilter filter(fc);
  filter.step({0, {}, false, Vec2{5, 5}, std::nullopt});
  for (int i = 0; i < 10; ++i) filter.step({0, {0.15, 0.15}, false, Vec2{5, 5}, std::nullopt});
  EXPECT_NEAR(filter.pose().position.x, 5.0, 1e-6);
  EXPECT_NEAR(filter.motor_outputs().left, 0.0, 1e-12);
}

TEST(PoseFilter, CollisionStepHasNoTranslation) {
  PoseFilterConfig fc;
  fc.initial_heading_rad = 0.0;
  PoseFilter filter(fc);
  filter.step({0, {}, false, Vec2{0, 0}, std::nullopt});
  for (int t = 1; t <= 5; ++t) filter.step({t, {0.1, 0.1}, true, std::nullopt, std::nullopt});
  EXPECT_NEAR(filter.pose().position.x, 0.0, 1e-12);
}

TEST(PoseFilter, CompassBeforeFirstCycleIsDroppedAndDelayedOneIsFused) {
  PoseFilter filter;                             // latency 4, no start heading
  filter.step({0, {}, false, Vec2{0, 0}, 0.0});  // FIFO default: describes a cycle before the start
  EXPECT_EQ(filter.compass_dropped(), 1);
  EXPECT_FALSE(filter.heading_known());
  for (int t = 1; t <= 3; ++t) filter.step({0, {}, false, Vec2{0, 0}, 0.0});
  EXPECT_EQ(filter.compass_dropped(), 4);
  filter.step({0, {}, false, Vec2{0, 0}, 1.0});  // cycle 4 describes cycle 0
  EXPECT_EQ(filter.compass_fused(), 1);
  EXPECT_TRUE(filter.heading_known());
  EXPECT_NEAR(filter.pose().heading_rad, 1.0, deg_to_rad(2.0));
}

TEST(PoseFilter, DelayedCompassCorrectsThePastNotThePresent) {
  // Spin at a known rate: a reading of the heading 4 cycles ago must not pull the present heading back.
  PoseFilterConfig fc;
  fc.initial_heading_rad = 0.0;
  fc.initial_heading_sigma_rad = deg_to_rad(30.0);
  PoseFilter filter(fc);
  TestWorld world({}, {{0, 0}, 0.0}, WorldConfig{0.0, 0.0, {}, false, 0.0, false, 0.0, false, 4}, 3);
  const MotorCommand spin{-0.1, 0.1};
  MotorCommand last;
  for (int t = 0; t < 60; ++t) {
    if (t > 0) world.step(last);
    world.update_sensors();
    filter.step({t, last, false, Vec2{0, 0}, world.compass_rad()});
    last = spin;
  }
  EXPECT_NEAR(wrap_pi(filter.pose().heading_rad - world.truth().heading_rad), 0.0, deg_to_rad(1.0));
}

TEST(PoseFilter, GpsJumpReinitialisesPosition) {
  PoseFilterConfig fc;
  fc.initial_heading_rad = 0.0;
  PoseFilter filter(fc);
  for (int t = 0; t < 10; ++t) filter.step({t, {}, false, Vec2{0, 0}, std::nullopt});
  filter.step({10, {}, false, Vec2{500, 300}, std::nullopt});
  EXPECT_NEAR(filter.pose().position.x, 500.0, 1e-9);
  EXPECT_NEAR(filter.covariance()(0, 0), 0.25, 0.01);
}

TEST(PoseFilter, HeadingFoundFromGpsTrackWithoutCompass) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Pose2 start{{2, 3}, -2.0 + static_cast<double>(seed)};
    TestWorld world({}, start, testing::noisy_world_config(), seed);
    PoseFilter filter;
    MotorCommand last;
    for (int t = 0; t < 120; ++t) {
      if (t > 0) world.step(last);
      world.update_sensors();
      filter.step({t, last, false, world.gps(), std::nullopt});
      last = t < 60 ? MotorCommand{0.12, 0.12} : MotorCommand{0.08, 0.12};
    }
    ASSERT_TRUE(filter.heading_known()) << "seed " << seed;
    EXPECT_LT(std::abs(wrap_pi(filter.pose().heading_rad - world.truth().heading_rad)), deg_to_rad(8.0))
        << "seed " << seed;
  }
}

TEST(PoseFilter, BeatsRawGpsAndGpsDifferenceHeadingOnRandomDrives) {
  std::printf(
      "\n  pose filter, 6 seeded random drives x 770 scored cycles, V22 noise (GPS 0.5, compass 2 deg/4 "
      "late)\n");
  std::printf("  %-34s %10s %10s %10s %12s %12s %8s\n", "configuration", "EKF pos", "raw GPS", "avg GPS",
              "EKF head deg", "GPSdiff deg", "unknown");
  struct Case {
    const char* name;
    RunOptions opt;
  };
  const std::vector<Case> cases = {
      {"compass every 2nd cycle", {2, 4, std::nullopt}},
      {"compass every cycle", {1, 4, std::nullopt}},
      {"compass every 8th cycle", {8, 4, std::nullopt}},
      {"no compass, known start heading", {0, 4, 0.0}},
      {"no compass, no start heading", {0, 4, std::nullopt}},
      {"compass/2, delay ignored (lat 0)", {2, 0, std::nullopt}},
  };
  std::vector<Errors> totals;
  for (const Case& c : cases) {
    Errors total;
    for (std::uint64_t seed = 11; seed <= 16; ++seed) {
      const Errors one = run(seed, c.opt);
      if (c.opt.compass_every == 0 && !c.opt.start_heading_known)
        std::printf("    seed %llu: heading rms %.2f deg, unknown for %d cycles\n",
                    static_cast<unsigned long long>(seed), rad_to_deg(one.rms(one.ekf_head2)), one.unknown);
      total.merge(one);
    }
    std::printf("  %-34s %10.3f %10.3f %10.3f %12.2f %12.2f %8d\n", c.name, total.rms(total.ekf_pos2),
                total.rms(total.gps_pos2), total.rms(total.avg_pos2), rad_to_deg(total.rms(total.ekf_head2)),
                rad_to_deg(total.rms(total.avg_head2)), total.unknown);
    totals.push_back(total);
  }
  for (std::size_t i = 0; i + 1 < totals.size(); ++i) {
    const Errors& t = totals[i];
    EXPECT_LE(t.rms(t.ekf_pos2), 0.5 * t.rms(t.gps_pos2)) << cases[i].name;
    EXPECT_LE(t.rms(t.ekf_pos2), 0.5 * t.rms(t.avg_pos2)) << cases[i].name;
    EXPECT_LE(t.rms(t.ekf_head2), 0.25 * t.rms(t.avg_head2)) << cases[i].name;
  }
  // With the compass, the heading is within a few degrees; ignoring the 4-cycle delay is clearly worse.
  EXPECT_LT(rad_to_deg(totals[0].rms(totals[0].ekf_head2)), 3.0);
  EXPECT_LT(totals[0].rms(totals[0].ekf_head2), totals[5].rms(totals[5].ekf_head2));
}

TEST(GpsAverageEstimator, AveragesAndFindsHeadingOfStraightMotion) {
  GpsAverageEstimator est({5, 0.05});
  for (int i = 0; i < 10; ++i) est.add({0.1 * i, 0.1 * i});
  EXPECT_NEAR(est.position().x, 0.7, 1e-9);
  EXPECT_NEAR(est.heading_rad(), Pi / 4, 1e-9);
}

}  // namespace
}  // namespace tbots::navigation
