#pragma once
// Tunables of the team behaviour (the paper's modes). Aggregate with defaults + validate(); the agent
// reads overrides from its config file (config/tbot.conf).
#include <array>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/vec2.hpp"

namespace tbots::behaviour {

struct BehaviourConfig {
  Vec2 arena_size{28.0, 14.0};  ///< every contest maze is 28 x 14
  /// The six QUEST key points as fractions of the arena (Figure 2 of the paper: a 3 x 2 arrangement,
  /// 1 2 3 on the top row, 4 5 6 on the bottom row): the cells' centres, 1/6 and 5/6 to four digits as
  /// config/tbot.conf writes them, so that the built-in defaults and the shipped file run the same matches.
  std::array<Vec2, 6> key_points{{{0.1667, 0.75}, {0.5, 0.75}, {0.8333, 0.75},
                                  {0.1667, 0.25}, {0.5, 0.25}, {0.8333, 0.25}}};
  std::vector<int> quest_sequence{1, 2, 5, 6, 3, 2, 5, 4, 1};  ///< key point numbers, toured cyclically
  /// Per slot 1..9: index into the sequence. Slots 1-5 start at five different key points (1, 5, 3, 6, 4;
  /// the sixth, 2, is the next stop of two of them): the beacon is seen only within 5 units, so the first
  /// tour should spread the team (the earlier 0 2 4 6 1 sent two robots to key point 5 and none to 4 or 6).
  std::array<int, 9> quest_start_index{0, 2, 4, 3, 7, 1, 5, 6, 0};
  /// The same start indices shared out by where the robots stand (start_assignment.hpp) once every
  /// teammate's first message is heard (within the first StartAssignCycles of the run), not by slot.
  bool quest_start_by_position = true;
  /// A robot that does not hear the whole team in one cycle (spread over more than the radio's range) shares
  /// out the start indices of the robots it hears among them, two cycles into the run, instead of keeping its
  /// configured one (session 29: the 14 official mazes mirrored east to west 2.49 -> 2.39 x the oracle).
  bool quest_start_among_heard = true;
  /// ... from the whole team's start indices, around where the team is known to be (start_indices_from_team),
  /// instead of from the part's own (session 41: 2014 m1 mirrored north to south 2.57 -> 2.26 x the oracle).
  bool quest_start_part_from_team = true;
  /// Leaving its first key point, a robot tours on down the sequence instead of up it when that next key
  /// point lies clearly (3 units) farther from the team's start (needs quest_start_by_position's positions).
  bool quest_away_from_start = true;
  double key_point_reached = 3.0;        ///< units: a key point this close counts as visited
  /// units: when a robot in QUEST chooses its next key point, it skips those the team has already come this
  /// close to (itself, or a teammate as heard), as if visited; one already on the way is kept; when the team
  /// has been near all of them a new round starts (0 = never)
  double key_point_covered = 4.0;
  int key_point_timeout = 400;           ///< cycles spent on one key point before skipping it
  int key_point_follow_limit = 300;      ///< boundary-following cycles towards one key point before skipping it
                                         ///< (a key point may lie outside the arena while the frame is unsure)
  /// cycles a robot has stayed within 0.5 units with a teammate within 1.5 before it skips its key point (two
  /// robots that want to pass each other in a corridor wait for good; the next key point may lie behind it);
  /// 0 = never
  int key_point_jam_cycles = 40;
  int key_point_unreachable_cycles = 20;  ///< cycles the planner must call a key point unreachable (its region
                                         ///< enclosed by mapped walls) before it is skipped; 0 = never
  double key_point_explore = 0.75;       ///< units: while the arena frame is unsure, a key point lies up to
                                         ///< this much beyond its estimate on its own side (towards the
                                         ///< unexplored part of the arena); 0 = at the estimate
  int key_point_explore_late_after = 400;  ///< cycles of QUEST after which key_point_explore_late applies:
  double key_point_explore_late = 5.0;     ///< a team that has found nothing yet looks farther out
  double border_hint_run = 4.0;           ///< units: wall faces in straight runs this long along two edges of
                                         ///< what the robot has seen, meeting at its corner, are taken for two
                                         ///< borders (ArenaFrame border hints); 0 = the middle estimate only
  double border_hint_single_run = 7.0;   ///< units: an unbroken run this long at one edge is a border on its own,
                                         ///< with no corner (a door or an end breaks it; 0 = corners only)
  double border_hint_span = 11.0;        ///< units: faces at one edge spread this far (gaps allowed) are a
                                         ///< border on their own if within border_hint_span_reach of the
                                         ///< team's start (0 = off)
  double border_hint_span_reach = 1.5;   ///< units (see border_hint_span)
  double start_speed = 0.12;             ///< power cap during the slow start (author's notes; session 22)
  int slow_start_cycles = 15;            ///< cycles of slow start
  int start_stagger_cycles = 0;          ///< slot k waits (k - 1) * this before moving, so the team spreads

