// GROUND ACCESS (paper section 2): the first robot in is the leader and goes to the centre; the others hold
// a spot on a ring around it, making space for those still outside. VisitingLed (which turns a robot
// outside target 0 into Finished under the cooperative rules) is lit only when well inside, standing still.
#include <string>
#include <vector>

#include "tbots/behaviour/ground_fixes.hpp"
#include "tbots/behaviour/modes.hpp"
#include "tbots/behaviour/ring.hpp"
#include "tbots/behaviour/target_estimate.hpp"

namespace tbots::behaviour {
namespace {

class GroundAccessMode final : public ModeBehaviour {
 public:
  explicit GroundAccessMode(const BehaviourConfig& config)
      : config_(config), fixes_(GroundFixesConfig{.inside_radius = config.target_radius - BodyRadius}) {
    ring_.clear_angle_rad = config.space_clear_angle_rad;
  }

  void enter(const Perception& p) override {
    entered_at_ = p.now;
    ring_angle_.reset();
    last_sighting_.reset();
    errand_.reset();
    still_for_visit_ = 0;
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
    if (target) record_ground_fixes(p, target->centre);
    const Vec2 centre = target ? fixes_.correct(target->centre) : p.pose.position;
    const bool leader = p.team.leader() == p.own_slot || !p.team.leader();
    // The latest reading holds between readings (Ground is not requested every cycle): a robot on the rim
    // that took the cycles without a reading for "inside" alternated between two goals and stood still.
    const bool outside_now = p.ground ? *p.ground != 0 : p.ground_streak == 0;
    if (p.sighting) last_sighting_ = p.sighting;
    if (target && messenger_errand(p, centre, leader, d)) {
      d.visiting_led = visited_;
      return d;
    }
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
    if (!visited_ && inside_now && (deep || settled)) {
      // Stand still first: the simulator judges VisitingLed after the next move, and a robot that lights it
      // while driving out over the rim (its estimate inside, pushed by teammates) is Finished outside for
      // good, and the team with it.
      d.motion = Motion::Stop;
      d.note += ", standing still to record the visit";
      if (++still_for_visit_ > VisitStillCycles) visited_ = true;
    } else if (!visited_) {
      still_for_visit_ = 0;
    }
    d.visiting_led = visited_;
    return d;
  }

 private:
  // Own readings and those of teammates in GROUND ACCESS heard this cycle (they read the ground every cycle
  // or two, and move slowly), near the area: the others say nothing about its centre.
  void record_ground_fixes(const Perception& p, Vec2 estimate) {
    const auto record = [&](Vec2 at, bool inside) {
      if (distance(at, estimate) < config_.target_radius + 1.0) fixes_.add(at, inside);
    };
    if (p.ground) record(p.pose.position, *p.ground == 0);
    for (int slot = 1; slot <= p.team.config().team_size; ++slot) {
      if (slot == p.own_slot) continue;
      const team::TeammateInfo* mate = p.team.heard_within(slot, p.now, 1);
      if (mate != nullptr && mate->mode == team::TeamMode::GroundAccess) {
        record(mate->position, mate->on_ground);
      }
    }
  }

  [[nodiscard]] std::vector<double> followers(const Perception& p, Vec2 centre) const {
    std::vector<double> angles;
    for (int slot = 1; slot <= p.team.config().team_size; ++slot) {
      if (!p.team.on_ground(slot, p.now)) continue;
      const team::TeammateInfo* mate = p.team.heard_within(slot, p.now, config_.ground_report_fresh);
      if (mate == nullptr) continue;
      if (distance(mate->position, centre) < 0.5) continue;  // the leader at the centre takes no ring angle
      angles.push_back(angle_of(mate->position - centre));
    }
    return angles;
  }

  [[nodiscard]] std::vector<double> waiting(const Perception& p, Vec2 centre) const {
    std::vector<double> angles;
    for (int slot = 1; slot <= p.team.config().team_size; ++slot) {
      if (p.team.on_ground(slot, p.now)) continue;
      const team::TeammateInfo* mate = p.team.heard_within(slot, p.now, config_.ground_report_fresh);
      if (mate == nullptr) continue;
      if (distance(mate->position, centre) > config_.blocked_distance) continue;
      angles.push_back(angle_of(mate->position - centre));
    }
    return angles;
  }

