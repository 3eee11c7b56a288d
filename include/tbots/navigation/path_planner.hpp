#pragma once
// Global planner on the occupancy grid: A* (8-connected, octile heuristic) from the robot to a goal, for the
// local controller's sub-goals. Cells within inflation_radius of an Occupied cell (centre to centre) are
// blocked; Unknown cells are free (optimistic exploration: the robot goes and looks); cells near obstacles
// cost more (cost_gain * (1/dist - 1/cost_range) per unit length within cost_range), which keeps paths in the
// middle of corridors. A goal inside an obstacle (or off the grid) is moved to the nearest free cell within
// goal_snap_radius; no free cell there, or no path even with Unknown = free: Unreachable (the caller's
// NoPath). A breadth-first flood from the goal runs in step with A* once A* has taken a while, so an
// enclosed goal is proved unreachable once its own region is exhausted (cheap), not after the rest of the
// grid is searched. A start
// inside the inflation (a robot close to a wall) may leave it: inflated cells within start_escape_radius of
// the start are passable, Occupied cells never. The grid's outermost ring of cells is never passable.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/navigation/nav_types.hpp"
#include "tbots/navigation/occupancy_grid.hpp"
#include "tbots/navigation/wall_continuation.hpp"

namespace tbots::navigation {

struct PathPlannerConfig {
  double inflation_radius = 0.55;    ///< robot radius + margin, units
  double cost_range = 1.0;           ///< obstacle distance below which cells cost more, units
  double cost_gain = 0.5;            ///< extra cost per unit length: gain * (1/dist - 1/cost_range)
  double unknown_cost = 0.0;         ///< extra cost per unit length through Unknown cells (0 = optimistic)
  /// Extra cost per unit length through the Unknown cells that continue a straight seen wall past its end
  /// (wall_continuation.hpp; 0 = off), up to continuation_length units beyond it.
  double continuation_cost = 0.0;
  double continuation_length = 2.0;
  double goal_snap_radius = 2.0;     ///< a blocked goal moves to the nearest free cell this close, units
  double start_escape_radius = 0.7;  ///< inflated (not Occupied) cells this close to the start are passable
  int max_expansions = 0;            ///< A* node budget (0 = the whole grid)
  double lookahead = 2.0;            ///< default sub-goal distance, units
  Tick replan_period = 10;           ///< replan at least this often, cycles ...
  /// ... if something since the last plan could give a better path: an Occupied cell cleared where a way
  /// through could be cheaper than the rest of the path, one added within cost_range of the rest of the
  /// path, the bounds changed, or the robot is not on its path. The
  /// rest of an optimal path is optimal from any point on it, so without such news a Period replan would
  /// find the same path. A plan kept so is looked at again a period later, and replanned then anyway if
  /// the robot has not moved on (stuck against a teammate the grid does not hold).
  /// false: replan every replan_period regardless.
  bool period_needs_news = true;
  /// A plan that step() finds due is made by run_pending() (the agent calls it between cycles, once its
  /// Actions are out) instead of at once; meanwhile step() gives the last plan's sub-goal. The plan comes one
  /// cycle later, and the time it takes (up to a few hundred microseconds) is no longer in the robot's
  /// answer, which a lock-step simulator waits for. false: plan at once.
  bool defer_plans = false;
  double goal_moved_distance = 0.5;  ///< a goal moved farther than this forces a replan, units
  double blocked_check_ahead = 3.0;  ///< path length ahead checked against the current grid, units
  double off_path_distance = 1.0;    ///< the robot farther than this from the path forces a replan, units
  /// Turning round takes time the path length does not show: cells within turn_cost_radius of the start cost
  /// up to turn_cost / turn_cost_radius more per unit length, by how far behind the robot's heading they lie
  /// ((1 - cos) / 2: nothing straight ahead, all of it straight behind), so a path that leaves backwards pays
  /// about turn_cost more (0 = off; plans given no heading pay nothing). Without it two ways of about the
  /// same length round a wall swap at each replan while the robot turns in place between them.
  double turn_cost = 0.0;
  double turn_cost_radius = 1.0;  ///< units
  /// Ties between equal paths (0 = off): the 8-connected grid has many paths of the same length through free
  /// or Unknown cells, and A* took whichever it met first, so that successive plans from points a few cells
  /// apart went diagonal-first or straight-first (the sub-goal 2 units along swung by 40-50 degrees at a
  /// replan, and the robot wove). With a weight w > 0 the search's estimate grows by w * the node's distance
  /// from the straight line through the start and the goal, so that among near-equal paths the one along that
  /// line comes first; the path found is at most about w * that distance longer than the shortest.
  double line_tie_break = 0.0;
  /// Ranges: inflation_radius > 0, cost_range > inflation_radius, gains and costs >= 0 (turn_cost too),
  /// positive distances (turn_cost_radius too), replan_period >= 1, max_expansions >= 0, line_tie_break >= 0.
  [[nodiscard]] Status validate() const;
};

/// Axis-aligned box in the GPS frame (e.g. where the arena may be): cells outside are blocked.
struct PlanBounds {
  Vec2 min;
  Vec2 max;
};

enum class PlanStatus { Found, Unreachable, SearchLimit, NoMap };
enum class ReplanReason { None, NoPlan, GoalMoved, Period, PathBlocked, OffPath };

/// Name of a status / reason ("Found", "PathBlocked", ...).
const char* to_string(PlanStatus status);
const char* to_string(ReplanReason reason);

struct Plan {
  PlanStatus status = PlanStatus::NoMap;
  std::vector<Vec2> points;  ///< GPS frame, start first, goal (or the snapped goal) last; empty unless Found
  double length = 0.0;       ///< along points, units
  Vec2 requested_goal;       ///< the goal asked for
  Vec2 goal;                 ///< the goal planned to (snapped to a free cell if needed)
  bool goal_snapped = false;
  int expansions = 0;  ///< A* nodes closed
  Tick tick = 0;       ///< when planned
  std::string reason;  ///< why not Found, or what was adjusted
};

/// One cycle of step(): the sub-goal for the local controller and what happened.
struct PlannerStep {
  std::optional<Vec2> subgoal;  ///< nullopt unless the current plan is Found
  PlanStatus status = PlanStatus::NoMap;
  ReplanReason replanned = ReplanReason::None;  ///< why a plan was made this cycle (None: kept)
};

class PathPlanner {
 public:
  /// Precondition: config.validate() is ok.
  explicit PathPlanner(PathPlannerConfig config = {});

