#include "tbots/navigation/path_planner.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>

#include "tbots/core/min_heap.hpp"
#include "tbots/core/populated_vector.hpp"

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

// A*'s eight moves (dx, dy): the four straight ones first. Pushed in this order (it decides among equal keys);
// a node keeps the number of the move that reached it.
constexpr std::array<CellIndex, 8> Moves{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}}};

// Side of the tiles the obstacle-distance field is recomputed by, cells.
constexpr int FieldTile = 16;

// Grid changes since the last plan up to which PathBlocked looks at the changes rather than at the
// inflation disc of each path point ahead.
constexpr std::size_t MaxChangesLooked = 64;

// A robot within this many cells of its path is on it (path points are cell centres).
constexpr double OnPathDistance = 1.5;

// A plan is kept past its period only while the robot moves on: this far per period at least, units (a
// robot stuck on a teammate replans every period as without period_needs_news).
constexpr double MinPeriodProgress = 0.3;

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
  if (!(continuation_cost >= 0.0 && continuation_length > 0.0)) {
    return fail("continuation_cost must be >= 0, continuation_length > 0");
  }
  if (!(goal_snap_radius >= 0.0 && start_escape_radius >= 0.0)) {
    return fail("snap and escape radii must be >= 0");
  }
  if (max_expansions < 0) return fail("max_expansions must be >= 0");
  if (!(lookahead > 0.0 && goal_moved_distance > 0.0 && blocked_check_ahead >= 0.0 &&
        off_path_distance > 0.0)) {
    return fail("lookahead, goal_moved_distance, off_path_distance must be > 0, blocked_check_ahead >= 0");
  }
  if (replan_period < 1) return fail("replan_period must be >= 1");
  if (!(turn_cost >= 0.0 && turn_cost_radius > 0.0)) {
    return fail("turn_cost must be >= 0, turn_cost_radius > 0");
  }
  if (!(line_tie_break >= 0.0)) return fail("line_tie_break must be >= 0");
  return ok_status();
}

PathPlanner::PathPlanner(PathPlannerConfig config) : config_(config) {
  assert(config_.validate().ok() && "PathPlanner: invalid config");
}

void PathPlanner::reset() {
  has_plan_ = false;
  enclosed_.reset();
  pending_.reset();
  plan_ = Plan{};
  progress_ = 0;
}

void PathPlanner::refresh_field(const OccupancyGrid& grid) {
  refresh_distances(grid);
  if (config_.continuation_cost > 0.0) refresh_continuations(grid);
}

void PathPlanner::refresh_continuations(const OccupancyGrid& grid) {
  const auto n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  const bool fresh = continuation_.size() != n;
  if (fresh) {
    continuation_.assign(n, 0);
    continuation_cells_.clear();
  }
  // The runs' ends follow the Occupied cells only; where their continuations stop follows every Free cell.
  if (fresh || grid.stamp() != run_ends_stamp_ || grid.occupied_version() != run_ends_version_) {
    run_ends_.clear();
    wall_run_ends(grid, run_ends_);
    run_ends_stamp_ = grid.stamp();
    run_ends_version_ = grid.occupied_version();
  }
  continuation_scratch_.clear();
  wall_continuations(grid, run_ends_, config_.continuation_length, continuation_scratch_);
  for (const int i : continuation_cells_) continuation_[at(i)] = 0;
  for (const int i : continuation_scratch_) continuation_[at(i)] = 1;
  const auto refresh_one = [this](int i) {
    const CellIndex c{i % width_, i / width_};
    refresh_cost(c, c);
  };
  if (fresh) {
    refresh_cost({0, 0}, {width_ - 1, height_ - 1});
  } else {
    // Cells no longer marked, then the marked ones (most are the same as at the last plan: a few hundred).
    for (const int i : continuation_cells_) {
      if (continuation_[at(i)] == 0) refresh_one(i);
    }
    for (const int i : continuation_scratch_) refresh_one(i);
  }
  continuation_cells_.swap(continuation_scratch_);
}

