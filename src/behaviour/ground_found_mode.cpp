// GROUND FOUND (paper section 2): go to the target area location relayed by the teammates (multi-hop).
#include "tbots/behaviour/modes.hpp"
#include "tbots/behaviour/target_estimate.hpp"

namespace tbots::behaviour {
namespace {

class GroundFoundMode final : public ModeBehaviour {
 public:
  explicit GroundFoundMode(const BehaviourConfig& config) : config_(config) {}

  void enter(const Perception& /*p*/) override {
    gave_up_.reset();
    had_goal_ = false;
  }
  void exit(const Perception& /*p*/) override {}
  [[nodiscard]] std::optional<std::string> gave_up() const override { return gave_up_; }

  Decision step(const Perception& p) override {
    Decision d;
    d.want_ground = true;
    const auto target = estimate_target(p.team, config_);
    if (!target) {
      gave_up_ = "target location no longer known";
      return d;
    }
    if (p.nav_status == navigation::NavStatus::NoPath && had_goal_ && distance(target->centre, last_goal_) < 1.0) {
      gave_up_ = "no path: " + p.nav_reason;
    }
    had_goal_ = true;
    last_goal_ = target->centre;
    d.motion = Motion::GoTo;
    d.goal = target->centre;
    d.tolerance = 0.3;
    d.note = target->from_beacon ? "to the target centre (beacon)" : "to the target centre (ground fixes)";
    // Close to the area the obstacles are mostly teammates waiting inside: boundary following around them
    // would lead away; drive straight in slowly and let them make space.
    if (distance(p.pose.position, target->centre) < config_.target_radius + config_.approach_margin) {
      d.motion = Motion::Track;
      d.max_power = config_.approach_speed;
      d.note += ", final approach";
    }
    return d;
  }

 private:
  BehaviourConfig config_;
  std::optional<std::string> gave_up_;
  bool had_goal_ = false;
  Vec2 last_goal_;
};

}  // namespace

std::unique_ptr<ModeBehaviour> make_ground_found_mode(const BehaviourConfig& config) {
  return std::make_unique<GroundFoundMode>(config);
}

}  // namespace tbots::behaviour
