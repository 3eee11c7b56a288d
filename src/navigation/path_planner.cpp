#include "tbots/navigation/path_planner.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

namespace tbots::navigation {
namespace {

// Row-major cell index as a container index (grids are at most 4000 x 4000 cells, so ints do not overflow).
std::size_t at(int index) {
  return static_cast<std::size_t>(index);
}

Status fail(const std::string& what) {
  return Error{"PathPlannerConfig", what};
}

constexpr double Sqrt2 = 1.4142135623730951;

// Min-heap order on a packed (f, h) key: both are non-negative floats, whose bit patterns sort as the values.
std::uint64_t heap_key(float f, float h) {
  std::uint32_t fb = 0;
  std::uint32_t hb = 0;
  std::memcpy(&fb, &f, sizeof fb);
  std::memcpy(&hb, &h, sizeof hb);
  return (static_cast<std::uint64_t>(fb) << 32U) | hb;
}

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Found:
      return "Found";
    case PlanStatus::Unreachable:
      return "Unreachable";
    case PlanStatus::SearchLimit:
      return "SearchLimit";
    case PlanStatus::NoMap:
      return "NoMap";
  }
  return "?";
}

const char* to_string(ReplanReason reason) {
  switch (reason) {
    case ReplanReason::None:
      return "None";
    case ReplanReason::NoPlan:
      return "NoPlan";
    case ReplanReason::GoalMoved:
      return "GoalMoved";
    case ReplanReason::Period:
      return "Period";
    case ReplanReason::PathBlocked:
      return "PathBlocked";
    case ReplanReason::OffPath:
      return "OffPath";
  }
  return "?";
}

Status PathPlannerConfig::validate() const {
  if (!(inflation_radius > 0.0)) return fail("inflation_radius must be > 0");
  if (!(cost_range > inflation_radius)) return fail("cost_range must be > inflation_radius");
  if (!(cost_gain >= 0.0 && unknown_cost >= 0.0)) return fail("cost_gain and unknown_cost must be >= 0");
  if (!(goal_snap_radius >= 0.0 && start_escape_radius >= 0.0)) {
    return fail("snap and escape radii must be >= 0");
  }
  if (max_expansions < 0) return fail("max_expansions must be >= 0");
  if (!(lookahead > 0.0 && goal_moved_distance > 0.0 && blocked_check_ahead >= 0.0 &&
        off_path_distance > 0.0)) {
    return fail("lookahead, goal_moved_distance, off_path_distance must be > 0, blocked_check_ahead >= 0");
  }
  if (replan_period < 1) return fail("replan_period must be >= 1");
  return ok_status();
}

PathPlanner::PathPlanner(PathPlannerConfig config) : config_(config) {
  assert(config_.validate().ok() && "PathPlanner: invalid config");
}

void PathPlanner::reset() {
  has_plan_ = false;
  plan_ = Plan{};
  progress_ = 0;
}