void PathPlanner::refresh_distances(const OccupancyGrid& grid) {
  const bool geometry_changed = grid.width() != width_ || grid.height() != height_ ||
                                grid.resolution() != resolution_ || grid.origin() != origin_;
  width_ = grid.width();
  height_ = grid.height();
  resolution_ = grid.resolution();
  origin_ = grid.origin();
  const auto n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  if (geometry_changed || disc_.empty()) {
    disc_.clear();
    disc_dist_.clear();
    disc_rows_.clear();
    inflation_disc_.clear();
    disc_radius_ = static_cast<int>(std::ceil(config_.cost_range / resolution_));
    const int r = disc_radius_;
    for (int dy = -r; dy <= r; ++dy) {
      const std::size_t first = disc_.size();
      for (int dx = -r; dx <= r; ++dx) {
        const double d = resolution_ * std::hypot(dx, dy);
        if (d >= config_.cost_range) continue;
        disc_.push_back({dx, dy});
        disc_dist_.push_back(static_cast<float>(d));
        if (d < config_.inflation_radius) inflation_disc_.push_back({dx, dy});
      }
      // The cells of a row within the range are one run, symmetric about dx = 0.
      if (disc_.size() > first) disc_rows_.push_back({dy, -disc_[first].x, first});
    }
    assign_populated(nodes_, n, Node{});
    assign_populated(flood_, n, decltype(flood_)::value_type{0});
    search_id_ = 0;
    field_stamp_ = 0;
    enclosed_.reset();
  }
  inflation_ = static_cast<float>(config_.inflation_radius);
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

  const auto [lo, hi] = bounds_cells();
  const bool bounds_changed = lo != bounds_lo_ || hi != bounds_hi_;
  const CellIndex old_lo = bounds_lo_;
  const CellIndex old_hi = bounds_hi_;
  bounds_lo_ = lo;
  bounds_hi_ = hi;

  const CellIndex grid_lo{0, 0};
  const CellIndex grid_hi{width_ - 1, height_ - 1};
  const std::optional<std::span<const int>> changes =
      field_stamp_ == grid.stamp() ? grid.occupied_changes_since(field_version_) : std::nullopt;
  field_stamp_ = grid.stamp();
  field_version_ = grid.occupied_version();
  if (!changes) {
    const CellIndex tlo = grid.touched_min();
    const CellIndex thi = grid.touched_max();
    assign_populated(occupied_, n, decltype(occupied_)::value_type{0});
    for (int y = tlo.y; y <= thi.y; ++y) {
      for (int x = tlo.x; x <= thi.x; ++x) {
        const int i = y * width_ + x;
        occupied_[at(i)] = grid.occupied(i) ? 1 : 0;
      }
    }
    resize_populated(dist_, n);
    resize_populated(pass_, n);
    resize_populated(cost_, n);
    recompute_field(grid, grid_lo, grid_hi);
    refresh_cells(grid_lo, grid_hi);
    return;
  }

  // Incremental: the cells whose Occupied state differs from the snapshot (a cell may be logged twice, or
  // have gone back and forth).
  const int tiles_x = (width_ + FieldTile - 1) / FieldTile;
  const int tiles_y = (height_ + FieldTile - 1) / FieldTile;
  dirty_tiles_.assign(static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y), 0);
  added_.clear();
  int dirty = 0;
  for (const int i : *changes) {
    const std::uint8_t now = grid.occupied(i) ? 1 : 0;
    if (occupied_[at(i)] == now) continue;
    occupied_[at(i)] = now;
    if (now != 0) {
      added_.push_back(i);
      continue;
    }
    // Cells up to disc_radius_ away may have had this cell as their nearest: recompute their tiles.
    const int x = i % width_;
    const int y = i / width_;
    const int tx0 = std::max(0, x - disc_radius_) / FieldTile;
    const int tx1 = std::min(width_ - 1, x + disc_radius_) / FieldTile;
    const int ty0 = std::max(0, y - disc_radius_) / FieldTile;
    const int ty1 = std::min(height_ - 1, y + disc_radius_) / FieldTile;
    for (int ty = ty0; ty <= ty1; ++ty) {
      for (int tx = tx0; tx <= tx1; ++tx) {
        std::uint8_t& t = dirty_tiles_[at(ty * tiles_x + tx)];
        dirty += t == 0 ? 1 : 0;
        t = 1;
      }
    }
  }
  if (4 * dirty > tiles_x * tiles_y) {
    recompute_field(grid, grid_lo, grid_hi);
    refresh_cells(grid_lo, grid_hi);
    return;
  }
  const auto tile_box = [&](int tx, int ty) {
    const CellIndex a{tx * FieldTile, ty * FieldTile};
    return std::pair{a, CellIndex{std::min(width_, a.x + FieldTile) - 1, std::min(height_, a.y + FieldTile) - 1}};
  };
  // New cells first: a dirty tile is then overwritten with its exact values (they are among its sources).
  for (const int i : added_) stamp_disc(i % width_, i / width_);
  for (int ty = 0; ty < tiles_y && dirty > 0; ++ty) {
    for (int tx = 0; tx < tiles_x; ++tx) {
      if (dirty_tiles_[at(ty * tiles_x + tx)] == 0) continue;
      const auto [a, b] = tile_box(tx, ty);
      recompute_field(grid, a, b);
      refresh_cells(a, b);
    }
  }
  if (bounds_changed) refresh_pass_between(old_lo, old_hi);
  for (const int i : added_) {
    const int x = i % width_;
    const int y = i / width_;
    refresh_cells({std::max(0, x - disc_radius_), std::max(0, y - disc_radius_)},
                  {std::min(width_ - 1, x + disc_radius_), std::min(height_ - 1, y + disc_radius_)});
  }
  if (!unknown_.empty()) refresh_cost(grid_lo, grid_hi);  // the Unknown cells change everywhere
}

