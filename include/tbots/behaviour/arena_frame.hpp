#pragma once
// Where the lab is in the GPS frame. GPS = lab position + an unknown offset shared by all robots
// (PROTOCOL.md 6.4), so lab-fixed places (the QUEST key points) need that offset. Every point ever known to
// be inside the arena (the robots' bodies, obstacle points) bounds it: for each axis, offset in
// [max_seen - size, min_seen]. The estimate is the middle of that interval; it tightens as the team
// explores, and is exact once two opposite borders have been seen.
// Border hints: the middle is a poor guess when the team starts by a border, as in most contest mazes. Wall
// faces (the robot's IR readings and its teammates' wall runs) along two edges of the extent, each in a run
// at least `border_run` long (0.5-unit bins, not necessarily contiguous), the two meeting at the extent's
// corner, are taken for two borders: the estimate on their axes is then the borders', within the interval.
// An unbroken stretch of faces at one edge at least `single_run` long (a gap of one bin at most) is a border
// on its own: a border runs the whole side, an inner wall that bounds the seen part has doors and ends (our
// default maze's west room: two 5-unit walls with a door). A hint is kept while its run stays at the edge,
// so a wrong one (inner walls) is undone as soon as anything is seen beyond it: by the robot, or more than a
// unit beyond by the team (observe_team: the boxes teammates Say, relayed). On an axis where the robot's own
// hints give nothing, a teammate's own hint (adopt_team_hint, the offsets teammates Say) stands in.
// Where the team starts: contest grids put the robots along a border, so faces at one edge spread over at
// least `span_run` (first to last, with border_run of faces among them; gaps allowed) are a border on their
// own when they lie within `span_reach` of where the team stood in its first cycles. Robots a unit or two
// from the border each see a little of it, and an unbroken stretch comes only after tens of cycles (2014 m1
// mirrored in y). An inner wall with a door across the team's way stands farther off (our default maze's
// west room: 3 units from the start column).
#include <array>
#include <map>
#include <optional>
#include <vector>

#include "tbots/core/vec2.hpp"

namespace tbots::behaviour {

/// Axis-aligned box in the GPS frame.
struct Extent {
  Vec2 min;
  Vec2 max;
  /// Grows the box to contain p.
  void include(Vec2 p);
  /// Grows the box to contain other.
  void include(const Extent& other);
  bool operator==(const Extent&) const = default;
};

class ArenaFrame {
 public:
  /// size: the arena's width and height (lab units, 28 x 14 in every contest maze); border_run: the shortest
  /// run of wall faces at an edge of the extent taken for a border (units; 0 = no border hints).
  /// single_run: an unbroken stretch of faces at one edge this long is a border hint with no corner
  /// (0 = corners only).
  /// span_run, span_reach: faces spread over span_run at one edge, within span_reach of the team's start, are
  /// a border hint with no corner (span_run 0 = off).
  explicit ArenaFrame(Vec2 size, double border_run = 0.0, double single_run = 0.0, double span_run = 0.0,
                      double span_reach = 0.0);

  /// A point known to lie inside the arena (GPS frame).
  void observe(Vec2 gps_point);
  /// A robot's centre (own or a teammate's): its body, radius 0.5, is inside the arena too. In the first
  /// StartCycles settle_hints() cycles it is also where the team started (span_run).
  void observe_body(Vec2 gps_centre);
  /// A teammate's extent (from its team message).
  void observe(const Extent& extent);
  /// Where teammates have been (their team extents, relayed): not part of the extent (the middle estimate
  /// stays the robot's own), but a run of wall faces the team has seen beyond is no border.
  void observe_team(const Extent& extent);
  /// A wall face seen at this point (GPS frame); only used for border hints.
  void observe_wall(Vec2 gps_point);
  /// Re-judges the border hints after this cycle's observations (call once per cycle). Two opposite hints
  /// that disagree: the one that has held longer stays (the team starts by a border and meets inner walls
  /// later); two that began in the same cycle give no estimate until one of them is undone (the low side used
  /// to win that tie: with the team starting by the east border of a maze, an inner wall to its west gave the
  /// frame until it was undone).
  void settle_hints();