void PathPlanner::refresh_field(const OccupancyGrid& grid) {
  const bool geometry_changed =
      grid.width() != width_ || grid.height() != height_ || grid.resolution() != resolution_;
  width_ = grid.width();
  height_ = grid.height();
  resolution_ = grid.resolution();
  origin_ = grid.origin();
  const auto n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  if (geometry_changed || disc_.empty()) {
    disc_.clear();
    disc_dist_.clear();
    inflation_disc_.clear();
    const int r = static_cast<int>(std::ceil(config_.cost_range / resolution_));
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const double d = resolution_ * std::hypot(dx, dy);
        if (d >= config_.cost_range) continue;
        disc_.push_back({dx, dy});
        disc_dist_.push_back(static_cast<float>(d));
        if (d < config_.inflation_radius) inflation_disc_.push_back({dx, dy});
      }
    }
    g_.assign(n, 0.0F);
    parent_.assign(n, -1);
    seen_.assign(n, 0);
    closed_.assign(n, 0);
    flood_.assign(n, 0);
    search_id_ = 0;
  }
  inflation_ = static_cast<float>(config_.inflation_radius);
  const auto cap = static_cast<float>(config_.cost_range);
  dist_.assign(n, cap);
  if (config_.unknown_cost > 0.0) {
    unknown_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const float l = grid.cells()[i];
      unknown_[i] =
          (l > static_cast<float>(grid.config().free_level) && !grid.occupied(static_cast<int>(i))) ? 1 : 0;
    }
  } else {
    unknown_.clear();
  }
  const CellIndex lo = grid.touched_min();
  const CellIndex hi = grid.touched_max();
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const int i = y * width_ + x;
      if (!grid.occupied(i)) continue;
      dist_[static_cast<std::size_t>(i)] = 0.0F;
      // An interior cell is never the nearest Occupied cell of a free cell: one of its 4-neighbours is
      // nearer.
      const bool interior = x > 0 && y > 0 && x + 1 < width_ && y + 1 < height_ && grid.occupied(i - 1) &&
                            grid.occupied(i + 1) && grid.occupied(i - width_) && grid.occupied(i + width_);
      if (interior) continue;
      for (std::size_t k = 0; k < disc_.size(); ++k) {
        const int nx = x + disc_[k].x;
        const int ny = y + disc_[k].y;
        if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
        float& d = dist_[at(ny * width_ + nx)];
        d = std::min(d, disc_dist_[k]);
      }
    }
  }
  if (bounds_) {
    // Cells whose centre lies outside the box: columns [0, x0) and (x1, width), rows likewise.
    // fmin/fmax before the cast: far or non-finite bounds must not overflow the int.
    const auto cell = [](double v, int count) {
      return static_cast<int>(std::fmin(std::fmax(v, -1.0), count));
    };
    const int x0 = cell(std::ceil((bounds_->min.x - origin_.x) / resolution_ - 0.5), width_);
    const int x1 = cell(std::floor((bounds_->max.x - origin_.x) / resolution_ - 0.5), width_);
    const int y0 = cell(std::ceil((bounds_->min.y - origin_.y) / resolution_ - 0.5), height_);
    const int y1 = cell(std::floor((bounds_->max.y - origin_.y) / resolution_ - 0.5), height_);
    for (int y = 0; y < height_; ++y) {
      const bool row_out = y < y0 || y > y1;
      for (int x = 0; x < width_; ++x) {
        if (row_out || x < x0 || x > x1) dist_[at(y * width_ + x)] = 0.0F;
      }
    }
  }
}

void PathPlanner::compute_passable(const OccupancyGrid& grid, Vec2 start) {
  const auto n = dist_.size();
  pass_.resize(n);
  for (std::size_t i = 0; i < n; ++i) pass_[i] = dist_[i] >= inflation_ ? 1 : 0;
  // Inflated (not Occupied) cells near the start: a robot close to a wall may leave.
  const double r = config_.start_escape_radius;
  const CellIndex lo = grid.clamped_cell_of(start - Vec2{r, r});
  const CellIndex hi = grid.clamped_cell_of(start + Vec2{r, r});
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const auto i = at(y * width_ + x);
      const Vec2 q = grid.centre({x, y}) - start;
      if (dist_[i] > 0.0F && dot(q, q) <= r * r) pass_[i] = 1;
    }
  }
  // The outermost ring is never passable: neighbours of a passable cell are always on the grid.
  for (int x = 0; x < width_; ++x) {
    pass_[static_cast<std::size_t>(x)] = 0;
    pass_[at((height_ - 1) * width_ + x)] = 0;
  }
  for (int y = 0; y < height_; ++y) {
    pass_[at(y * width_)] = 0;
    pass_[at(y * width_ + width_ - 1)] = 0;
  }
}

std::optional<int> PathPlanner::snap_goal(CellIndex goal) const {
  const int r = static_cast<int>(std::ceil(config_.goal_snap_radius / resolution_));
  std::optional<int> best;
  int best_d2 = std::numeric_limits<int>::max();
  const double limit2 = (config_.goal_snap_radius / resolution_) * (config_.goal_snap_radius / resolution_);
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int d2 = dx * dx + dy * dy;
      if (d2 >= best_d2 || d2 > limit2) continue;
      const int x = goal.x + dx;
      const int y = goal.y + dy;
      if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
      const int i = y * width_ + x;
      if (pass_[static_cast<std::size_t>(i)] == 0) continue;
      best = i;
      best_d2 = d2;
    }
  }
  return best;
}