std::pair<CellIndex, CellIndex> PathPlanner::bounds_cells() const {
  // The cells whose centre lies inside. fmin/fmax before the cast: far or non-finite bounds must not
  // overflow the int.
  if (!bounds_) return {CellIndex{0, 0}, CellIndex{width_ - 1, height_ - 1}};
  const auto cell = [](double v, int count) { return static_cast<int>(std::fmin(std::fmax(v, -1.0), count)); };
  return {CellIndex{cell(std::ceil((bounds_->min.x - origin_.x) / resolution_ - 0.5), width_),
                    cell(std::ceil((bounds_->min.y - origin_.y) / resolution_ - 0.5), height_)},
          CellIndex{cell(std::floor((bounds_->max.x - origin_.x) / resolution_ - 0.5), width_),
                    cell(std::floor((bounds_->max.y - origin_.y) / resolution_ - 0.5), height_)}};
}

bool PathPlanner::news_since_plan(const OccupancyGrid& grid, Vec2 robot) const {
  if (plan_.status != PlanStatus::Found || field_stamp_ != grid.stamp()) return true;
  // Only a robot on its path may keep it: from beside it (pushed off by a teammate, escaping a wall) the
  // best way may be another.
  double nearest = std::numeric_limits<double>::infinity();
  std::size_t at_k = progress_;
  for (std::size_t k = progress_; k < plan_.points.size(); ++k) {
    const double d = distance(robot, plan_.points[k]);
    if (d < nearest) {
      nearest = d;
      at_k = k;
    }
  }
  if (nearest > OnPathDistance * resolution_) return true;
  if (bounds_cells() != std::pair{bounds_lo_, bounds_hi_}) return true;
  const std::optional<std::span<const int>> changes = grid.occupied_changes_since(field_version_);
  if (!changes) return true;
  // A cell changes the field only within cost_range of it (plus a cell: diagonal steps pass between path
  // points). A new one matters if the rest of the path passes there (its cost rose). A cleared one matters if
  // a way through there could be cheaper than the rest of the path: such a way costs at least its straight
  // length (every step costs >= its length).
  const double reach = config_.cost_range + resolution_;
  const double remaining = path_cost_.back() - path_cost_[at_k];
  const Vec2 goal = plan_.points.back();
  for (const int i : *changes) {
    const bool now = grid.occupied(i);
    if (occupied_[at(i)] == (now ? 1 : 0)) continue;
    const Vec2 c = grid.centre({i % width_, i / width_});
    if (!now) {
      const double via = std::max(0.0, distance(robot, c) - reach) + std::max(0.0, distance(c, goal) - reach);
      if (via < remaining) return true;
      continue;
    }
    for (std::size_t k = progress_; k < plan_.points.size(); ++k) {
      if (distance(c, plan_.points[k]) < reach) return true;
    }
  }
  return false;
}

