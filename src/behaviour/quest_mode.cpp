// QUEST (paper section 2): tour the six key points 1-2-5-6-3-2-5-4-1, each robot from its own start index,
// skipping the key points the team has already been near.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "tbots/behaviour/modes.hpp"
#include "tbots/behaviour/start_assignment.hpp"
#include "tbots/behaviour/team_trail.hpp"

namespace tbots::behaviour {
namespace {

class QuestMode final : public ModeBehaviour {
 public:
  QuestMode(const BehaviourConfig& config, int own_slot)
      : config_(config),
        index_(static_cast<std::size_t>(config.quest_start_index[static_cast<std::size_t>(own_slot - 1) %
                                                                 config.quest_start_index.size()]) %
               config.quest_sequence.size()),
        own_slot_(own_slot) {}

  void enter(const Perception& p) override {
    since_ = p.now;
    still_since_ = p.now;
    still_at_ = p.pose.position;
    unreachable_cycles_ = 0;
  }
  void exit(const Perception& /*p*/) override {}
  [[nodiscard]] std::optional<std::string> gave_up() const override { return std::nullopt; }

  Decision step(const Perception& p) override {
    Decision d;
    d.want_beacon = true;
    if (!p.running) {
      d.note = "waiting for the start";
      since_ = p.now;
      still_since_ = p.now;
      return d;
    }
    if (!started_at_) started_at_ = p.now;
    const Tick running_for = p.now - *started_at_;
    if (config_.quest_start_by_position && !start_assigned_) {
      if (assign_start(p, running_for)) {
        had_goal_ = false;  // the first key point is chosen again (the trail may cover it)
        start_key_point(p);
      }
      start_assigned_ = start_assigned_ || running_for >= StartAssignCycles;
    }
    if (running_for < static_cast<Tick>(own_slot_ - 1) * config_.start_stagger_cycles) {
      d.note = "staggered start";
      since_ = p.now;
      still_since_ = p.now;
      return d;
    }
    const double explore =
        running_for >= config_.key_point_explore_late_after ? config_.key_point_explore_late : config_.key_point_explore;
    record_trail(p);
    // The first key point, and each next one, skips those the team has been near; a key point already on
    // the way is kept (the way there sweeps ground the trail does not).
    bool covered = !had_goal_ && skip_covered(p, explore);
    if (covered) start_key_point(p);
    Vec2 goal = key_point_gps(p, explore);
    const bool reached = distance(p.pose.position, goal) < config_.key_point_reached;
    // The planner proves a key point outside the mapped walls (the frame estimate put it beyond the border,
    // or in a closed room): the rest of the tour is worth more than the timeout.
    unreachable_cycles_ = p.goal_unreachable ? unreachable_cycles_ + 1 : 0;
    const bool enclosed = config_.key_point_unreachable_cycles > 0 &&
                          unreachable_cycles_ >= config_.key_point_unreachable_cycles;
    const bool same_goal = had_goal_ && distance(goal, last_goal_) < 1.0;
    const bool blocked = (p.nav_status == navigation::NavStatus::NoPath || enclosed) && same_goal;
    if (enclosed && same_goal) d.refute_frame = enclosed_beyond(p, goal);
    follow_cycles_ = p.following_boundary ? follow_cycles_ + 1 : follow_cycles_;
    const bool timed_out = p.now - since_ > config_.key_point_timeout || follow_cycles_ > config_.key_point_follow_limit;
    const bool jammed = jammed_with_teammate(p);
    if (reached || blocked || timed_out || jammed) {
      if (config_.quest_away_from_start && !direction_chosen_) choose_direction(p, explore);
      advance();
      covered = skip_covered(p, explore);
      start_key_point(p);
      goal = key_point_gps(p, explore);
    }
    had_goal_ = true;
    last_goal_ = goal;
    d.motion = Motion::GoTo;
    d.goal = goal;
    d.tolerance = config_.key_point_reached * 0.8;
    d.max_power = running_for < config_.slow_start_cycles ? config_.start_speed : 0.15;
    d.note = "key point " + std::to_string(config_.quest_sequence[index_]) +
             (reached     ? " (previous reached)"
              : covered   ? " (the team has been near the previous)"
              : blocked   ? " (previous unreachable)"
              : timed_out ? " (previous timed out)"
              : jammed    ? " (jammed with a teammate on the way to the previous)"
                          : "");
    return d;
  }

