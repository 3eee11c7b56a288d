#include "tbots/sim_server/translate.hpp"

#include <cmath>

#include "tbots/core/angles.hpp"

namespace tbots::sim_server {

double sanitize_motor(double power) {
  if (std::isnan(power)) return 0.0;
  if (std::isinf(power)) return power > 0.0 ? sim::MaxMotorPower : -sim::MaxMotorPower;
  return power;
}

sim::RobotCommand to_robot_command(const protocol::Actions& actions) {
  sim::RobotCommand c;
  if (actions.left_motor) c.left = sanitize_motor(*actions.left_motor);
  if (actions.right_motor) c.right = sanitize_motor(*actions.right_motor);
  c.end_led = actions.end_led;
  c.returning_led = actions.returning_led;
  c.visiting_led = actions.visiting_led;
  c.sensor_requests = actions.sensor_requests;
  c.say = actions.say;
  return c;
}

protocol::Measures to_measures(const sim::SensorFrame& frame) {
  protocol::Measures m;
  m.time = frame.time;
  m.collision = frame.collision;
  if (frame.compass_deg) m.compass_deg = static_cast<double>(*frame.compass_deg);
  m.ground = frame.ground;
  m.ir = frame.ir;
  m.beacons.reserve(frame.beacons.size());
  for (const sim::BeaconFrame& b : frame.beacons) {
    protocol::BeaconReading r;
    r.id = b.id;
    if (b.value_deg) r.value_deg = static_cast<double>(*b.value_deg);
    m.beacons.push_back(r);
  }
  if (frame.gps) m.gps = protocol::Gps{frame.gps->x, frame.gps->y, std::nullopt};
  m.messages.reserve(frame.messages.size());
  for (const sim::HeardMessage& h : frame.messages) m.messages.push_back(protocol::HeardMessage{h.from, h.text});
  if (frame.score) {
    const sim::ScoreReport& s = *frame.score;
    m.score = protocol::ScoreReport{s.score, s.arrival_time, s.returning_time, s.collisions, s.collision,
                                    s.visited_mask};
  }
  m.leds = protocol::Leds{frame.leds.end, frame.leds.returning, frame.leds.visiting};
  m.buttons = protocol::Buttons{frame.buttons.start, frame.buttons.stop};
  return m;
}

protocol::RobotStatus to_viewer_status(const sim::RobotStatus& status, Tick time, sim::RobotState state) {
  protocol::RobotStatus v;
  v.name = status.name;
  v.id = status.slot;
  v.time = time;
  v.score = status.score.score;
  v.arrival_time = status.score.arrival_time;
  v.returning_time = status.score.returning_time;
  v.collisions = status.score.collisions;
  v.collision = status.score.collision;
  v.visited_mask = status.score.visited_mask;
  v.state = sim::to_string(state);
  v.x = status.pose.position.x;
  v.y = status.pose.position.y;
  v.dir_deg = rad_to_deg(status.pose.heading_rad);
  return v;
}

bool inside_target(const Lab& lab, std::size_t index, Vec2 centre) {
  if (index >= lab.targets.size()) return false;
  const Target& t = lab.targets[index];
  return distance(centre, t.position) <= t.radius - sim::RobotRadius;
}

int true_ground(const Lab& lab, Vec2 centre) {
  int ground = -1;
  for (std::size_t t = 0; t < lab.targets.size(); ++t) {
    if (inside_target(lab, t, centre)) ground = static_cast<int>(t);
  }
  return ground;
}

}  // namespace tbots::sim_server