void PathPlanner::recompute_field(const OccupancyGrid& grid, CellIndex lo, CellIndex hi) {
  const auto cap = static_cast<float>(config_.cost_range);
  for (int y = lo.y; y <= hi.y; ++y) {
    std::fill(dist_.begin() + y * width_ + lo.x, dist_.begin() + y * width_ + hi.x + 1, cap);
  }
  // Sources: the Occupied cells within disc_radius_ of the box (none outside the touched box).
  const CellIndex tlo = grid.touched_min();
  const CellIndex thi = grid.touched_max();
  const int sx0 = std::max({0, lo.x - disc_radius_, tlo.x});
  const int sx1 = std::min({width_ - 1, hi.x + disc_radius_, thi.x});
  const int sy0 = std::max({0, lo.y - disc_radius_, tlo.y});
  const int sy1 = std::min({height_ - 1, hi.y + disc_radius_, thi.y});
  for (int y = sy0; y <= sy1; ++y) {
    for (int x = sx0; x <= sx1; ++x) {
      const int i = y * width_ + x;
      if (!grid.occupied(i)) continue;
      // An interior cell is never the nearest Occupied cell of a free cell: one of its 4-neighbours is
      // nearer. Its own value is 0.
      const bool interior = x > 0 && y > 0 && x + 1 < width_ && y + 1 < height_ && grid.occupied(i - 1) &&
                            grid.occupied(i + 1) && grid.occupied(i - width_) && grid.occupied(i + width_);
      if (interior) {
        if (x >= lo.x && x <= hi.x && y >= lo.y && y <= hi.y) dist_[at(i)] = 0.0F;
        continue;
      }
      for (const DiscRow& row : disc_rows_) {
        const int ny = y + row.dy;
        if (ny < lo.y || ny > hi.y) continue;
        const int dx0 = std::max(-row.half_width, lo.x - x);
        const int dx1 = std::min(row.half_width, hi.x - x);
        float* d = &dist_[at(ny * width_ + x)];
        const float* dd = &disc_dist_[row.first + static_cast<std::size_t>(row.half_width)];
        for (int dx = dx0; dx <= dx1; ++dx) d[dx] = std::min(d[dx], dd[dx]);
      }
    }
  }
}

void PathPlanner::stamp_disc(int x, int y) {
  for (const DiscRow& row : disc_rows_) {
    const int ny = y + row.dy;
    if (ny < 0 || ny >= height_) continue;
    const int dx0 = std::max(-row.half_width, -x);
    const int dx1 = std::min(row.half_width, width_ - 1 - x);
    float* d = &dist_[at(ny * width_ + x)];
    const float* dd = &disc_dist_[row.first + static_cast<std::size_t>(row.half_width)];
    for (int dx = dx0; dx <= dx1; ++dx) d[dx] = std::min(d[dx], dd[dx]);
  }
}

void PathPlanner::refresh_pass(CellIndex lo, CellIndex hi) {
  // Passable: inside the bounds, not the outermost ring (neighbours of a passable cell are always on the
  // grid), clear of the inflation. Row by row: the first two are ranges of x.
  const int x0 = std::max({lo.x, 1, bounds_lo_.x});
  const int x1 = std::min({hi.x, width_ - 2, bounds_hi_.x});
  for (int y = lo.y; y <= hi.y; ++y) {
    std::uint8_t* row = &pass_[at(y * width_)];
    const float* d = &dist_[at(y * width_)];
    const bool row_in = y >= std::max(1, bounds_lo_.y) && y <= std::min(height_ - 2, bounds_hi_.y);
    for (int x = lo.x; x <= hi.x; ++x) {
      row[x] = row_in && x >= x0 && x <= x1 && d[x] >= inflation_ ? 1 : 0;
    }
  }
}

void PathPlanner::refresh_cells(CellIndex lo, CellIndex hi) {
  refresh_pass(lo, hi);
  refresh_cost(lo, hi);
}

void PathPlanner::refresh_cost(CellIndex lo, CellIndex hi) {
  const auto gain = static_cast<float>(config_.cost_gain);
  const auto range = static_cast<float>(config_.cost_range);
  const auto inv_range = 1.0F / range;
  const auto unknown_cost = static_cast<float>(config_.unknown_cost);
  const auto continuation_cost = static_cast<float>(config_.continuation_cost);
  const bool continuations = continuation_.size() == cost_.size();
  for (int y = lo.y; y <= hi.y; ++y) {
    const std::size_t row = at(y * width_);
    for (int x = lo.x; x <= hi.x; ++x) {
      const std::size_t i = row + at(x);
      const float d = dist_[i];
      float per_unit = 1.0F;
      if (d < range) per_unit += gain * (1.0F / d - inv_range);  // inf in Occupied cells, never entered
      if (!unknown_.empty() && unknown_[i] != 0) per_unit += unknown_cost;
      if (continuations && continuation_[i] != 0) per_unit += continuation_cost;
      cost_[i] = per_unit;
    }
  }
}