  double beacon_goal_distance = 3.0;     ///< BEACON FOUND goal this far along a single sighting (units)
  double beacon_range = 5.0;             ///< the beacon is seen at most this far (V22)
  double target_radius = 2.0;            ///< assumed radius of the target area (units)
  int beacon_lost_timeout = 250;         ///< BEACON FOUND cycles without a fresh sighting -> back to QUEST
  int fallback_cooldown = 60;            ///< after a NoPath fallback, cycles before the mode is retried

  double approach_margin = -0.1;         ///< GROUND FOUND: within target_radius + this, drive straight in
                                         ///< (inside the area circle there are no walls, only teammates)
  double approach_speed = 0.15;          ///< ... at this power cap
  int rim_blocked_cycles = 120;          ///< ... and with no progress to the centre for this long (teammates
                                         ///< in the way), move round the rim and try from another side;
                                         ///< 0 = never
  double ring_radius = 1.15;             ///< GROUND ACCESS: followers hold on this circle around the centre
  double hold_tolerance = 0.15;          ///< GROUND ACCESS: closer than this to the spot = stop
  double access_speed = 0.15;            ///< GROUND ACCESS: power cap inside the area
  double visit_max_centre_distance = 1.15;  ///< VisitingLed only this close to the estimated centre
  int visit_ground_streak = 2;           ///< ... and after this many consecutive Ground = 0 readings
  double space_clear_angle_rad = 1.8;    ///< making space: keep this angle from a blocked teammate
  double blocked_distance = 4.0;         ///< a teammate off the ground this close to the centre is waiting
  int ground_report_fresh = 30;          ///< cycles a teammate's on-ground report counts
  /// A teammate with no news (direct or relayed) for this many cycles, while every other robot is inside,
  /// is taken as gone (removed, or its agent died): the ones inside stop waiting for it and finish in the
  /// area. 0 = wait forever. Finishing inside keeps the team condition possible if it comes back after all,
  /// but the finished robots stand still and may block its way in. 1200: in trials, where nobody is removed,
  /// 600 let the team finish without a teammate that was only out of range in 11 of 840 matches (3 failed).
  int absent_teammate_cycles = 1200;
  /// Messenger: a follower inside (its visit recorded) for this many cycles while a teammate is not known to
  /// know the target goes out to tell it (the lowest such slot only); 0 = never. It comes back when the
  /// teammate is known to know, or after messenger_max_cycles out.
  int messenger_wait_cycles = 50;
  int messenger_max_cycles = 500;

  /// Ranges: positive distances and times, a sequence of key point numbers 1..6, starts within it.
  [[nodiscard]] Status validate() const;
  /// Key point `number` (1..6) in lab coordinates: its fractions times the arena size.
  [[nodiscard]] Vec2 key_point_lab(int number) const {
    const Vec2 f = key_points[static_cast<std::size_t>(number - 1) % key_points.size()];
    return {f.x * arena_size.x, f.y * arena_size.y};
  }
};

}  // namespace tbots::behaviour
