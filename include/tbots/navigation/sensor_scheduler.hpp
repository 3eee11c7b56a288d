#pragma once
// Which requestable sensors to ask for in this cycle's Actions (PROTOCOL.md 6.7: in V22 IR, beacon, compass
// and ground are only sent when requested, at most NRequestsPerCycle of them). Each need gives a sensor a
// desired period; every cycle the sensors with the largest (cycles since last request) / period are chosen,
// so a tight budget rotates fairly and nothing needed starves. Pure and deterministic.
#include <array>
#include <string>
#include <vector>

#include "tbots/core/result.hpp"

namespace tbots::navigation {

enum class Sensor { Ir0, Ir1, Ir2, Ir3, Beacon, Compass, Ground };
inline constexpr int NumSensors = 7;

/// What the current mode needs this cycle (several may hold).
struct SensorNeeds {
  bool driving = false;             ///< moving forward: obstacles ahead (IR0 every cycle, IR1/IR2 often)
  bool following_boundary = false;  ///< all four IR every cycle
  bool searching_beacon = false;    ///< the beacon sensor
  bool near_target = false;         ///< the ground sensor
  bool heading_uncertain = false;   ///< the compass often
};

struct SensorSchedulerConfig {
  int requests_per_cycle = 4;  ///< NRequestsPerCycle
  int beacon_index = 0;        ///< requested as "Beacon<index>"
  // Desired periods in cycles (0 = not needed) per need.
  int driving_front_period = 1;
  int driving_side_period = 2;
  int driving_back_period = 6;
  int following_period = 1;
  int beacon_period = 2;
  int ground_period = 2;
  int compass_uncertain_period = 1;
  int compass_background_period = 10;  ///< always, to bound heading drift; 0 = never unless uncertain
  /// requests_per_cycle >= 0, beacon_index >= 0, periods >= 0.
  [[nodiscard]] Status validate() const;
};

/// The wire name of a sensor request ("IRSensor0", "Beacon0", "Compass", "Ground").
std::string wire_name(Sensor sensor, int beacon_index = 0);

class SensorScheduler {
 public:
  /// Precondition: config.validate() is ok.
  explicit SensorScheduler(SensorSchedulerConfig config = {});
  /// Choose this cycle's requests (at most requests_per_cycle wire names); one call per cycle.
  std::vector<std::string> choose(const SensorNeeds& needs);
  /// The same choice as sensors (for tests and logs); also advances the cycle.
  std::vector<Sensor> choose_sensors(const SensorNeeds& needs);
  [[nodiscard]] const SensorSchedulerConfig& config() const { return config_; }

 private:
  [[nodiscard]] std::array<int, NumSensors> periods(const SensorNeeds& needs) const;

  SensorSchedulerConfig config_;
  long long cycle_ = 0;
  std::array<long long, NumSensors> last_{};  // cycle of the last request; -1 = never
};

}  // namespace tbots::navigation