  /// A* nodes closed before the flood from the goal starts (median plans close a few hundred).
  static constexpr int FloodDelay = 1024;
  /// ... and then takes this many cells per A* node: a flood step costs less than a node, and an enclosed
  /// region is exhausted in a quarter of the A* nodes. (The result is the same at any rate.)
  static constexpr int FloodSteps = 4;

  /// Cells outside `bounds` are blocked from the next plan on (nullopt: no bounds).
  void set_bounds(std::optional<PlanBounds> bounds) { bounds_ = bounds; }
  /// The line_tie_break of the next plans (the team uses it only on the way to the target: README).
  /// Precondition: weight >= 0.
  void set_line_tie_break(double weight);
  [[nodiscard]] double line_tie_break() const { return config_.line_tie_break; }
  [[nodiscard]] const std::optional<PlanBounds>& bounds() const { return bounds_; }

  /// Plan from `start` to `goal` (GPS frame) on the grid as it is now (refreshes the obstacle-distance
  /// field). NoMap: grid not initialised, start off the grid or on its edge, start or goal not finite.
  /// `heading` (rad, GPS frame): the robot's, for the turn cost.
  const Plan& plan(const OccupancyGrid& grid, Vec2 start, Vec2 goal, Tick tick,
                   std::optional<double> heading = std::nullopt);
  [[nodiscard]] const Plan& last_plan() const { return plan_; }

  /// The farthest path point within `lookahead` of the robot, ahead of its progress along the path, in
  /// straight line of sight through unblocked cells (as of the last plan); the nearest path point ahead if
  /// none is. nullopt unless the last plan is Found. Advances the progress index.
  std::optional<Vec2> subgoal(const Pose2& pose, double lookahead);
  std::optional<Vec2> subgoal(const Pose2& pose) { return subgoal(pose, config_.lookahead); }

  /// Why a replan is due (None: keep the plan): no plan, goal moved, period, the next part of the path
  /// blocked on the current grid, robot off the path.
  [[nodiscard]] ReplanReason replan_reason(const OccupancyGrid& grid, const Pose2& pose, Vec2 goal,
                                           Tick tick) const;
  /// replan_reason() -> plan() if due -> subgoal(). The usual per-cycle call.
  PlannerStep step(const OccupancyGrid& grid, const Pose2& pose, Vec2 goal, Tick tick);
  /// The plan the last step() deferred (defer_plans), made now on `grid`; nothing if none is pending. step()
  /// runs a pending plan first itself.
  void run_pending(const OccupancyGrid& grid);
  [[nodiscard]] bool plan_pending() const { return pending_.has_value(); }
  /// Forget the plan (next step() replans).
  void reset();

