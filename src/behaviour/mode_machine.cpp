#include "tbots/behaviour/mode_machine.hpp"

#include <algorithm>
#include <cassert>

#include "tbots/behaviour/absent_teammates.hpp"
#include "tbots/behaviour/modes.hpp"
#include "tbots/behaviour/target_estimate.hpp"

namespace tbots::behaviour {
namespace {
// Cycles on the ground but not deep inside after which a robot may still finish for an absent teammate.
constexpr int ShallowCyclesToFinish = 100;
}  // namespace

ModeMachine::ModeMachine(const BehaviourConfig& config, int own_slot) : config_(config) {
  assert(config.validate().ok() && "ModeMachine needs a valid BehaviourConfig");
  modes_[static_cast<std::size_t>(Mode::Quest)] = make_quest_mode(config, own_slot);
  modes_[static_cast<std::size_t>(Mode::BeaconFound)] = make_beacon_found_mode(config);
  modes_[static_cast<std::size_t>(Mode::GroundFound)] = make_ground_found_mode(config);
  modes_[static_cast<std::size_t>(Mode::GroundAccess)] = make_ground_access_mode(config);
  modes_[static_cast<std::size_t>(Mode::Done)] = make_done_mode();
}

TransitionFacts ModeMachine::facts(const Perception& p, bool deep) const {
  TransitionFacts f;
  f.returning_led = p.returning_led;
  f.on_ground = p.ground && *p.ground == 0;
  const auto target = estimate_target(p.team, config_);
  f.ground_known = target.has_value();
  f.beacon_known = !p.team.sightings().empty();
  const auto gave_up = modes_[static_cast<std::size_t>(mode_)]->gave_up();
  f.gave_up = gave_up.has_value();
  f.gave_up_reason = gave_up.value_or("");
  f.beacon_found_cooling = p.now - beacon_gave_up_at_ < config_.fallback_cooldown;
  f.ground_found_cooling = p.now - ground_gave_up_at_ < config_.fallback_cooldown;
  // Finishing freezes the robot where it is: only well inside, so that a teammate that was only out of range
  // can still complete the team condition around it. The last one in may find the deep places taken by
  // teammates that have finished (and no longer move): after ShallowCyclesToFinish on the ground its body is
  // inside all the same (the ground sensor's test).
  const bool settled = deep || (shallow_since_ && p.now - *shallow_since_ >= ShallowCyclesToFinish);
  f.in_but_teammate_gone =
      p.visiting_led && settled && teammate_gone_while_others_in(p.team, p.now, config_.absent_teammate_cycles);
  return f;
}

bool ModeMachine::deep_inside(const Perception& p) const {
  // Near the centre (as for VisitingLed) or holding its ring spot: a follower there is where it would wait
  // anyway (the ring is where the others make space).
  if (!p.ground || *p.ground != 0 || p.ground_streak < config_.visit_ground_streak) return false;
  const auto target = estimate_target(p.team, config_);
  const double deep_distance =
      std::max(config_.visit_max_centre_distance, config_.ring_radius + 2.0 * config_.hold_tolerance);
  return target && distance(p.pose.position, target->centre) <= deep_distance;
}

Decision ModeMachine::step(const Perception& p) {
  if (!entered_) {
    current().enter(p);
    entered_ = true;
  }
  const bool deep = deep_inside(p);
  // The ground is not read every cycle: a cycle without a reading changes nothing.
  if (p.ground) {
    if (*p.ground != 0 || deep) {
      shallow_since_.reset();
    } else if (!shallow_since_) {
      shallow_since_ = p.now;
    }
  }
  // A chain such as Quest -> GroundFound -> GroundAccess may happen in one cycle; each mode at most once.
  for (int hop = 0; hop < team::TeamModeCount; ++hop) {
    const TransitionFacts f = facts(p, deep);
    const Transition t = next_mode(mode_, f);
    if (t.next == mode_) break;
    if (f.gave_up && mode_ == Mode::BeaconFound) beacon_gave_up_at_ = p.now;
    if (f.gave_up && mode_ == Mode::GroundFound) ground_gave_up_at_ = p.now;
    log_.push_back({p.now, mode_, t.next, t.reason});
    current().exit(p);
    mode_ = t.next;
    current().enter(p);
  }
  return current().step(p);
}

}  // namespace tbots::behaviour