 private:
  // The key point now proved enclosed, if a border hint places it on an axis and it lies more than a unit
  // beyond everything the team has seen there: once two key points are so beyond the same side, the hint is
  // refuted (per axis). A wall taken for a border put them beyond the opposite one: 2013 m2 seeds 371, 754,
  // 1357, a long inner wall of the serpentine east of the start became the east border, the key points fell
  // west of the real west border, and the team spent the match at that wall. One key point is not enough: a
  // map whose phantom walls close a passage encloses one with the right frame too (2013 m2 seed 8).
  std::array<bool, 2> enclosed_beyond(const Perception& p, Vec2 goal) {
    std::array<bool, 2> refute{};
    const std::optional<Extent> seen = p.arena.team_extent();
    if (!seen) return refute;
    const int key_point = config_.quest_sequence[index_];
    for (std::size_t axis = 0; axis < 2; ++axis) {
      if (!p.arena.hinted(static_cast<int>(axis))) continue;
      const double at = axis == 0 ? goal.x : goal.y;
      const double low = axis == 0 ? seen->min.x : seen->min.y;
      const double high = axis == 0 ? seen->max.x : seen->max.y;
      if (at >= low - KeyPointBeyond && at <= high + KeyPointBeyond) continue;
      auto& beyond = enclosed_beyond_[axis * 2 + (at < low ? 0 : 1)];
      if (std::find(beyond.begin(), beyond.end(), key_point) == beyond.end()) beyond.push_back(key_point);
      if (beyond.size() >= 2) {
        refute[axis] = true;
        enclosed_beyond_[axis * 2].clear();
        enclosed_beyond_[axis * 2 + 1].clear();
      }
    }
    return refute;
  }
  static constexpr double KeyPointBeyond = 1.0;

  // The start index by where the team stands, from the positions its messages of one cycle carry (this
  // robot's as it said them): every robot that hears the whole team computes it from the same numbers, so
  // they agree. One that does not (the team spread over more than the radio's range) shares out start
  // indices among the part it hears, a cycle later than the whole team's would come
  // (quest_start_among_heard): its configured index sent it where its slot stands on other grids (2013 m1
  // mirrored east to west: three robots to key point 6, beyond the east border). They are the whole team's,
  // around where the team is known to be (quest_start_part_from_team), or else the part's own.
  bool assign_start(const Perception& p, Tick running_for) {
    const int n = p.team.config().team_size;
    std::optional<Tick> at;  // the last cycle whose message anybody was heard from
    for (int slot = 1; slot <= n; ++slot) {
      const auto& mate = p.team.teammate(slot);
      if (slot != own_slot_ && mate && (!at || mate->heard_at > *at)) at = mate->heard_at;
    }
    const std::optional<Vec2> own = at ? p.team.said_position(*at) : std::nullopt;
    if (!own) return false;
    std::vector<int> slots;
    std::vector<Vec2> starts;
    std::size_t own_at = 0;  // the own slot's place in slots (always there)
    for (int slot = 1; slot <= n; ++slot) {
      const auto& mate = p.team.teammate(slot);
      if (slot == own_slot_) {
        own_at = slots.size();
        slots.push_back(slot);
        starts.push_back(*own);
      } else if (mate && mate->heard_at == *at) {
        slots.push_back(slot);
        starts.push_back(mate->position);
      }
    }
    const bool whole_team = static_cast<int>(slots.size()) == n;
    if (!whole_team && !(config_.quest_start_among_heard && running_for >= HeardPartAfter)) return false;
    const std::vector<int> indices =
        whole_team || !config_.quest_start_part_from_team
            ? start_indices_by_position(starts, slots, config_)
            : start_indices_from_team(starts, slots, n, p.arena.team_extent(), config_);
    if (indices.size() != starts.size()) return false;
    start_assigned_ = true;
    Vec2 sum;
    for (const Vec2 v : starts) sum += v;
    start_centroid_ = sum * (1.0 / static_cast<double>(starts.size()));
    index_ = static_cast<std::size_t>(indices[own_at]);
    return true;
  }

  // Not moving for key_point_jam_cycles with a teammate close by: two robots that want to pass each other in
  // a narrow passage can wait for each other for good (2013 m2's serpentine).
  bool jammed_with_teammate(const Perception& p) {
    if (distance(p.pose.position, still_at_) > JamRadius) {
      still_at_ = p.pose.position;
      still_since_ = p.now;
    }
    if (config_.key_point_jam_cycles <= 0 || p.now - still_since_ < config_.key_point_jam_cycles) {
      return false;
    }
    for (int slot = 1; slot <= p.team.config().team_size; ++slot) {
      const team::TeammateInfo* mate = p.team.heard_within(slot, p.now, FreshTeammate);
      if (mate != nullptr && distance(mate->position, p.pose.position) < JamTeammateDistance) {
        return true;
      }
    }
    return false;
  }

  // The next key point of the tour. The tour is a closed path (1-...-1): its last point is its first, so
  // going round it the two are one visit (a second pass on an unreachable point 1 would cost another
  // key_point_timeout).
  void advance() { index_ = next_index(index_, backwards_); }
  [[nodiscard]] std::size_t next_index(std::size_t from, bool backwards) const {
    const std::size_t n = config_.quest_sequence.size();
    const std::size_t step = backwards ? n - 1 : 1;
    std::size_t next = (from + step) % n;
    if (config_.quest_sequence[next] == config_.quest_sequence[from]) next = (next + step) % n;
    return next;
  }