void PathPlanner::refresh_pass_between(CellIndex old_lo, CellIndex old_hi) {
  // Only cells inside exactly one of the two boxes change: refresh the union's cells outside the
  // intersection (refreshing a cell inside neither is harmless).
  const CellIndex u_lo{std::max(0, std::min(old_lo.x, bounds_lo_.x)), std::max(0, std::min(old_lo.y, bounds_lo_.y))};
  const CellIndex u_hi{std::min(width_ - 1, std::max(old_hi.x, bounds_hi_.x)),
                       std::min(height_ - 1, std::max(old_hi.y, bounds_hi_.y))};
  const CellIndex i_lo{std::max(old_lo.x, bounds_lo_.x), std::max(old_lo.y, bounds_lo_.y)};
  const CellIndex i_hi{std::min(old_hi.x, bounds_hi_.x), std::min(old_hi.y, bounds_hi_.y)};
  for (int y = u_lo.y; y <= u_hi.y; ++y) {
    if (y < i_lo.y || y > i_hi.y || i_lo.x > i_hi.x) {
      refresh_pass({u_lo.x, y}, {u_hi.x, y});
      continue;
    }
    if (u_lo.x < i_lo.x) refresh_pass({u_lo.x, y}, {i_lo.x - 1, y});
    if (i_hi.x < u_hi.x) refresh_pass({i_hi.x + 1, y}, {u_hi.x, y});
  }
}

void PathPlanner::open_escape(const OccupancyGrid& grid, Vec2 start) {
  // Inflated (not Occupied, not out-of-bounds) cells near the start: a robot close to a wall may leave.
  escaped_.clear();
  const double r = config_.start_escape_radius;
  const CellIndex lo = grid.clamped_cell_of(start - Vec2{r, r});
  const CellIndex hi = grid.clamped_cell_of(start + Vec2{r, r});
  for (int y = std::max(1, lo.y); y <= std::min(height_ - 2, hi.y); ++y) {
    for (int x = std::max(1, lo.x); x <= std::min(width_ - 2, hi.x); ++x) {
      const int i = y * width_ + x;
      const Vec2 q = grid.centre({x, y}) - start;
      if (pass_[at(i)] == 0 && masked_dist(i) > 0.0F && dot(q, q) <= r * r) {
        pass_[at(i)] = 1;
        escaped_.push_back(i);
      }
    }
  }
}

void PathPlanner::close_escape() {
  for (const int i : escaped_) pass_[at(i)] = 0;
  escaped_.clear();
}

void PathPlanner::add_turn_cost(const OccupancyGrid& grid, Vec2 start, double heading) {
  turned_.clear();
  const double r = config_.turn_cost_radius;
  const double per_length = config_.turn_cost / r;
  const Vec2 ahead{std::cos(heading), std::sin(heading)};
  const CellIndex lo = grid.clamped_cell_of(start - Vec2{r, r});
  const CellIndex hi = grid.clamped_cell_of(start + Vec2{r, r});
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const Vec2 q = grid.centre({x, y}) - start;
      const double d = norm(q);
      if (d > r || d < 1e-9) continue;
      const int i = y * width_ + x;
      const float before = cost_[at(i)];
      turned_.emplace_back(i, before);
      cost_[at(i)] = before + static_cast<float>(per_length * 0.5 * (1.0 - dot(q, ahead) / d));
    }
  }
}

void PathPlanner::remove_turn_cost() {
  for (const auto& [i, before] : turned_) cost_[at(i)] = before;
  turned_.clear();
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

void PathPlanner::remember_enclosed(int goal) {
  // The region is the cells the flood stamped with this search's id; no search runs while the proof is used.
  enclosed_ = EnclosedGoal{goal, search_id_, field_stamp_, field_version_, bounds_lo_, bounds_hi_};
}

bool PathPlanner::still_enclosed(const OccupancyGrid& grid, int goal, CellIndex start) {
  if (!enclosed_ || enclosed_->goal != goal || enclosed_->stamp != grid.stamp() ||
      enclosed_->bounds_lo != bounds_lo_ || enclosed_->bounds_hi != bounds_hi_) {
    return false;
  }
  const auto in_region = [this](int x, int y) {
    return x >= 0 && y >= 0 && x < width_ && y < height_ && flood_[at(y * width_ + x)] == enclosed_->search;
  };
  // A cell can only have become passable if an Occupied cell within the inflation radius of it was cleared
  // since; it matters if it is next to the region.
  const std::optional<std::span<const int>> changes = grid.occupied_changes_since(enclosed_->version);
  if (!changes) return false;
  const int reach = static_cast<int>(std::ceil(config_.inflation_radius / resolution_)) + 1;
  for (const int i : *changes) {
    if (grid.occupied(i)) continue;
    const int x = i % width_;
    const int y = i / width_;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        if (in_region(x + dx, y + dy)) return false;
      }
    }
  }
  // The robot in the region (it got through a gap the inflation closes), or the cells this plan opened
  // around its start (open_escape) next to it.
  if (in_region(start.x, start.y)) return false;
  for (const int e : escaped_) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (in_region(e % width_ + dx, e / width_ + dy)) return false;
      }
    }
  }
  enclosed_->version = field_version_;  // still enclosed as of now: later changes are looked at from here
  return true;
}

