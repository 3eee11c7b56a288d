// BEACON FOUND (paper section 2): goal = (x_bcn + dist cos d_bcn, y_bcn + dist sin d_bcn), refined by every
// new sighting; with sightings from several places the triangulated beacon is the goal.
#include "tbots/behaviour/modes.hpp"
#include "tbots/behaviour/target_estimate.hpp"

namespace tbots::behaviour {
namespace {

class BeaconFoundMode final : public ModeBehaviour {
 public:
  explicit BeaconFoundMode(const BehaviourConfig& config) : config_(config) {}

  void enter(const Perception& p) override {
    gave_up_.reset();
    last_fresh_ = p.now;
    had_goal_ = false;
  }
  void exit(const Perception& /*p*/) override {}
  [[nodiscard]] std::optional<std::string> gave_up() const override { return gave_up_; }

  Decision step(const Perception& p) override {
    Decision d;
    d.want_beacon = true;
    d.want_ground = true;
    if (p.sighting) last_fresh_ = p.now;
    std::optional<Vec2> goal;
    if (const auto beacon = trusted_beacon(p.team)) {
      goal = *beacon;
      d.note = "to the triangulated beacon";
    } else if (const auto sightings = p.team.sightings(); !sightings.empty()) {
      const auto& s = sightings.front();
      goal = s.position + unit(s.dir_rad) * config_.beacon_goal_distance;
      d.note = "along the freshest sighting";
    }
    if (!goal) {
      gave_up_ = "no sighting known";
      return d;
    }
    if (p.nav_status == navigation::NavStatus::NoPath && had_goal_ && distance(*goal, last_goal_) < 1.0) {
      gave_up_ = "no path: " + p.nav_reason;
    }
    if (p.now - last_fresh_ > config_.beacon_lost_timeout) gave_up_ = "no fresh sighting for a long time";
    had_goal_ = true;
    last_goal_ = *goal;
    d.motion = Motion::GoTo;
    d.goal = *goal;
    d.tolerance = 0.5;
    return d;
  }

 private:
  BehaviourConfig config_;
  std::optional<std::string> gave_up_;
  Tick last_fresh_ = 0;
  bool had_goal_ = false;
  Vec2 last_goal_;
};

}  // namespace

std::unique_ptr<ModeBehaviour> make_beacon_found_mode(const BehaviourConfig& config) {
  return std::make_unique<BeaconFoundMode>(config);
}

}  // namespace tbots::behaviour