  // The messenger (a substate): a teammate that does not know the target may be out of radio range of
  // everyone who does for hundreds of cycles, touring key points far away. One follower whose visit is
  // recorded goes out and tells it: to where it was last heard, else round the key points, and back once the
  // teammate is known to know (or after messenger_max_cycles). Its visit stays recorded while it is out
  // (a Waiting robot may move); the team condition needs it back inside. True while it is out.
  bool messenger_errand(const Perception& p, Vec2 centre, bool leader, Decision& d) {
    if (config_.messenger_wait_cycles == 0) return false;
    const bool inside_now = p.ground && *p.ground == 0;
    if (!errand_) {
      const std::optional<int> unaware = unaware_teammate(p);
      if (!visited_ || !inside_now || !unaware || p.now - entered_at_ < config_.messenger_wait_cycles ||
          !(leader ? alone_inside(p) : lowest_follower(p))) {
        return false;
      }
      errand_ = Errand{*unaware, p.now, false, 0, p.now};
    }
    if (!errand_->back && (knows_ground(p, errand_->slot) || gone(p, errand_->slot) ||
                           p.now - errand_->since > config_.messenger_max_cycles)) {
      errand_->back = true;
    }
    d.motion = Motion::GoTo;
    d.max_power = 0.15;
    d.tolerance = 0.3;
    d.want_ground = true;
    if (errand_->back) {
      if (inside_now && distance(p.pose.position, centre) < config_.ring_radius + 0.3) {
        errand_.reset();
        entered_at_ = p.now;  // a new wait before any further errand
        return false;
      }
      d.goal = centre;
      d.note = "messenger: back to the area";
      return true;
    }
    const auto& mate = p.team.teammate(errand_->slot);
    if (mate && p.now - mate->heard_at <= MessengerFreshCycles) {
      d.goal = mate->position;
      d.note = "messenger: to robot " + std::to_string(errand_->slot) + " where it was heard";
      return true;
    }
    const auto key_point = [&](std::size_t k) {
      return p.arena.to_gps(config_.key_point_lab(static_cast<int>(k % config_.key_points.size()) + 1));
    };
    if (distance(p.pose.position, key_point(errand_->key)) < config_.key_point_reached ||
        p.now - errand_->key_since > config_.key_point_timeout) {
      ++errand_->key;
      errand_->key_since = p.now;
    }
    d.goal = key_point(errand_->key);
    d.note = "messenger: looking for robot " + std::to_string(errand_->slot) + " at key point " +
             std::to_string(errand_->key % config_.key_points.size() + 1);
    return true;
  }

  // The first teammate not known to know the target area, of those not taken as gone (news within
  // absent_teammate_cycles; a slot nobody has heard of is not in the match).
  [[nodiscard]] std::optional<int> unaware_teammate(const Perception& p) const {
    for (int slot = 1; slot <= p.team.config().team_size; ++slot) {
      if (slot != p.own_slot && !knows_ground(p, slot) && !gone(p, slot)) return slot;
    }
    return std::nullopt;
  }

  [[nodiscard]] static bool knows_ground(const Perception& p, int slot) {
    return ((p.team.knows_ground_mask() >> (slot - 1)) & 1U) != 0;
  }

  [[nodiscard]] bool gone(const Perception& p, int slot) const {
    const std::optional<Tick> news = p.team.last_news_at(slot);
    return !news || (config_.absent_teammate_cycles > 0 && p.now - *news > config_.absent_teammate_cycles);
  }

  // No lower slot heard lately in GROUND ACCESS but the leader: one messenger for the team.
  [[nodiscard]] bool lowest_follower(const Perception& p) const {
    return !teammate_in_area(p, p.own_slot, p.team.leader());
  }

  // No teammate heard lately in GROUND ACCESS: the leader may go itself.
  [[nodiscard]] bool alone_inside(const Perception& p) const {
    return !teammate_in_area(p, p.team.config().team_size + 1, std::nullopt);
  }

  // A teammate below slot `below`, other than `except`, heard lately in GROUND ACCESS.
  [[nodiscard]] bool teammate_in_area(const Perception& p, int below, std::optional<int> except) const {
    for (int slot = 1; slot < below; ++slot) {
      if (slot == except) continue;
      const team::TeammateInfo* mate = p.team.heard_within(slot, p.now, config_.ground_report_fresh);
      if (mate != nullptr && mate->mode == team::TeamMode::GroundAccess) return true;
    }
    return false;
  }

  static constexpr Tick MessengerFreshCycles = 300;  // a teammate heard this recently is looked for there
  static constexpr double BodyRadius = 0.5;  // the ground sensor reads the area when the body is inside

  struct Errand {
    int slot = 1;   // the teammate to tell
    Tick since = 0;
    bool back = false;
    std::size_t key = 0;  // key point index while it is not heard of
    Tick key_since = 0;
  };

  BehaviourConfig config_;
  std::optional<Errand> errand_;
  RingConfig ring_;
  GroundFixes fixes_;
  Tick entered_at_ = 0;
  std::optional<double> ring_angle_;
  std::optional<team::Bearing> last_sighting_;
  /// Cycles of Stop before VisitingLed: the motors' low-pass halves the speed each cycle, so the move the
  /// simulator makes before judging the LED is 1/32 of the speed at the first Stop (two cycles, 1/16, let a
  /// robot 0.004 inside the rim drift out and be Finished there: 2013 m1 seed 98).
  static constexpr int VisitStillCycles = 3;
  bool visited_ = false;
  int still_for_visit_ = 0;  ///< cycles stopped so far to record the visit
};

}  // namespace

std::unique_ptr<ModeBehaviour> make_ground_access_mode(const BehaviourConfig& config) {
  return std::make_unique<GroundAccessMode>(config);
}

}  // namespace tbots::behaviour
