// GROUND ACCESS (paper section 2): the first robot in is the leader and goes to the centre; the others hold
// a spot on a ring around it, making space for those still outside. VisitingLed (which turns a robot
// outside target 0 into Finished under the cooperative rules) is lit only when well inside.
#include <vector>

#include "tbots/behaviour/modes.hpp"
#include "tbots/behaviour/ring.hpp"
#include "tbots/behaviour/target_estimate.hpp"

namespace tbots::behaviour {
namespace {

class GroundAccessMode final : public ModeBehaviour {
 public:
  explicit GroundAccessMode(const BehaviourConfig& config) : config_(config) {
    ring_.clear_angle_rad = config.space_clear_angle_rad;
  }

  void enter(const Perception& p) override {
    entered_at_ = p.now;
    ring_angle_.reset();
    last_sighting_.reset();
  }
  void exit(const Perception& /*p*/) override {}
  [[nodiscard]] std::optional<std::string> gave_up() const override { return std::nullopt; }

  Decision step(const Perception& p) override {
    Decision d;
    d.want_ground = true;
    d.want_beacon = (p.now % 3) == 0;  // keep refining the centre
    d.max_power = config_.access_speed;
    d.motion = Motion::Track;
    d.tolerance = config_.hold_tolerance;
    const auto target = estimate_target(p.team, config_);
    const Vec2 centre = target ? target->centre : p.pose.position;
    const bool leader = p.team.leader() == p.own_slot || !p.team.leader();
    const bool outside_now = p.ground && *p.ground != 0;
    if (p.sighting) last_sighting_ = p.sighting;
    if (leader && target && !target->from_beacon && last_sighting_) {
      // The centre from ground fixes alone is where we came in, at the area's edge: home on the beacon
      // (at the centre of the contest mazes) along our latest sighting instead. The goal lies a few hold
      // tolerances ahead, so that the Stop below never holds the leader before it gets there.
      d.goal = last_sighting_->from + unit(last_sighting_->dir_rad) * (4.0 * config_.hold_tolerance);
      d.note = "leader: along the beacon bearing (centre from ground fixes only)";
    } else if (leader || outside_now) {
      d.goal = centre;
      d.note = leader ? "leader: to the centre" : "ground lost: back towards the centre";
    } else {
      const double own_angle = angle_of(p.pose.position - centre);
      if (!ring_angle_) ring_angle_ = own_angle;
      *ring_angle_ = ring_angle_step(*ring_angle_, followers(p, centre), waiting(p, centre), ring_);
      *ring_angle_ = keep_spot_near(*ring_angle_, own_angle, ring_.max_lead_rad);
      d.goal = centre + unit(*ring_angle_) * config_.ring_radius;
      d.note = "follower: holding a ring spot";
    }
    if (distance(p.pose.position, d.goal) < config_.hold_tolerance) d.motion = Motion::Stop;
    const bool inside_now = p.ground && *p.ground == 0;
    const bool deep = distance(p.pose.position, centre) <= config_.visit_max_centre_distance &&
                      p.ground_streak >= config_.visit_ground_streak;
    const bool settled = p.ground_streak >= 4 * config_.visit_ground_streak + 4;
    if (inside_now && (deep || settled)) visited_ = true;
    d.visiting_led = visited_;
    return d;
  }

 private:
  [[nodiscard]] std::vector<double> followers(const Perception& p, Vec2 centre) const {
    std::vector<double> angles;
    for (int slot = 1; slot <= p.team.config().team_size; ++slot) {
      if (slot == p.own_slot || !p.team.on_ground(slot, p.now)) continue;
      const auto& mate = p.team.teammate(slot);
      if (!mate || p.now - mate->heard_at > config_.ground_report_fresh) continue;
      if (distance(mate->position, centre) < 0.5) continue;  // the leader at the centre takes no ring angle
      angles.push_back(angle_of(mate->position - centre));
    }
    return angles;
  }

  [[nodiscard]] std::vector<double> waiting(const Perception& p, Vec2 centre) const {
    std::vector<double> angles;
    for (int slot = 1; slot <= p.team.config().team_size; ++slot) {
      if (slot == p.own_slot || p.team.on_ground(slot, p.now)) continue;
      const auto& mate = p.team.teammate(slot);
      if (!mate || p.now - mate->heard_at > config_.ground_report_fresh) continue;
      if (distance(mate->position, centre) > config_.blocked_distance) continue;
      angles.push_back(angle_of(mate->position - centre));
    }
    return angles;
  }

  BehaviourConfig config_;
  RingConfig ring_;
  Tick entered_at_ = 0;
  std::optional<double> ring_angle_;
  std::optional<team::Bearing> last_sighting_;
  bool visited_ = false;
};

}  // namespace

std::unique_ptr<ModeBehaviour> make_ground_access_mode(const BehaviourConfig& config) {
  return std::make_unique<GroundAccessMode>(config);
}

}  // namespace tbots::behaviour
