// GROUND FOUND (paper section 2): go to the target area location relayed by the teammates (multi-hop).
#include <algorithm>
#include <vector>

#include "tbots/behaviour/modes.hpp"
#include "tbots/behaviour/target_estimate.hpp"
#include "tbots/core/angles.hpp"

namespace tbots::behaviour {
namespace {

class GroundFoundMode final : public ModeBehaviour {
 public:
  explicit GroundFoundMode(const BehaviourConfig& config) : config_(config) {}

  void enter(const Perception& /*p*/) override {
    gave_up_.reset();
    had_goal_ = false;
    approach_.reset();
    sidestep_until_ = 0;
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
      // Teammates inside (the leader at the centre, maybe finished there) take the straight way in: aim for
      // the nearest free spot round the centre instead, on our side.
      if (const auto spot = free_spot(p, target->centre)) {
        d.goal = *spot;
        d.tolerance = config_.hold_tolerance;
        d.note += " to a free spot";
      }
      round_the_rim(p, target->centre, d);
    } else {
      approach_.reset();
    }
    return d;
  }

 private:
  // Spots on a circle of ring_radius round the centre, from our own bearing outwards in 15-degree steps
  // (up to 90 degrees each way): the first one at least a body and a margin from every teammate known on
  // the ground or heard lately. nullopt when no teammate is near the centre (the straight way is free) or
  // every spot is taken.
  [[nodiscard]] std::optional<Vec2> free_spot(const Perception& p, Vec2 centre) const {
    constexpr double Clearance = 1.05;  // a body (1.0) and a margin
    std::vector<Vec2> mates;
    bool centre_taken = false;
    for (int slot = 1; slot <= p.team.config().team_size; ++slot) {
      if (slot == p.own_slot) continue;
      const auto& mate = p.team.teammate(slot);
      if (!mate || (p.now - mate->heard_at > config_.ground_report_fresh && !p.team.on_ground(slot, p.now))) continue;
      mates.push_back(mate->position);
      if (distance(mate->position, centre) < Clearance) centre_taken = true;
    }
    if (!centre_taken) return std::nullopt;
    const double own = angle_of(p.pose.position - centre);
    for (int k = 0; k <= 6; ++k) {
      for (const int sign : {1, -1}) {
        const Vec2 spot = centre + unit(own + sign * k * (Pi / 12.0)) * config_.ring_radius;
        if (std::all_of(mates.begin(), mates.end(), [&](Vec2 m) { return distance(m, spot) >= Clearance; })) {
          return spot;
        }
        if (k == 0) break;
      }
    }
    return std::nullopt;
  }

  // Teammates at the rim can hold a robot just outside for good (each one aims past the others at the
  // centre): after rim_blocked_cycles with no progress, go round the rim for a while and try from there.
  void round_the_rim(const Perception& p, Vec2 centre, Decision& d) {
    if (config_.rim_blocked_cycles == 0) return;
    const double to_centre = distance(p.pose.position, centre);
    if (p.now < sidestep_until_) {
      d.goal = centre + unit(sidestep_angle_) * config_.target_radius;
      d.tolerance = config_.hold_tolerance;
      d.note += ", blocked at the rim: round it";
      return;
    }
    if (!approach_ || to_centre < approach_->best_distance - RimProgress) approach_ = Approach{p.now, to_centre};
    if (p.now - approach_->since <= config_.rim_blocked_cycles) return;
    sidestep_sign_ = -sidestep_sign_;
    sidestep_angle_ = angle_of(p.pose.position - centre) + sidestep_sign_ * RimSidestepRad;
    sidestep_until_ = p.now + RimSidestepCycles;
    approach_.reset();  // a new approach starts after the sidestep
    round_the_rim(p, centre, d);
  }

  static constexpr double RimProgress = 0.05;       // units closer to the centre that count as progress
  static constexpr double RimSidestepRad = 0.7;     // how far round the rim a sidestep goes
  static constexpr Tick RimSidestepCycles = 40;     // how long it goes there

  struct Approach {
    Tick since = 0;             // when the best distance to the centre was last improved
    double best_distance = 0.0;
  };

  BehaviourConfig config_;
  std::optional<Approach> approach_;  // the final approach's progress; nullopt outside it
  Tick sidestep_until_ = 0;
  int sidestep_sign_ = 1;
  double sidestep_angle_ = 0.0;
  std::optional<std::string> gave_up_;
  bool had_goal_ = false;
  Vec2 last_goal_;
};

}  // namespace

std::unique_ptr<ModeBehaviour> make_ground_found_mode(const BehaviourConfig& config) {
  return std::make_unique<GroundFoundMode>(config);
}

}  // namespace tbots::behaviour
