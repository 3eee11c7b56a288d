#pragma once
// The simulator's Parameters (PROTOCOL.md 1.4): the Reply's Parameters element and the --param file.
// Defaults are the V22 (2014 cooperative release) built-in values. Fields after "extensions" are ours.
#include <optional>
#include <string>

#include "tbots/core/network_faults.hpp"
#include "tbots/core/result.hpp"

namespace tbots {

enum class Rules { Cooperative, Competitive };

struct SimParameters {
  int sim_time = 1800;   ///< cycles; 0 = untimed
  int cycle_time = 50;   ///< ms
  int key_time = 1350;   ///< cycles (cooperative score)
  double compass_noise = 2.0;    ///< std-dev, degrees
  double beacon_noise = 2.0;     ///< std-dev, degrees
  double obstacle_noise = 0.1;   ///< std-dev, IR value units
  double motors_noise = 1.5;     ///< std-dev, percent
  bool gps = true;
  double gps_lin_noise = 0.5;    ///< std-dev, units per axis
  double gps_dir_noise = 5.0;    ///< std-dev, degrees
  std::optional<bool> beacon_sensor;   ///< CUR only (absent in V22 replies)
  std::optional<bool> compass_sensor;  ///< CUR only
  bool score_sensor = false;
  bool show_actions = true;
  int n_beacons = 1;             ///< written only; the lab decides
  int n_requests_per_cycle = 4;
  bool obstacle_requestable = true;
  bool beacon_requestable = true;
  bool ground_requestable = true;
  bool compass_requestable = true;
  bool collision_requestable = false;
  int obstacle_latency = 0;      ///< cycles
  int beacon_latency = 4;
  int ground_latency = 0;
  int compass_latency = 4;
  int collision_latency = 0;
  double beacon_aperture = 3.141593;  ///< radians, half-angle
  int return_time_penalty = 25;
  int arrival_time_penalty = 100;
  int collision_wall_penalty = 2;
  int collision_robot_penalty = 2;
  int target_reward = 100;
  int home_reward = 100;
  std::optional<std::string> lab;   ///< path, if a lab file was loaded
  std::optional<std::string> grid;  ///< path, if a grid file was loaded

  // extensions (not in the official simulator; default off; documented in the README)
  Rules rules = Rules::Cooperative;
  double beacon_range = 5.0;            ///< V22 hard-coded limit; CUR has none (1e10)
  double message_loss = 0.0;            ///< probability that one delivery of a Say is lost
  int message_latency = 0;              ///< extra cycles before a Say is delivered
  int message_bytes_per_cycle = 0;      ///< per-speaker budget of delivered characters; 0 = unlimited
  NetworkFaults network_faults;         ///< injected by the server (tbots-sim), not by the world

  /// Ranges: times >= 0, noises >= 0, latencies in [0, 100], requests >= 0, aperture in [0, pi], loss in [0,1];
  /// network_faults.validate().
  [[nodiscard]] Status validate() const;
};

}  // namespace tbots