const Plan& PathPlanner::plan(const OccupancyGrid& grid, Vec2 start, Vec2 goal, Tick tick,
                              std::optional<double> heading) {
  plan_ = Plan{};
  plan_.requested_goal = goal;
  plan_.goal = goal;
  plan_.tick = tick;
  kept_tick_ = tick;
  kept_position_ = start;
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
  if (masked_dist(s) <= 0.0F) {
    plan_.status = PlanStatus::Unreachable;
    plan_.reason = "start in an occupied or out-of-bounds cell";
    return plan_;
  }
  open_escape(grid, start);
  if (heading && config_.turn_cost > 0.0 && std::isfinite(*heading)) add_turn_cost(grid, start, *heading);
  search(grid, start, *start_cell, goal);
  remove_turn_cost();
  close_escape();
  return plan_;
}

void PathPlanner::search(const OccupancyGrid& grid, Vec2 start, CellIndex start_cell, Vec2 goal) {
  const int s = grid.index(start_cell);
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
      return;
    }
    t = *snapped;
    plan_.goal_snapped = true;
    plan_.reason += "goal blocked, snapped to the nearest free cell";
  }
  if (plan_.goal_snapped) plan_.goal = grid.centre({t % width_, t / width_});
  if (still_enclosed(grid, t, start_cell)) {
    plan_.status = PlanStatus::Unreachable;
    plan_.reason += "the goal's region is enclosed (unknown cells free)";
    return;
  }
  enclosed_.reset();

  // A* from the start, interleaved (once A* has closed FloodDelay nodes) with a breadth-first flood from the
  // goal: an enclosed goal is proved unreachable when its (small) region is exhausted, instead of after A*
  // has searched everything else. Most plans end before the flood would start; it changes no path.
  ++search_id_;
  if (search_id_ > MaxSearchId) {  // wrapped: clear the stamps once
    std::fill(nodes_.begin(), nodes_.end(), Node{});
    std::fill(flood_.begin(), flood_.end(), 0U);
    search_id_ = 1;
  }
  const int tx = t % width_;
  const int ty = t / width_;
  const auto res = static_cast<float>(resolution_);
  // Octile distance, plus the tie-break: the node's distance (cells) from the start-goal line, weighted.
  const int sx = start_cell.x;
  const int sy = start_cell.y;
  const float line_weight =
      static_cast<float>(config_.line_tie_break) * res /
      std::max(1.0F, std::hypot(static_cast<float>(sx - tx), static_cast<float>(sy - ty)));
  const auto heuristic = [&](int x, int y) {
    const int dx = std::abs(x - tx);
    const int dy = std::abs(y - ty);
    const int lo = std::min(dx, dy);
    const int hi = std::max(dx, dy);
    const float octile =
        res * (static_cast<float>(hi - lo) + static_cast<float>(Sqrt2) * static_cast<float>(lo));
    return octile + line_weight * static_cast<float>(std::abs((x - tx) * (sy - ty) - (sx - tx) * (y - ty)));
  };
  const auto offset = [this](std::size_t m) { return Moves[m].y * width_ + Moves[m].x; };
  const std::array<int, 4> straight = {offset(0), offset(1), offset(2), offset(3)};  // for the flood
  const int budget = config_.max_expansions > 0 ? config_.max_expansions : width_ * height_;
  const float diagonal_len = res * static_cast<float>(Sqrt2);

  heap_.clear();
  flood_queue_.clear();
  std::size_t flood_head = 0;
  bool connected = false;  // the flood met the A* frontier: stop flooding
  flood_[static_cast<std::size_t>(t)] = search_id_;
  flood_queue_.push_back(t);
  nodes_[at(s)] = Node{0.0F, search_id_ << TagIdShift};
  const float h_start = heuristic(start_cell.x, start_cell.y);
  heap_.push_back({heap_key(h_start, h_start), s, static_cast<std::uint16_t>(start_cell.x),
                   static_cast<std::uint16_t>(start_cell.y)});
  bool found = false;
  bool goal_enclosed = false;
  int expansions = 0;
  // The arrays as raw pointers: the heap's pushes would otherwise make the compiler reload them each time.
  const std::uint8_t* const pass = pass_.data();
  Node* const nodes = nodes_.data();
  const float* const cost = cost_.data();
  std::uint32_t* const flood = flood_.data();
  const std::uint32_t seen_tag = search_id_;               // tag >> TagIdShift of a node this search reached
  const std::uint32_t closed_tag = 2U * search_id_ + 1U;  // tag >> TagClosedShift of one it closed
  const int width = width_;
  while (!heap_.empty()) {
    for (int k = 0; k < FloodSteps && !connected && expansions >= FloodDelay; ++k) {
      if (flood_head == flood_queue_.size()) {
        goal_enclosed = true;
        break;
      }
      const int f = flood_queue_[flood_head++];
      // Four neighbours suffice: a diagonal move needs both cells beside it passable, so the two cells it
      // joins are joined by straight moves too; the region is the same and each cell costs half.
      for (std::size_t m = 0; m < 4; ++m) {
        if (pass[at(f + straight[m])] == 0) continue;
        const auto nu = at(f + straight[m]);
        if ((nodes[nu].tag >> TagIdShift) == seen_tag) connected = true;
        if (flood[nu] == seen_tag) continue;
        flood[nu] = seen_tag;
        flood_queue_.push_back(f + straight[m]);
      }
    }
    if (goal_enclosed) break;
    const HeapEntry top = min_heap_pop(heap_);
    const auto ci = static_cast<std::size_t>(top.index);
    if ((nodes[ci].tag >> TagClosedShift) == closed_tag) continue;
    nodes[ci].tag |= TagClosed;
    if (top.index == t) {
      found = true;
      break;
    }
    if (++expansions > budget) break;
    const float gc = nodes[ci].g;
    const int from = top.index;
    const int top_x = top.x;
    const int top_y = top.y;
    // One neighbour, written out for each move so that its offsets are constants; a diagonal needs both
    // corner cells.
    const auto relax = [&](int dx, int dy, std::uint32_t move, float len) __attribute__((always_inline)) {
      const int ni = from + dy * width + dx;
      const auto nu = at(ni);
      if (pass[nu] == 0) return;
      if (dx != 0 && dy != 0 && (pass[at(from + dx)] == 0 || pass[at(from + dy * width)] == 0)) return;
      Node& node = nodes[nu];
      const std::uint32_t tag = node.tag;
      if ((tag >> TagClosedShift) == closed_tag) return;
      const float gn = gc + len * cost[nu];
      if ((tag >> TagIdShift) == seen_tag && node.g <= gn) return;
      node.tag = (seen_tag << TagIdShift) | TagHasParent | move;
      if (flood[nu] == seen_tag) connected = true;
      node.g = gn;
      const float h = heuristic(top_x + dx, top_y + dy);
      min_heap_push(heap_, HeapEntry{heap_key(gn + h, h), ni, static_cast<std::uint16_t>(top_x + dx),
                                     static_cast<std::uint16_t>(top_y + dy)});
    };
    relax(Moves[0].x, Moves[0].y, 0, res);
    relax(Moves[1].x, Moves[1].y, 1, res);
    relax(Moves[2].x, Moves[2].y, 2, res);
    relax(Moves[3].x, Moves[3].y, 3, res);
    relax(Moves[4].x, Moves[4].y, 4, diagonal_len);
    relax(Moves[5].x, Moves[5].y, 5, diagonal_len);
    relax(Moves[6].x, Moves[6].y, 6, diagonal_len);
    relax(Moves[7].x, Moves[7].y, 7, diagonal_len);
  }
  plan_.expansions = expansions;
  if (goal_enclosed) remember_enclosed(t);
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
    return;
  }
  std::vector<int> cells;
  // The parents back from the goal: each node's move, undone.
  for (int i = t;; i -= offset(nodes_[at(i)].tag & TagMove)) {
    cells.push_back(i);
    if ((nodes_[at(i)].tag & TagHasParent) == 0) break;
  }
  std::reverse(cells.begin(), cells.end());
  plan_.points.push_back(start);
  path_cost_.assign(1, 0.0F);
  for (std::size_t k = 1; k + 1 < cells.size(); ++k) {
    plan_.points.push_back(grid.centre({cells[k] % width_, cells[k] / width_}));
    path_cost_.push_back(nodes_[at(cells[k])].g);
  }
  plan_.points.push_back(plan_.goal);
  path_cost_.push_back(nodes_[at(t)].g);
  for (std::size_t k = 1; k < plan_.points.size(); ++k) {
    plan_.length += distance(plan_.points[k - 1], plan_.points[k]);
  }
  plan_.status = PlanStatus::Found;
}

