#include "protocol/parameters_xml.hpp"

#include <algorithm>
#include <climits>
#include <vector>

#include "protocol/number_format.hpp"

namespace tbots::protocol::detail {
namespace {

enum class InReply { Required, Optional, Never };

struct Field {
  const char* name;
  InReply in_reply = InReply::Required;
  const char* file_alias = nullptr;  ///< the spelling the official parameter reader uses, if different
  const char* yes_text = "On";       ///< for booleans
  const char* no_text = "Off";
};

// One table for both directions of reading; the writer keeps the official line layout by hand.
template <typename Visitor>
void visit_fields(Visitor&& v) {
  v(Field{"SimTime"}, &SimParameters::sim_time);
  v(Field{"CycleTime"}, &SimParameters::cycle_time);
  v(Field{"CompassNoise"}, &SimParameters::compass_noise);
  v(Field{"BeaconNoise"}, &SimParameters::beacon_noise);
  v(Field{"ObstacleNoise"}, &SimParameters::obstacle_noise);
  v(Field{"MotorsNoise"}, &SimParameters::motors_noise);
  v(Field{"KeyTime"}, &SimParameters::key_time);
  v(Field{"GPS"}, &SimParameters::gps);
  v(Field{"GPSLinNoise"}, &SimParameters::gps_lin_noise);
  v(Field{"GPSDirNoise"}, &SimParameters::gps_dir_noise);
  v(Field{"BeaconSensor", InReply::Optional}, &SimParameters::beacon_sensor);
  v(Field{"CompassSensor", InReply::Optional}, &SimParameters::compass_sensor);
  v(Field{"ScoreSensor"}, &SimParameters::score_sensor);
  v(Field{"ShowActions", InReply::Required, nullptr, "True", "False"}, &SimParameters::show_actions);
  v(Field{"NBeacons"}, &SimParameters::n_beacons);
  v(Field{"NRequestsPerCycle"}, &SimParameters::n_requests_per_cycle);
  v(Field{"ObstacleRequestable"}, &SimParameters::obstacle_requestable);
  v(Field{"BeaconRequestable"}, &SimParameters::beacon_requestable);
  v(Field{"GroundRequestable"}, &SimParameters::ground_requestable);
  v(Field{"CompassRequestable"}, &SimParameters::compass_requestable);
  v(Field{"CollisionRequestable"}, &SimParameters::collision_requestable);
  v(Field{"ObstacleLatency"}, &SimParameters::obstacle_latency);
  v(Field{"BeaconLatency"}, &SimParameters::beacon_latency);
  v(Field{"GroundLatency"}, &SimParameters::ground_latency);
  v(Field{"CompassLatency"}, &SimParameters::compass_latency);
  v(Field{"CollisionLatency", InReply::Required, "collisionLatency"}, &SimParameters::collision_latency);
  v(Field{"BeaconAperture"}, &SimParameters::beacon_aperture);
  v(Field{"ReturnTimePenalty"}, &SimParameters::return_time_penalty);
  v(Field{"ArrivalTimePenalty"}, &SimParameters::arrival_time_penalty);
  v(Field{"CollisionWallPenalty"}, &SimParameters::collision_wall_penalty);
  v(Field{"CollisionRobotPenalty"}, &SimParameters::collision_robot_penalty);
  v(Field{"TargetReward"}, &SimParameters::target_reward);
  v(Field{"HomeReward"}, &SimParameters::home_reward);
  v(Field{"Lab", InReply::Optional}, &SimParameters::lab);
  v(Field{"Grid", InReply::Optional}, &SimParameters::grid);
  // Extensions: parameter files only (never in a Reply, whose bytes must stay the official ones).
  v(Field{"Rules", InReply::Never}, &SimParameters::rules);
  v(Field{"BeaconRange", InReply::Never}, &SimParameters::beacon_range);
  v(Field{"MessageLoss", InReply::Never}, &SimParameters::message_loss);
  v(Field{"MessageLatency", InReply::Never}, &SimParameters::message_latency);
  v(Field{"MessageBytesPerCycle", InReply::Never}, &SimParameters::message_bytes_per_cycle);
  v(Field{"MeasuresLoss", InReply::Never}, &NetworkFaults::measures_loss);
  v(Field{"MeasuresDuplicate", InReply::Never}, &NetworkFaults::measures_duplicate);
  v(Field{"ActionsLoss", InReply::Never}, &NetworkFaults::actions_loss);
  v(Field{"ActionsDuplicate", InReply::Never}, &NetworkFaults::actions_duplicate);
  v(Field{"ActionsDelay", InReply::Never}, &NetworkFaults::actions_delay);
}

class Reader {
 public:
  Reader(pugi::xml_node node, ParametersDialect dialect, const Locator& locator, SimParameters& p)
      : node_(node), dialect_(dialect), locator_(locator), p_(p) {}

