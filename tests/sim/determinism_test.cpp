// The same seed gives the same trace; another seed another one (DESIGN.md: determinism is tested).
#include <gtest/gtest.h>

#include "sim/sim_fixtures.hpp"

namespace tbots::sim {
namespace {

using namespace testing;

/// 300 cycles of three robots that drive, request sensors and talk; `on_frame` is given to every step.
std::uint64_t run(std::uint64_t seed, SimParameters params = {}, const World::FrameSink& on_frame = {}) {
  Lab lab = empty_lab();
  lab.walls.push_back(rect(10, 5, 11, 9));
  lab.beacons.push_back(Beacon{{20, 7}, 2.0});
  lab.targets.push_back(Target{{20, 7}, 2.0});
  World w(lab, grid_of({{{3, 7}, 0}, {{3, 4}, 0}, {{3, 10}, 0}}), params, seed);  // V22 noise by default
  register_and_start(w, 3);
  for (int t = 0; t < 300; ++t) {
    for (int s = 1; s <= 3; ++s) {
      RobotCommand c = drive(0.1 + 0.01 * s, 0.12 - 0.005 * ((t / 20) % 3));
      c.sensor_requests = {"IRSensor0", "Compass", "Beacon0", "Ground"};
      if (t % 10 == 0) {
        std::string text = "r";
        text += std::to_string(s);
        text += " at ";
        text += std::to_string(t);
        c.say = text;
      }
      w.set_command(s, c);
    }
    w.step(on_frame);
  }
  return w.trace_hash();
}

TEST(Determinism, SameSeedSameTraceHash) {
  EXPECT_EQ(run(42), run(42));
}

TEST(Determinism, DifferentSeedDifferentTraceHash) {
  EXPECT_NE(run(42), run(43));
}

// A server sends each Measures from the frame sink, while the step still works on the other robots.
TEST(Determinism, TheFrameSinkGetsEveryFrameInSlotOrderAndChangesNothing) {
  SimParameters lossy;
  lossy.message_loss = 0.3;  // the speakers' radio streams are drawn frame by frame
  lossy.message_latency = 1;
  lossy.score_sensor = true;
  std::vector<int> slots;
  std::vector<SensorFrame> frames;
  const std::uint64_t with_sink = run(42, lossy, [&](int slot, const SensorFrame& frame) {
    slots.push_back(slot);
    frames.push_back(frame);
  });
  EXPECT_EQ(with_sink, run(42, lossy));
  ASSERT_EQ(slots.size(), 3U * 300U);
  for (std::size_t i = 0; i < slots.size(); ++i) EXPECT_EQ(slots[i], static_cast<int>(i % 3) + 1) << i;
  EXPECT_EQ(frames.back().time, 300);

  // The frames are those frame(slot) shows after the step.
  Lab lab = empty_lab();
  lab.beacons.push_back(Beacon{{20, 7}, 2.0});
  World w(lab, grid_of({{{3, 7}, 0}, {{3, 4}, 0}}), lossy, 5);
  register_and_start(w, 2);
  for (int t = 0; t < 20; ++t) {
    std::vector<SensorFrame> got;
    for (int s = 1; s <= 2; ++s) {
      RobotCommand c = drive(0.1, 0.1);
      c.say = "hello";
      w.set_command(s, c);
    }
    w.step([&](int, const SensorFrame& frame) { got.push_back(frame); });
    ASSERT_EQ(got.size(), 2U);
    EXPECT_EQ(got[0], *w.frame(1));
    EXPECT_EQ(got[1], *w.frame(2));
  }
}

TEST(Determinism, NoiseFreeRunDoesNotDependOnTheSeedExceptGpsOffset) {
  const auto noise_free = [](std::uint64_t seed) {
    WorldOptions o;
    o.gps_offset = OfficialGpsOffset;
    World w(empty_lab(), grid_of({{{3, 7}, 0}}), exact_parameters(), seed, o);
    register_and_start(w, 1);
    w.set_command(1, drive(0.1, 0.15));
    for (int i = 0; i < 50; ++i) w.step();
    return w.trace_hash();
  };
  EXPECT_EQ(noise_free(1), noise_free(2));
}

}  // namespace
}  // namespace tbots::sim