const Plan& PathPlanner::plan(const OccupancyGrid& grid, Vec2 start, Vec2 goal, Tick tick) {
  plan_ = Plan{};
  plan_.requested_goal = goal;
  plan_.goal = goal;
  plan_.tick = tick;
  has_plan_ = true;
  progress_ = 0;
  if (!grid.initialised()) {
    plan_.status = PlanStatus::NoMap;
    plan_.reason = "grid not initialised";
    return plan_;
  }
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(goal.x) ||
      !std::isfinite(goal.y)) {
    plan_.status = PlanStatus::NoMap;
    plan_.reason = "start or goal not finite";
    return plan_;
  }
  refresh_field(grid);
  const std::optional<CellIndex> start_cell = grid.cell_of(start);
  if (!start_cell) {
    plan_.status = PlanStatus::NoMap;
    plan_.reason = "start off the grid";
    return plan_;
  }
  const int s = grid.index(*start_cell);
  if (start_cell->x == 0 || start_cell->y == 0 || start_cell->x + 1 == width_ ||
      start_cell->y + 1 == height_) {
    plan_.status = PlanStatus::NoMap;
    plan_.reason = "start on the edge of the grid";
    return plan_;
  }
  if (dist_[static_cast<std::size_t>(s)] <= 0.0F) {
    plan_.status = PlanStatus::Unreachable;
    plan_.reason = "start in an occupied or out-of-bounds cell";
    return plan_;
  }
  compute_passable(grid, start);

  const std::optional<CellIndex> goal_in = grid.cell_of(goal);
  const CellIndex goal_cell = goal_in ? *goal_in : grid.clamped_cell_of(goal);
  int t = grid.index(goal_cell);
  if (!goal_in) {
    plan_.goal_snapped = true;
    plan_.reason = "goal off the grid, clamped; ";
  }
  if (pass_[static_cast<std::size_t>(t)] == 0) {
    const std::optional<int> snapped = snap_goal(goal_cell);
    if (!snapped) {
      plan_.status = PlanStatus::Unreachable;
      plan_.reason += "goal blocked, no free cell within goal_snap_radius";
      return plan_;
    }
    t = *snapped;
    plan_.goal_snapped = true;
    plan_.reason += "goal blocked, snapped to the nearest free cell";
  }
  if (plan_.goal_snapped) plan_.goal = grid.centre({t % width_, t / width_});

  // A* from the start, interleaved with a breadth-first flood from the goal: an enclosed goal is proved
  // unreachable when its (small) region is exhausted, instead of after A* has searched everything else.
  ++search_id_;
  if (search_id_ == 0) {  // wrapped: clear the stamps once
    std::fill(seen_.begin(), seen_.end(), 0U);
    std::fill(closed_.begin(), closed_.end(), 0U);
    std::fill(flood_.begin(), flood_.end(), 0U);
    search_id_ = 1;
  }
  const int tx = t % width_;
  const int ty = t / width_;
  const auto res = static_cast<float>(resolution_);
  const auto heuristic = [&](int x, int y) {
    const int dx = std::abs(x - tx);
    const int dy = std::abs(y - ty);
    const int lo = std::min(dx, dy);
    const int hi = std::max(dx, dy);
    return res * (static_cast<float>(hi - lo) + static_cast<float>(Sqrt2) * static_cast<float>(lo));
  };
  // Neighbour offsets in cells; diagonals need both corner cells passable.
  const std::array<int, 8> step = {1, -1, width_, -width_, width_ + 1, width_ - 1, -width_ + 1, -width_ - 1};
  const std::array<int, 8> corner_a = {0, 0, 0, 0, 1, -1, 1, -1};
  const std::array<int, 8> corner_b = {0, 0, 0, 0, width_, width_, -width_, -width_};
  const auto can_move = [&](int from, std::size_t m) {
    const int to = from + step[m];
    if (pass_[static_cast<std::size_t>(to)] == 0) return false;
    return m < 4 || (pass_[at(from + corner_a[m])] != 0 && pass_[at(from + corner_b[m])] != 0);
  };
  const auto gain = static_cast<float>(config_.cost_gain);
  const auto range = static_cast<float>(config_.cost_range);
  const auto inv_range = 1.0F / range;
  const auto unknown_cost = static_cast<float>(config_.unknown_cost);
  const int budget = config_.max_expansions > 0 ? config_.max_expansions : width_ * height_;
  const float diagonal_len = res * static_cast<float>(Sqrt2);

  heap_.clear();
  flood_queue_.clear();
  std::size_t flood_head = 0;
  bool connected = false;  // the flood met the A* frontier: stop flooding
  flood_[static_cast<std::size_t>(t)] = search_id_;
  flood_queue_.push_back(t);
  g_[static_cast<std::size_t>(s)] = 0.0F;
  parent_[static_cast<std::size_t>(s)] = -1;
  seen_[static_cast<std::size_t>(s)] = search_id_;
  heap_.push_back(
      {heap_key(heuristic(start_cell->x, start_cell->y), heuristic(start_cell->x, start_cell->y)), s});
  const auto after = [](const HeapEntry& a, const HeapEntry& b) { return a.key > b.key; };
  bool found = false;
  bool goal_enclosed = false;
  int expansions = 0;
  while (!heap_.empty()) {
    if (!connected) {
      if (flood_head == flood_queue_.size()) {
        goal_enclosed = true;
        break;
      }
      const int f = flood_queue_[flood_head++];
      for (std::size_t m = 0; m < step.size(); ++m) {
        if (!can_move(f, m)) continue;
        const auto nu = at(f + step[m]);
        if (seen_[nu] == search_id_) connected = true;
        if (flood_[nu] == search_id_) continue;
        flood_[nu] = search_id_;
        flood_queue_.push_back(f + step[m]);
      }
    }
    std::pop_heap(heap_.begin(), heap_.end(), after);
    const HeapEntry top = heap_.back();
    heap_.pop_back();
    const auto ci = static_cast<std::size_t>(top.index);
    if (closed_[ci] == search_id_) continue;
    closed_[ci] = search_id_;
    if (top.index == t) {
      found = true;
      break;
    }
    if (++expansions > budget) break;
    const float gc = g_[ci];
    for (std::size_t m = 0; m < step.size(); ++m) {
      if (!can_move(top.index, m)) continue;
      const int ni = top.index + step[m];
      const auto nu = static_cast<std::size_t>(ni);
      if (closed_[nu] == search_id_) continue;
      const float d = dist_[nu];
      float per_unit = 1.0F;
      if (d < range) per_unit += gain * (1.0F / d - inv_range);
      if (!unknown_.empty() && unknown_[nu] != 0) per_unit += unknown_cost;
      const float gn = gc + (m < 4 ? res : diagonal_len) * per_unit;
      if (seen_[nu] == search_id_ && g_[nu] <= gn) continue;
      seen_[nu] = search_id_;
      if (flood_[nu] == search_id_) connected = true;
      g_[nu] = gn;
      parent_[nu] = top.index;
      const float h = heuristic(ni % width_, ni / width_);
      heap_.push_back({heap_key(gn + h, h), ni});
      std::push_heap(heap_.begin(), heap_.end(), after);
    }
  }
  plan_.expansions = expansions;
  if (!found) {
    if (goal_enclosed) {
      plan_.status = PlanStatus::Unreachable;
      plan_.reason += "the goal's region is enclosed (unknown cells free)";
    } else if (expansions > budget) {
      plan_.status = PlanStatus::SearchLimit;
      plan_.reason += "A* node budget exhausted";
    } else {
      plan_.status = PlanStatus::Unreachable;
      plan_.reason += "no path even with unknown cells free";
    }
    return plan_;
  }
  std::vector<int> cells;
  for (int i = t; i != -1; i = parent_[static_cast<std::size_t>(i)]) cells.push_back(i);
  std::reverse(cells.begin(), cells.end());
  plan_.points.push_back(start);
  for (std::size_t k = 1; k + 1 < cells.size(); ++k) {
    plan_.points.push_back(grid.centre({cells[k] % width_, cells[k] / width_}));
  }
  plan_.points.push_back(plan_.goal);
  for (std::size_t k = 1; k < plan_.points.size(); ++k) {
    plan_.length += distance(plan_.points[k - 1], plan_.points[k]);
  }
  plan_.status = PlanStatus::Found;
  return plan_;
}

