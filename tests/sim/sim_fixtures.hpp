#pragma once
// Small hand-built labs and noise-free parameters for the simulator unit tests.
#include <stdexcept>
#include <string>
#include <vector>

#include "tbots/sim/world.hpp"

namespace tbots::sim::testing {

/// Axis-aligned rectangle wall x0..x1 * y0..y1.
inline Wall rect(double x0, double y0, double x1, double y1, double height = 3.0) {
  return Wall{height, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

/// 28 x 14 lab without walls, beacons or targets.
inline Lab empty_lab(double width = 28.0, double height = 14.0) {
  Lab lab;
  lab.name = "test";
  lab.width = width;
  lab.height = height;
  return lab;
}

/// Every noise 0, every latency 0, nothing requestable (all sensors in every frame).
inline SimParameters exact_parameters() {
  SimParameters p;
  p.compass_noise = p.beacon_noise = p.obstacle_noise = p.motors_noise = 0.0;
  p.gps_lin_noise = p.gps_dir_noise = 0.0;
  p.obstacle_requestable = p.beacon_requestable = p.ground_requestable = p.compass_requestable = false;
  p.collision_requestable = false;
  p.beacon_latency = p.compass_latency = 0;
  return p;
}

inline Grid grid_of(std::vector<GridPosition> positions) {
  return Grid{std::move(positions)};
}

/// Registers robots at slots 1..n (names r1..rn); asserts success.
inline void register_all(World& world, int n) {
  for (int s = 1; s <= n; ++s) {
    std::string name = "r";  // (operator+ on a literal trips a GCC 12 -Wrestrict false positive)
    name += std::to_string(s);
    const auto slot = world.register_robot(name, s);
    if (!slot.ok() || *slot != s) throw std::runtime_error("registration failed");
  }
}

/// Registers n robots, steps once (Ready -> Stopped), starts and steps once more (-> Running, time 0).
inline void register_and_start(World& world, int n) {
  register_all(world, n);
  world.step();
  world.start();
  world.step();
}

inline RobotCommand drive(double left, double right) {
  RobotCommand c;
  c.left = left;
  c.right = right;
  return c;
}

}  // namespace tbots::sim::testing
