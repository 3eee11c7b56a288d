#include "tbots/navigation/sensor_scheduler.hpp"

#include <algorithm>
#include <array>
#include <cassert>

namespace tbots::navigation {
namespace {

// Tie order when two sensors are equally due: safety first (front IR), then heading, then the rest.
constexpr std::array<Sensor, NumSensors> Priority = {
    Sensor::Ir0, Sensor::Compass, Sensor::Ir1, Sensor::Ir2, Sensor::Beacon, Sensor::Ground, Sensor::Ir3};

constexpr std::size_t index(Sensor s) {
  return static_cast<std::size_t>(s);
}

int min_period(int a, int b) {
  if (a == 0) return b;
  if (b == 0) return a;
  return std::min(a, b);
}

}  // namespace

std::string wire_name(Sensor sensor, int beacon_index) {
  switch (sensor) {
    case Sensor::Ir0:
      return "IRSensor0";
    case Sensor::Ir1:
      return "IRSensor1";
    case Sensor::Ir2:
      return "IRSensor2";
    case Sensor::Ir3:
      return "IRSensor3";
    case Sensor::Beacon:
      return "Beacon" + std::to_string(beacon_index);
    case Sensor::Compass:
      return "Compass";
    case Sensor::Ground:
      return "Ground";
  }
  return "";
}

Status SensorSchedulerConfig::validate() const {
  if (requests_per_cycle < 0) return Error{"SensorSchedulerConfig", "requests_per_cycle must be >= 0"};
  if (beacon_index < 0) return Error{"SensorSchedulerConfig", "beacon_index must be >= 0"};
  for (const int p : {driving_front_period, driving_side_period, driving_back_period, following_period,
                      beacon_period, ground_period, compass_uncertain_period, compass_background_period}) {
    if (p < 0) return Error{"SensorSchedulerConfig", "periods must be >= 0"};
  }
  return ok_status();
}

SensorScheduler::SensorScheduler(SensorSchedulerConfig config) : config_(config) {
  assert(config_.validate().ok() && "SensorSchedulerConfig invalid");
  last_.fill(-1);
}

std::array<int, NumSensors> SensorScheduler::periods(const SensorNeeds& needs) const {
  std::array<int, NumSensors> p{};
  if (needs.driving) {
    p[index(Sensor::Ir0)] = min_period(p[index(Sensor::Ir0)], config_.driving_front_period);
    p[index(Sensor::Ir1)] = min_period(p[index(Sensor::Ir1)], config_.driving_side_period);
    p[index(Sensor::Ir2)] = min_period(p[index(Sensor::Ir2)], config_.driving_side_period);
    p[index(Sensor::Ir3)] = min_period(p[index(Sensor::Ir3)], config_.driving_back_period);
  }
  if (needs.following_boundary) {
    for (const Sensor s : {Sensor::Ir0, Sensor::Ir1, Sensor::Ir2, Sensor::Ir3})
      p[index(s)] = min_period(p[index(s)], config_.following_period);
  }
  if (needs.searching_beacon) p[index(Sensor::Beacon)] = config_.beacon_period;
  if (needs.near_target) p[index(Sensor::Ground)] = config_.ground_period;
  p[index(Sensor::Compass)] = min_period(config_.compass_background_period,
                                         needs.heading_uncertain ? config_.compass_uncertain_period : 0);
  return p;
}

std::vector<Sensor> SensorScheduler::choose_sensors(const SensorNeeds& needs) {
  const std::array<int, NumSensors> p = periods(needs);
  struct Candidate {
    Sensor sensor;
    double urgency;
    int rank;
  };
  // A few candidates, every cycle: a fixed array and an insertion sort (stable, as the order needs) instead
  // of a vector and std::stable_sort's buffer.
  std::array<Candidate, NumSensors> candidates{};
  std::size_t count = 0;
  const auto before = [](const Candidate& a, const Candidate& b) {
    return a.urgency != b.urgency ? a.urgency > b.urgency : a.rank < b.rank;
  };
  for (int rank = 0; rank < NumSensors; ++rank) {
    const Sensor s = Priority[static_cast<std::size_t>(rank)];
    const int period = p[index(s)];
    if (period == 0) continue;
    // Never requested: maximally due. Otherwise cycles waited per desired period.
    const long long last = last_[index(s)];
    const double urgency = last < 0 ? 1e9 : static_cast<double>(cycle_ - last) / period;
    std::size_t at = count++;
    for (; at > 0 && before(Candidate{s, urgency, rank}, candidates[at - 1]); --at) {
      candidates[at] = candidates[at - 1];
    }
    candidates[at] = {s, urgency, rank};
  }
  const std::size_t n = std::min(count, static_cast<std::size_t>(config_.requests_per_cycle));
  std::vector<Sensor> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(candidates[i].sensor);
    last_[index(candidates[i].sensor)] = cycle_;
  }
  ++cycle_;
  return out;
}

std::vector<std::string> SensorScheduler::choose(const SensorNeeds& needs) {
  const std::vector<Sensor> chosen = choose_sensors(needs);
  std::vector<std::string> names;
  names.reserve(chosen.size());
  for (const Sensor s : chosen) names.push_back(wire_name(s, config_.beacon_index));
  return names;
}

}  // namespace tbots::navigation