  [[nodiscard]] const Status& status() const { return status_; }

  template <typename T>
  void operator()(const Field& f, T SimParameters::*m) {
    read_into(f, p_.*m);
  }
  template <typename T>
  void operator()(const Field& f, T NetworkFaults::*m) {
    read_into(f, p_.network_faults.*m);
  }

 private:
  void read_into(const Field& f, int& target) {
    read(f, [&](pugi::xml_node n, const char* name) -> Status {
      auto v = required_integer(n, name, INT_MIN, INT_MAX, locator_);
      if (!v.ok()) return v.error();
      target = static_cast<int>(*v);
      return ok_status();
    });
  }
  void read_into(const Field& f, double& target) {
    read(f, [&](pugi::xml_node n, const char* name) -> Status {
      auto v = required_number(n, name, locator_);
      if (!v.ok()) return v.error();
      target = *v;
      return ok_status();
    });
  }
  void read_into(const Field& f, bool& target) { read_flag(f, target); }
  void read_into(const Field& f, std::optional<bool>& target) { read_flag(f, target); }
  template <typename Flag>
  void read_flag(const Field& f, Flag& target) {
    read(f, [&](pugi::xml_node n, const char* name) -> Status {
      auto v = required_flag(n, name, f.yes_text, f.no_text, locator_);
      if (!v.ok()) return v.error();
      target = *v;
      return ok_status();
    });
  }
  void read_into(const Field& f, std::optional<std::string>& target) {
    read(f, [&](pugi::xml_node n, const char* name) -> Status {
      target = std::string(n.attribute(name).value());
      return ok_status();
    });
  }
  void read_into(const Field& f, Rules& target) {
    read(f, [&](pugi::xml_node n, const char* name) -> Status {
      auto v = required_flag(n, name, "Cooperative", "Competitive", locator_);
      if (!v.ok()) return v.error();
      target = *v ? Rules::Cooperative : Rules::Competitive;
      return ok_status();
    });
  }

  template <typename Apply>
  void read(const Field& f, Apply&& apply) {
    if (!status_.ok()) return;
    if (dialect_ == ParametersDialect::Reply) {
      if (f.in_reply == InReply::Never) return;
      if (!node_.attribute(f.name)) {
        if (f.in_reply == InReply::Required) status_ = locator_.error(node_, f.name, "missing attribute");
        return;
      }
      status_ = apply(node_, f.name);
      return;
    }
    const bool has_name = static_cast<bool>(node_.attribute(f.name));
    const bool has_alias = f.file_alias != nullptr && node_.attribute(f.file_alias);
    if (has_name && has_alias) {
      status_ = locator_.error(node_, f.name, std::string("given twice (also as ") + f.file_alias + ")");
      return;
    }
    if (has_name) status_ = apply(node_, f.name);
    if (has_alias) status_ = apply(node_, f.file_alias);
  }