  /// As of the last plan: distance from p to the nearest Occupied cell centre (capped at cost_range).
  [[nodiscard]] double obstacle_distance(Vec2 p) const;
  /// As of the last plan: p lies in a blocked (inflated, Occupied or out-of-bounds) cell or off the grid.
  [[nodiscard]] bool blocked(Vec2 p) const;
  /// As of the last plan: the segment [a, b] crosses no blocked cell (cells within start_escape_radius of
  /// `a` may be inflated but not Occupied).
  [[nodiscard]] bool line_of_sight(Vec2 a, Vec2 b) const;
  [[nodiscard]] const PathPlannerConfig& config() const { return config_; }

 private:
  // The obstacle-distance field follows the grid's change log between plans: a cell that became Occupied
  // stamps its disc, the tiles near a cell that stopped being Occupied are recomputed. Either way every
  // value is the exact minimum a full recomputation gives (the same float distances, min is exact).
  void refresh_field(const OccupancyGrid& grid);
  void refresh_distances(const OccupancyGrid& grid);  // refresh_field but the wall continuations
  // The continuations of seen walls as of this grid, and cost_ where they changed.
  void refresh_continuations(const OccupancyGrid& grid);
  void recompute_field(const OccupancyGrid& grid, CellIndex lo, CellIndex hi);
  void stamp_disc(int x, int y);
  void refresh_pass(CellIndex lo, CellIndex hi);
  void refresh_pass_between(CellIndex old_lo, CellIndex old_hi);  // after the bounds box changed
  void refresh_cost(CellIndex lo, CellIndex hi);  // cost_ from dist_, unknown_ and continuation_
  // Where dist_ changed: pass_ and cost_ (a change of the bounds alone needs only pass_).
  void refresh_cells(CellIndex lo, CellIndex hi);
  [[nodiscard]] std::pair<CellIndex, CellIndex> bounds_cells() const;  // the bounds_ box in cells, inclusive
  [[nodiscard]] bool news_since_plan(const OccupancyGrid& grid, Vec2 robot) const;
  [[nodiscard]] bool period_due(Tick tick) const { return tick - kept_tick_ >= config_.replan_period; }
  [[nodiscard]] bool in_bounds(int x, int y) const {
    return x >= bounds_lo_.x && x <= bounds_hi_.x && y >= bounds_lo_.y && y <= bounds_hi_.y;
  }
  // Field value with the bounds applied (0 outside them).
  [[nodiscard]] float masked_dist(int index) const {
    return in_bounds(index % width_, index / width_) ? dist_[static_cast<std::size_t>(index)] : 0.0F;
  }
  void open_escape(const OccupancyGrid& grid, Vec2 start);
  void close_escape();
  void add_turn_cost(const OccupancyGrid& grid, Vec2 start, double heading);  // for one plan (turn_cost)
  void remove_turn_cost();
  void search(const OccupancyGrid& grid, Vec2 start, CellIndex start_cell, Vec2 goal);
  // A goal whose region the last flood proved enclosed stays so until a cell next to the region can have
  // become passable (an Occupied cell cleared near it, other bounds, the start's escape cells next to it) or
  // the robot is in it.
  // Then the next plan to it answers Unreachable at once, as a search would (the robot keeps asking while
  // its goal is in there: a few thousand nodes every replan period otherwise).
  void remember_enclosed(int goal);
  [[nodiscard]] bool still_enclosed(const OccupancyGrid& grid, int goal, CellIndex start);
  [[nodiscard]] std::optional<int> snap_goal(CellIndex goal) const;
  /// An Occupied cell within inflation_radius of p's cell now (`changes`: the grid's since the last plan,
  /// when known; p's cell was not blocked then).
  [[nodiscard]] bool occupied_near(const OccupancyGrid& grid, Vec2 p,
                                   const std::optional<std::span<const int>>& changes) const;