  /// Everything seen so far; nullopt before the first observation.
  [[nodiscard]] const std::optional<Extent>& extent() const { return extent_; }
  /// The extent and what teammates have seen (observe_team): what the robot passes on.
  [[nodiscard]] std::optional<Extent> team_extent() const;
  /// A diagnostic (tbots-trial --know-frame): the true offset, which a real robot never knows. From now on
  /// it is the estimate, with no uncertainty; the observations go on as before.
  void set_known_offset(Vec2 offset) { known_offset_ = offset; }
  /// Estimated offset (GPS - lab) per axis: the known one if set, a border hint's if one holds, else the
  /// feasible interval's middle.
  [[nodiscard]] Vec2 offset_estimate() const;
  /// Half-width of the feasible interval per axis (0 = exact, known, or a border hint holds on that axis).
  [[nodiscard]] Vec2 offset_uncertainty() const;
  /// Lab point -> GPS frame with the current estimate.
  [[nodiscard]] Vec2 to_gps(Vec2 lab_point) const { return lab_point + offset_estimate(); }
  /// GPS point -> lab frame with the current estimate.
  [[nodiscard]] Vec2 to_lab(Vec2 gps_point) const { return gps_point - offset_estimate(); }
  [[nodiscard]] Vec2 size() const { return size_; }
  /// The border hint now in use on this axis (0 = x, 1 = y; its own or a teammate's) is wrong: an inner wall
  /// taken for a border put a key point beyond the walls the team has mapped (QuestMode). From now on a
  /// side's hint that agrees with it is ignored, so the other side's hint, or the feasible interval's middle,
  /// gives the estimate. No hint in use: nothing changes. Returns whether a hint was refuted.
  bool refute_hint(int axis);
  /// Whether a border hint (its own or a teammate's) gives the estimate on this axis.
  [[nodiscard]] bool hinted(int axis) const { return border_hint(axis).has_value(); }
  /// The offset on this axis that the robot's own border hints give (clamped to the feasible interval) when
  /// they give the estimate (not a teammate's): what it tells the team.
  [[nodiscard]] std::optional<double> own_hint(int axis) const;
  /// A teammate's own hint on this axis (nullopt: none; call every cycle). It gives the estimate where the
  /// robot has no hint of its own, or where its own began later and disagrees (the older of two holds, as
  /// between two sides): one robot by the east border saw the corner, the one beside it only a broken stretch
  /// of that border and headed for key points 8 units beyond it (Manga1 mirrored, seed 44). Ignored when
  /// refuted (refute_hint) or when what this robot has seen rules it out by more than a unit; clamped to the
  /// feasible interval otherwise. One heard again within a unit keeps the cycle it was first heard in.
  void adopt_team_hint(int axis, std::optional<double> offset);
  /// Where the estimate puts the border on one side (GPS coordinate along the axis; low = the axis' minimum
  /// side) if that side's own hint gives the estimate and its unbroken stretch of wall faces is at least
  /// min_stretch units long; nullopt otherwise (no hint there, the other side's, or a short one).
  [[nodiscard]] std::optional<double> seen_border(int axis, bool low, double min_stretch) const;

 private:
  // One side of the arena: per 0.5-unit bin along it, the outermost wall face seen.
  struct BorderSide {
    std::map<int, double> outermost;
    bool low = true;             // the side at the axis' minimum (left, bottom)
    std::optional<double> hint;  // the offset it implies, while it holds
    long since = 0;              // the settle_hints() count when it began to hold
    // This cycle's run at the edge: the offset it implies, and where along the side it starts and ends.
    std::optional<double> run;
    double stretch = 0.0;  // the longest stretch of faces at the edge with no gap over a bin, units
    double run_from = 0.0;
    double run_to = 0.0;
    // The run above was measured at this edge, and no face has changed since.
    bool measured = false;
    double measured_edge = 0.0;
    double measured_team_edge = 0.0;
  };
  static BorderSide side(bool low) {
    BorderSide s;
    s.low = low;
    return s;
  }
  void measure_run(BorderSide& side, int axis) const;
  // The side's run is spread over span_run and lies within span_reach of the team's start.
  [[nodiscard]] bool spread_by_start(const BorderSide& side, int axis) const;
  static constexpr long StartCycles = 3;
  // The offset that the hint in use on this axis (0 = x, 1 = y; its own or a teammate's) implies, clamped to
  // the feasible interval.
  [[nodiscard]] std::optional<double> border_hint(int axis) const;
  // A hint's offset and the settle_hints() count when it began to hold.
  struct Hint {
    double offset = 0.0;
    long since = 0;
  };
  // The hint in use on an axis: its offset clamped to the feasible interval, as it came (raw: what a
  // refutation records), and whether it is the robot's own.
  struct InUse {
    double offset = 0.0;
    double raw = 0.0;
    bool own = true;
  };
  [[nodiscard]] std::optional<Hint> chosen_hint(int axis) const;
  [[nodiscard]] std::optional<InUse> hint_in_use(int axis) const;
  [[nodiscard]] bool refuted(int axis, double offset) const;

  Vec2 size_;
  double border_run_;
  double single_run_;
  double span_run_;
  double span_reach_;
  std::optional<Extent> extent_;
  std::optional<Extent> team_extent_;
  std::optional<Extent> start_;  // the robots' centres in the first StartCycles cycles
  BorderSide left_ = side(true), right_ = side(false), bottom_ = side(true), top_ = side(false);
  long settles_ = 0;
  std::optional<Vec2> known_offset_;
  std::array<std::vector<double>, 2> refuted_;  // per axis: offsets of hints found wrong
  std::array<std::optional<Hint>, 2> team_hint_;  // per axis: a teammate's own hint (adopt_team_hint)
};

}  // namespace tbots::behaviour