double PathPlanner::obstacle_distance(Vec2 p) const {
  if (dist_.empty()) return config_.cost_range;
  const double fx = std::floor((p.x - origin_.x) / resolution_);
  const double fy = std::floor((p.y - origin_.y) / resolution_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return 0.0;
  return dist_[at(static_cast<int>(fy) * width_ + static_cast<int>(fx))];
}

bool PathPlanner::blocked(Vec2 p) const {
  return obstacle_distance(p) < config_.inflation_radius;
}

bool PathPlanner::line_of_sight(Vec2 a, Vec2 b) const {
  if (dist_.empty()) return false;
  const double len = distance(a, b);
  const int samples = std::max(1, static_cast<int>(std::ceil(len / (0.5 * resolution_))));
  const double escape = config_.start_escape_radius;
  for (int k = 1; k <= samples; ++k) {
    const double s = static_cast<double>(k) / samples;
    const Vec2 p = a + (b - a) * s;
    const double d = obstacle_distance(p);
    if (d <= 0.0) return false;
    if (d < config_.inflation_radius && s * len > escape) return false;
  }
  return true;
}

std::optional<Vec2> PathPlanner::subgoal(const Pose2& pose, double lookahead) {
  if (!has_plan_ || plan_.status != PlanStatus::Found || plan_.points.empty()) return std::nullopt;
  const std::vector<Vec2>& pts = plan_.points;
  const Vec2 r = pose.position;
  // Progress: the nearest path point in a window ahead of the last progress (never behind it).
  double window = 0.0;
  double best = distance(r, pts[progress_]);
  std::size_t best_k = progress_;
  for (std::size_t k = progress_ + 1; k < pts.size(); ++k) {
    window += distance(pts[k - 1], pts[k]);
    if (window > lookahead + config_.off_path_distance) break;
    const double d = distance(r, pts[k]);
    if (d < best) {
      best = d;
      best_k = k;
    }
  }
  progress_ = best_k;
  std::size_t last = progress_;
  while (last + 1 < pts.size() && distance(r, pts[last + 1]) <= lookahead) ++last;
  for (std::size_t k = last; k > progress_; --k) {
    if (line_of_sight(r, pts[k])) return pts[k];
  }
  return pts[std::min(progress_ + 1, pts.size() - 1)];
}

bool PathPlanner::occupied_near(const OccupancyGrid& grid, Vec2 p) const {
  const std::optional<CellIndex> c = grid.cell_of(p);
  if (!c) return false;
  for (const CellIndex& o : inflation_disc_) {
    const CellIndex q{c->x + o.x, c->y + o.y};
    if (grid.in_grid(q) && grid.occupied(grid.index(q))) return true;
  }
  return false;
}

ReplanReason PathPlanner::replan_reason(const OccupancyGrid& grid, const Pose2& pose, Vec2 goal,
                                        Tick tick) const {
  if (!has_plan_ || !grid.initialised() || grid.width() != width_ || grid.height() != height_ ||
      grid.origin() != origin_) {
    return ReplanReason::NoPlan;
  }
  if (distance(goal, plan_.requested_goal) > config_.goal_moved_distance) return ReplanReason::GoalMoved;
  if (tick - plan_.tick >= config_.replan_period) return ReplanReason::Period;
  if (plan_.status != PlanStatus::Found) return ReplanReason::None;
  const std::vector<Vec2>& pts = plan_.points;
  double nearest = std::numeric_limits<double>::infinity();
  double ahead = 0.0;
  for (std::size_t k = progress_; k < pts.size(); ++k) {
    if (k > progress_) ahead += distance(pts[k - 1], pts[k]);
    if (ahead > config_.blocked_check_ahead) break;
    nearest = std::min(nearest, distance(pose.position, pts[k]));
    // Only cells that were clear at planning time: the escape from a wall near the start is not news.
    if (!blocked(pts[k]) && distance(pose.position, pts[k]) > config_.start_escape_radius &&
        occupied_near(grid, pts[k])) {
      return ReplanReason::PathBlocked;
    }
  }
  if (nearest > config_.off_path_distance) return ReplanReason::OffPath;
  return ReplanReason::None;
}

PlannerStep PathPlanner::step(const OccupancyGrid& grid, const Pose2& pose, Vec2 goal, Tick tick) {
  PlannerStep out;
  out.replanned = replan_reason(grid, pose, goal, tick);
  if (out.replanned != ReplanReason::None) plan(grid, pose.position, goal, tick);
  out.status = plan_.status;
  out.subgoal = subgoal(pose);
  return out;
}

}  // namespace tbots::navigation
