#pragma once
// The operational modes of the paper (QUEST, BEACON FOUND, GROUND FOUND, GROUND ACCESS, plus DONE) as
// objects with enter / step / exit. A mode reads a Perception (a read-only value for this cycle) and
// returns a Decision; it never touches sockets, the navigator or the team state directly.
#include <array>
#include <optional>
#include <string>

#include "tbots/behaviour/arena_frame.hpp"
#include "tbots/behaviour/behaviour_config.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/navigation/nav_types.hpp"
#include "tbots/navigation/tangent_bug.hpp"
#include "tbots/team/team_knowledge.hpp"

namespace tbots::behaviour {

using Mode = team::TeamMode;

/// "Quest", "BeaconFound", "GroundFound", "GroundAccess", "Done".
const char* to_string(Mode mode);

/// Everything a mode may look at in one cycle.
struct Perception {
  Tick now = 0;
  int own_slot = 1;
  bool running = false;                 ///< the simulation runs (Buttons Start On)
  navigation::Pose2 pose;               ///< filtered, GPS frame
  std::optional<int> ground;            ///< this cycle's ground reading, if requested
  int ground_streak = 0;                ///< consecutive Ground = 0 readings up to now
  bool returning_led = false;           ///< the simulator switched ReturningLed on: the team is all in
  bool visiting_led = false;            ///< our VisitingLed is on (we are Waiting)
  std::optional<team::Bearing> sighting;  ///< own beacon sighting made this cycle (delay-corrected)
  navigation::NavStatus nav_status = navigation::NavStatus::Running;  ///< last go-to-point outcome
  bool following_boundary = false;      ///< the go-to-point is following an obstacle boundary
  std::string nav_reason;
  const team::TeamKnowledge& team;
  const ArenaFrame& arena;
  bool goal_unreachable = false;        ///< the last plan, made for this goal, proved it unreachable
};

/// How the robot should move this cycle.
enum class Motion {
  Stop,   ///< motors 0
  GoTo,   ///< go-to-point with obstacle avoidance (Tangent Bug) towards goal
  Track,  ///< direct, slow point tracking (inside the crowded target area: no boundary following)
};

struct Decision {
  Motion motion = Motion::Stop;
  Vec2 goal;                        ///< GPS frame
  double max_power = 0.15;          ///< cap on the wheel powers
  double tolerance = 0.4;           ///< goal reached within this (units)
  bool want_beacon = false;         ///< sensor needs, for the scheduler
  bool want_ground = false;
  bool want_compass = false;
  bool visiting_led = false;
  bool end_led = false;
  /// Per axis (x, y): the arena frame's border hint there is wrong (ArenaFrame::refute_hint): QUEST found a
  /// key point enclosed by mapped walls and beyond everything the team has seen on that axis.
  std::array<bool, 2> refute_frame{};
  std::string note;                 ///< what the mode is doing (logs)
};

class ModeBehaviour {
 public:
  virtual ~ModeBehaviour() = default;
  /// Called when the machine enters this mode (after the previous mode's exit).
  virtual void enter(const Perception& p) = 0;
  /// One cycle in this mode.
  virtual Decision step(const Perception& p) = 0;
  /// Called when the machine leaves this mode.
  virtual void exit(const Perception& p) = 0;
  /// Set when the mode cannot go on (e.g. NoPath): the reason; the transition function decides what next.
  [[nodiscard]] virtual std::optional<std::string> gave_up() const = 0;
};

}  // namespace tbots::behaviour