  // Leaving its first key point, the robot tours on the way whose next key point lies clearly farther from
  // where the team started: the sequence has a handedness that suits some mazes and not their mirror
  // images (the robot in the middle of the bottom row went on towards the start in half of them).
  void choose_direction(const Perception& p, double explore) {
    direction_chosen_ = true;
    if (!start_centroid_) return;
    const double forward = distance(key_point_gps(p, explore, next_index(index_, false)), *start_centroid_);
    const double backward = distance(key_point_gps(p, explore, next_index(index_, true)), *start_centroid_);
    backwards_ = backward > forward + AwayMargin;
  }

  // A new key point: its timeout, boundary-following limit, unreachable count and jam watch start again.
  void start_key_point(const Perception& p) {
    since_ = p.now;
    follow_cycles_ = 0;
    unreachable_cycles_ = 0;
    still_since_ = p.now;
    still_at_ = p.pose.position;
  }

  // Where the team is: this robot and the teammates heard this cycle.
  void record_trail(const Perception& p) {
    if (config_.key_point_covered <= 0.0) return;
    trail_.record(p.pose.position);
    for (int slot = 1; slot <= p.team.config().team_size; ++slot) {
      if (const auto* mate = p.team.heard_within(slot, p.now, FreshTeammate)) trail_.record(mate->position);
    }
  }

  // Moves on from key points the team has been near (the beacon would have been seen from there; the tour
  // visits points 2 and 5 twice, and teammates pass others' points). True if the key point changed. When the
  // team has been near every point, the trail starts again: a wall hid the beacon, or the frame put the points
  // elsewhere, and another round is the answer.
  bool skip_covered(const Perception& p, double explore) {
    if (config_.key_point_covered <= 0.0) return false;
    const std::size_t first = index_;
    for (std::size_t k = 0; k < config_.quest_sequence.size(); ++k) {
      if (!trail_.near(key_point_gps(p, explore), config_.key_point_covered)) return index_ != first;
      advance();
    }
    trail_.clear();
    index_ = first;
    return false;
  }

  static constexpr Tick StartAssignCycles = 10;
  // A part of the team is shared out only this many cycles into the run: a message lost in the first one
  // would otherwise make a robot that hears the whole team settle for a part of it.
  static constexpr Tick HeardPartAfter = 2;
  static constexpr double AwayMargin = 3.0;  // units
  static constexpr double JamRadius = 0.5;
  static constexpr double JamTeammateDistance = 1.5;
  static constexpr Tick FreshTeammate = 3;

  [[nodiscard]] Vec2 key_point_gps(const Perception& p, double explore) const {
    return key_point_gps(p, explore, index_);
  }
  [[nodiscard]] Vec2 key_point_gps(const Perception& p, double explore, std::size_t index) const {
    const int number = config_.quest_sequence[index];
    const Vec2 fraction = config_.key_points[static_cast<std::size_t>(number - 1)];
    const Vec2 estimate = p.arena.to_gps(config_.key_point_lab(number));
    // The middle estimate of an unsure frame puts the far key points at the edge of what the team has seen
    // (a wall there keeps them on this side for good): push each one outwards on its own side.
    const Vec2 unsure = p.arena.offset_uncertainty();
    const auto side = [](double f) { return f > 0.5 ? 1.0 : f < 0.5 ? -1.0 : 0.0; };
    return estimate + Vec2{side(fraction.x) * std::min(unsure.x, explore),
                           side(fraction.y) * std::min(unsure.y, explore)};
  }

  BehaviourConfig config_;
  TeamTrail trail_;
  std::size_t index_;
  int own_slot_;
  Tick since_ = 0;
  int follow_cycles_ = 0;
  int unreachable_cycles_ = 0;  // consecutive cycles the planner has proved the key point enclosed
  // Per axis and side (x low, x high, y low, y high): the key points found enclosed beyond what was seen.
  std::array<std::vector<int>, 4> enclosed_beyond_;
  std::optional<Tick> started_at_;
  bool start_assigned_ = false;
  std::optional<Vec2> start_centroid_;  // GPS frame, from the start assignment's positions
  bool direction_chosen_ = false;
  bool backwards_ = false;  // the tour goes down the sequence
  bool had_goal_ = false;
  Vec2 last_goal_;
  Vec2 still_at_;  // where the robot has stayed within JamRadius since still_since_
  Tick still_since_ = 0;
};

}  // namespace

std::unique_ptr<ModeBehaviour> make_quest_mode(const BehaviourConfig& config, int own_slot) {
  return std::make_unique<QuestMode>(config, own_slot);
}

}  // namespace tbots::behaviour