  pugi::xml_node node_;
  ParametersDialect dialect_;
  const Locator& locator_;
  SimParameters& p_;
  Status status_ = ok_status();
};

Status check_known_attributes(pugi::xml_node node, const Locator& locator) {
  std::vector<std::string_view> known;
  visit_fields([&](const Field& f, auto) {
    known.emplace_back(f.name);
    if (f.file_alias != nullptr) known.emplace_back(f.file_alias);
  });
  for (pugi::xml_attribute a : node.attributes()) {
    const std::string_view name = a.name();
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    // Several official sample files use it; the official reader ignores it, which silently keeps the default.
    if (name == "RequestsPerCycle") {
      return locator.error(node, name, "unknown attribute (did you mean NRequestsPerCycle?)");
    }
    return locator.error(node, name, "unknown attribute");
  }
  return ok_status();
}

const char* on_off(bool v) {
  return v ? "On" : "Off";
}

std::string attr(const char* name, const std::string& value) {
  return std::string(name) + "=\"" + value + "\"";
}

}  // namespace

Status read_parameters(pugi::xml_node node, ParametersDialect dialect, const Locator& locator,
                       SimParameters& p) {
  if (dialect == ParametersDialect::File) {
    Status known = check_known_attributes(node, locator);
    if (!known.ok()) return known;
  }
  Reader reader(node, dialect, locator, p);
  visit_fields(reader);
  return reader.status();
}

std::string write_parameters(const SimParameters& p) {
  const auto g = [](double v) { return format_g(v); };
  const auto i = [](long long v) { return std::to_string(v); };
  std::string s;
  s += "<Parameters " + attr("SimTime", i(p.sim_time)) + " " + attr("CycleTime", i(p.cycle_time)) + "\n";
  s += "\t\t" + attr("CompassNoise", g(p.compass_noise)) + " " + attr("BeaconNoise", g(p.beacon_noise)) +
       " " + attr("ObstacleNoise", g(p.obstacle_noise)) + "\n";
  s += "\t\t" + attr("MotorsNoise", g(p.motors_noise)) + " " + attr("KeyTime", i(p.key_time)) + "\n";
  s += "\t\t" + attr("GPS", on_off(p.gps)) + " " + attr("GPSLinNoise", g(p.gps_lin_noise)) + " " +
       attr("GPSDirNoise", g(p.gps_dir_noise)) + " \n";
  // The two switches exist only in the current (2022) release; the 2014 release has no such lines.
  if (p.beacon_sensor) s += "\t\t" + attr("BeaconSensor", on_off(*p.beacon_sensor)) + " \n";
  if (p.compass_sensor) s += "\t\t" + attr("CompassSensor", on_off(*p.compass_sensor)) + " \n";
  s += "\t\t" + attr("ScoreSensor", on_off(p.score_sensor)) + " " +
       attr("ShowActions", p.show_actions ? "True" : "False") + " " + attr("NBeacons", i(p.n_beacons)) +
       " \n";
  s += "\t\t" + attr("NRequestsPerCycle", i(p.n_requests_per_cycle)) + " \n";
  s += "\t\t" + attr("ObstacleRequestable", on_off(p.obstacle_requestable)) + " " +
       attr("BeaconRequestable", on_off(p.beacon_requestable)) + " \n";
  s += "\t\t" + attr("GroundRequestable", on_off(p.ground_requestable)) + " " +
       attr("CompassRequestable", on_off(p.compass_requestable)) + "\n";
  s += "\t\t" + attr("CollisionRequestable", on_off(p.collision_requestable)) + "\n";
  s += "\t\t" + attr("ObstacleLatency", i(p.obstacle_latency)) + " " +
       attr("BeaconLatency", i(p.beacon_latency)) + " \n";
  s += "\t\t" + attr("GroundLatency", i(p.ground_latency)) + " " +
       attr("CompassLatency", i(p.compass_latency)) + "\n";
  s += "\t\t" + attr("CollisionLatency", i(p.collision_latency)) + "\n";
  s += "\t\t" + attr("BeaconAperture", format_f(p.beacon_aperture)) + "\n";
  s += "\t\t" + attr("ReturnTimePenalty", i(p.return_time_penalty)) + " " +
       attr("ArrivalTimePenalty", i(p.arrival_time_penalty)) + " \n";
  s += "\t\t" + attr("CollisionWallPenalty", i(p.collision_wall_penalty)) + " " +
       attr("CollisionRobotPenalty", i(p.collision_robot_penalty)) + " \n";
  s += "\t\t" + attr("TargetReward", i(p.target_reward)) + " " + attr("HomeReward", i(p.home_reward)) + "\n";
  if (p.lab) s += "\t\t" + attr("Lab", escape_attribute(*p.lab)) + "\n";
  if (p.grid) s += "\t\t" + attr("Grid", escape_attribute(*p.grid)) + "\n";
  s += "/>\n";
  return s;
}

}  // namespace tbots::protocol::detail