  PathPlannerConfig config_;
  std::optional<PlanBounds> bounds_;
  Plan plan_;
  bool has_plan_ = false;
  std::size_t progress_ = 0;
  std::vector<float> path_cost_;  // A* cost from the start to each point of the last Found plan
  struct PendingPlan {
    Vec2 start;
    Vec2 goal;
    Tick tick = 0;
    double heading = 0.0;
  };
  std::optional<PendingPlan> pending_;  // deferred by step() for run_pending()
  Tick kept_tick_ = 0;  // when the plan was made or last kept for want of news, and where the robot was
  Vec2 kept_position_;
  // Snapshot of the grid geometry and the obstacle-distance field at the last plan.
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.0;
  Vec2 origin_;
  float inflation_ = 0.0F;
  std::vector<float> dist_;  // distance to the nearest Occupied cell centre, capped; 0 = Occupied
  std::vector<std::uint8_t> occupied_;  // the grid's Occupied cells as of dist_
  std::uint64_t field_stamp_ = 0;       // grid stamp and occupied version dist_ reflects (0: none)
  std::uint64_t field_version_ = 0;
  CellIndex bounds_lo_{0, 0};  // inclusive cell box whose centres lie inside the bounds, as of the last plan
  CellIndex bounds_hi_{-1, -1};
  std::vector<std::uint8_t> unknown_;
  std::vector<std::uint8_t> continuation_;  // per cell: Unknown on a seen wall's continuation
  std::vector<int> continuation_cells_;     // the cells marked in continuation_
  std::vector<int> continuation_scratch_;
  std::vector<WallRunEnd> run_ends_;  // the grid's straight wall runs' ends, as of run_ends_stamp_/version_
  std::uint64_t run_ends_stamp_ = 0;
  std::uint64_t run_ends_version_ = 0;
  std::vector<CellIndex> disc_;  // offsets within cost_range, row by row, with their distances in disc_dist_
  std::vector<float> disc_dist_;
  struct DiscRow {
    int dy;
    int half_width;   // dx in [-half_width, half_width]
    std::size_t first;  // index of dx = -half_width in disc_
  };
  std::vector<DiscRow> disc_rows_;
  int disc_radius_ = 0;  // cells
  std::vector<CellIndex> inflation_disc_;
  std::vector<std::uint8_t> dirty_tiles_;  // scratch of refresh_field
  std::vector<int> added_;
  std::vector<int> escaped_;  // cells open_escape() made passable for this plan
  std::vector<std::pair<int, float>> turned_;  // cells add_turn_cost() made dearer, with their costs before
  struct EnclosedGoal {
    int goal;
    std::uint32_t search;   // the search whose flood_ stamps mark the region
    std::uint64_t stamp;    // grid stamp and occupied version as of which it is known enclosed
    std::uint64_t version;
    CellIndex bounds_lo;  // the bounds box then
    CellIndex bounds_hi;
  };
  std::optional<EnclosedGoal> enclosed_;
  // A* scratch, reused across plans (stamped by search id instead of cleared).
  // A node in 8 bytes (eight to a cache line; five agents' scratch shares two CPUs' caches): the search id
  // that last reached it, whether that search closed it, and the move (0-7, the order of the pushes) from
  // its parent, if it has one (the start has none).
  struct Node {
    float g = 0.0F;
    std::uint32_t tag = 0;  // search id << TagIdShift | TagClosed | TagHasParent | move (TagMove bits)
  };
  static constexpr std::uint32_t TagIdShift = 5;
  static constexpr std::uint32_t TagClosedShift = TagIdShift - 1;  // tag >> this: search id and closed flag
  static constexpr std::uint32_t TagClosed = 1U << TagClosedShift;
  static constexpr std::uint32_t TagHasParent = 8;
  static constexpr std::uint32_t TagMove = 7;
  static constexpr std::uint32_t MaxSearchId = (1U << (32U - TagIdShift)) - 1U;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> flood_;  // visited by the flood from the goal
  std::vector<int> flood_queue_;
  std::vector<std::uint8_t> pass_;  // a robot centre may be in this cell (escape cells open during a plan)
  std::vector<float> cost_;  // cost per unit length of entering this cell (1 + wall and Unknown terms)
  std::uint32_t search_id_ = 0;
  struct HeapEntry {
    std::uint64_t key;  // f then h, packed
    int index;
    std::uint16_t x;  // the cell's column and row (in the padding: no division by the width per node)
    std::uint16_t y;
  };
  std::vector<HeapEntry> heap_;
};

}  // namespace tbots::navigation