double PathPlanner::obstacle_distance(Vec2 p) const {
  if (dist_.empty()) return config_.cost_range;
  const double fx = std::floor((p.x - origin_.x) / resolution_);
  const double fy = std::floor((p.y - origin_.y) / resolution_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return 0.0;
  return masked_dist(static_cast<int>(fy) * width_ + static_cast<int>(fx));
}

bool PathPlanner::blocked(Vec2 p) const {
  return obstacle_distance(p) < config_.inflation_radius;
}

void PathPlanner::set_line_tie_break(double weight) {
  assert(weight >= 0.0 && "line_tie_break must be >= 0");
  config_.line_tie_break = weight;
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

bool PathPlanner::occupied_near(const OccupancyGrid& grid, Vec2 p,
                                const std::optional<std::span<const int>>& changes) const {
  const std::optional<CellIndex> c = grid.cell_of(p);
  if (!c) return false;
  if (changes && changes->size() <= MaxChangesLooked) {
    // p's cell was not blocked at the last plan (the caller checks): no Occupied cell was within the
    // inflation disc then, so one that is now has changed since.
    for (const int i : *changes) {
      if (!grid.occupied(i)) continue;
      const int dx = i % width_ - c->x;
      const int dy = i / width_ - c->y;
      if (resolution_ * std::hypot(dx, dy) < config_.inflation_radius) return true;
    }
    return false;
  }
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
  if (period_due(tick) && (!config_.period_needs_news || news_since_plan(grid, pose.position) ||
                           distance(pose.position, kept_position_) < MinPeriodProgress)) {
    return ReplanReason::Period;
  }
  if (plan_.status != PlanStatus::Found) return ReplanReason::None;
  const std::vector<Vec2>& pts = plan_.points;
  const std::optional<std::span<const int>> changes =
      field_stamp_ == grid.stamp() ? grid.occupied_changes_since(field_version_) : std::nullopt;
  double nearest = std::numeric_limits<double>::infinity();
  double ahead = 0.0;
  for (std::size_t k = progress_; k < pts.size(); ++k) {
    if (k > progress_) ahead += distance(pts[k - 1], pts[k]);
    if (ahead > config_.blocked_check_ahead) break;
    nearest = std::min(nearest, distance(pose.position, pts[k]));
    // Only cells that were clear at planning time: the escape from a wall near the start is not news.
    if (!blocked(pts[k]) && distance(pose.position, pts[k]) > config_.start_escape_radius &&
        occupied_near(grid, pts[k], changes)) {
      return ReplanReason::PathBlocked;
    }
  }
  if (nearest > config_.off_path_distance) return ReplanReason::OffPath;
  return ReplanReason::None;
}

void PathPlanner::run_pending(const OccupancyGrid& grid) {
  if (!pending_) return;
  const PendingPlan p = *pending_;
  pending_.reset();
  plan(grid, p.start, p.goal, p.tick, p.heading);
}

PlannerStep PathPlanner::step(const OccupancyGrid& grid, const Pose2& pose, Vec2 goal, Tick tick) {
  PlannerStep out;
  run_pending(grid);
  out.replanned = replan_reason(grid, pose, goal, tick);
  if (out.replanned != ReplanReason::None && config_.defer_plans) {
    pending_ = PendingPlan{pose.position, goal, tick, pose.heading_rad};
  } else if (out.replanned != ReplanReason::None) {
    plan(grid, pose.position, goal, tick, pose.heading_rad);
  } else if (period_due(tick)) {
    // Kept for want of news: the next look is a period from now, and the robot must have moved on by then.
    kept_tick_ = tick;
    kept_position_ = pose.position;
  }
  out.status = plan_.status;
  out.subgoal = subgoal(pose);
  return out;
}

}  // namespace tbots::navigation
