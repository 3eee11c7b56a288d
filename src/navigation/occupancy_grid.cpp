#include "tbots/navigation/occupancy_grid.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "tbots/core/populated_vector.hpp"

namespace tbots::navigation {
namespace {

// A tick in the 32 bits the grid keeps (ticks are cycles of one run: far below 2^31).
std::int32_t tick32(Tick t) {
  return static_cast<std::int32_t>(std::clamp<Tick>(t, 0, std::numeric_limits<std::int32_t>::max()));
}

// Row-major cell index as a container index (grids are at most 4000 x 4000 cells, so ints do not overflow).
std::size_t at(int index) {
  return static_cast<std::size_t>(index);
}

Status fail(const std::string& what) {
  return Error{"OccupancyGridConfig", what};
}

// Bounding box (min, max corners) of the sector of radii [inner, outer] and half-angle `half` round
// `direction_rad` from `apex` (with the apex): both edges' ends and the cardinal extremes inside the angles.
std::pair<Vec2, Vec2> sector_box(Vec2 apex, double direction_rad, double half, double inner, double outer) {
  Vec2 lo = apex;
  Vec2 hi = apex;
  const auto grow = [&](Vec2 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  };
  for (const double side : {half, -half}) {
    grow(apex + unit(direction_rad + side) * inner);
    grow(apex + unit(direction_rad + side) * outer);
  }
  for (int k = 0; k < 4; ++k) {
    const double cardinal = k * Pi / 2.0;
    if (std::abs(wrap_pi(cardinal - direction_rad)) <= half) grow(apex + unit(cardinal) * outer);
  }
  return {lo, hi};
}

}  // namespace

const char* to_string(CellState state) {
  switch (state) {
    case CellState::Unknown:
      return "Unknown";
    case CellState::Free:
      return "Free";
    case CellState::Occupied:
      return "Occupied";
  }
  return "?";
}

Status OccupancyGridConfig::validate() const {
  if (!(resolution > 0.0)) return fail("resolution must be > 0");
  if (!(size.x >= 10.0 * resolution && size.y >= 10.0 * resolution)) return fail("size must be >= 10 cells");
  if (size.x / resolution > 4000.0 || size.y / resolution > 4000.0) {
    return fail("grid larger than 4000 cells");
  }
  const auto angle_ok = [](double a) { return a > 0.0 && a < Pi / 2.0; };
  if (!angle_ok(cone_half_angle_rad) || !angle_ok(carve_half_angle_rad) ||
      !angle_ok(collision_half_angle_rad)) {
    return fail("half angles must be in (0, pi/2)");
  }
  if (!(sensor_offset >= 0.0)) return fail("sensor_offset must be >= 0");
  if (!(far_value > 0.0 && far_value < max_value)) return fail("need 0 < far_value < max_value");
  if (!(carve_max_range > 0.0 && carve_value_margin >= 0.0 && carve_margin >= 0.0)) {
    return fail("carve ranges and margins must be >= 0");
  }
  if (!(hit_full_range > 0.0 && hit_max_range > hit_full_range)) {
    return fail("need 0 < hit_full_range < hit_max_range");
  }
  if (!(hit_cell_max > 0.0)) return fail("hit_cell_max must be > 0");
  if (!(hit_depth >= 0.0)) return fail("hit_depth must be >= 0");
  if (!(axis_weight > 0.0 && edge_weight > 0.0 && arc_weight >= 0.0 && known_weight >= 0.0)) {
    return fail("candidate weights must be > 0 (arc, known >= 0)");
  }
  if (!(hit_mass > 0.0 && belief_gain >= 0.0)) return fail("hit_mass > 0, belief_gain >= 0");
  if (!std::isfinite(continuation_gap)) return fail("continuation_gap must be finite");
  if (!(explain_value_sigma >= 0.0 && explain_sigma > 0.0)) {
    return fail("explain_value_sigma >= 0, explain_sigma > 0");
  }
  if (!(miss < 0.0 && body_miss < 0.0)) return fail("miss and body_miss must be < 0");
  if (!(body_free_radius >= 0.0)) return fail("body_free_radius must be >= 0");
  if (!(teammate_free_radius >= 0.0)) return fail("teammate_free_radius must be >= 0");
  if (!(collision_hit > 0.0 && collision_range > RobotRadius)) {
    return fail("collision_hit > 0, collision_range > 0.5");
  }
  if (!(min_level < free_level && free_level < 0.0 && 0.0 < occupied_level &&
        occupied_level < transient_max_level && transient_max_level <= max_level)) {
    return fail("need min_level < free_level < 0 < occupied_level < transient_max_level <= max_level");
  }
  if (persistence_span < 1) return fail("persistence_span must be >= 1");
  if (hold_ticks < 0) return fail("hold_ticks must be >= 0");
  if (!(decay_per_tick >= 0.0 && persistent_decay_per_tick >= 0.0 && free_decay_per_tick >= 0.0)) {
    return fail("decay rates must be >= 0");
  }
  if (decay_period < 1) return fail("decay_period must be >= 1");
  return ok_status();
}

OccupancyGrid::OccupancyGrid(OccupancyGridConfig config)
    : config_(config), occupied_level_(static_cast<float>(config.occupied_level)) {
  assert(config_.validate().ok() && "OccupancyGrid: invalid config");
  width_ = static_cast<int>(std::ceil(config_.size.x / config_.resolution));
  height_ = static_cast<int>(std::ceil(config_.size.y / config_.resolution));
}

void OccupancyGrid::initialise(Vec2 centre) {
  origin_ = centre - half_extent();
  const auto n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  assign_populated(cells_, n, 0.0F);
  assign_populated(occupied_bits_, (n + 63) / 64, std::uint64_t{0});
  assign_populated(persistent_, n, std::uint8_t{0});
  assign_populated(first_hit_, n, decltype(first_hit_)::value_type{0});
  assign_populated(last_hit_, n, decltype(last_hit_)::value_type{-1});
  touched_min_ = {width_, height_};
  touched_max_ = {-1, -1};
  occupied_count_ = 0;
  ++occupied_version_;
  changes_.clear();
  changes_base_ = occupied_version_;
  stamp_.renew();
  last_decay_.reset();
  initialised_ = true;
}

std::optional<CellIndex> OccupancyGrid::cell_of(Vec2 p) const {
  const double fx = std::floor((p.x - origin_.x) / config_.resolution);
  const double fy = std::floor((p.y - origin_.y) / config_.resolution);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return std::nullopt;
  return CellIndex{static_cast<int>(fx), static_cast<int>(fy)};
}

CellIndex OccupancyGrid::clamped_cell_of(Vec2 p) const {
  const double fx = std::clamp(std::floor((p.x - origin_.x) / config_.resolution), 0.0, width_ - 1.0);
  const double fy = std::clamp(std::floor((p.y - origin_.y) / config_.resolution), 0.0, height_ - 1.0);
  return {static_cast<int>(fx), static_cast<int>(fy)};
}

Vec2 OccupancyGrid::centre(CellIndex c) const {
  return {origin_.x + (c.x + 0.5) * config_.resolution, origin_.y + (c.y + 0.5) * config_.resolution};
}

CellState OccupancyGrid::state(CellIndex c) const {
  const float l = log_odds(c);
  if (l >= occupied_level_) return CellState::Occupied;
  if (l <= static_cast<float>(config_.free_level)) return CellState::Free;
  return CellState::Unknown;
}

CellState OccupancyGrid::state_at(Vec2 p) const {
  if (!initialised_) return CellState::Unknown;
  const std::optional<CellIndex> c = cell_of(p);
  return c ? state(*c) : CellState::Unknown;
}

void OccupancyGrid::touch(CellIndex c) {
  touched_min_ = {std::min(touched_min_.x, c.x), std::min(touched_min_.y, c.y)};
  touched_max_ = {std::max(touched_max_.x, c.x), std::max(touched_max_.y, c.y)};
}

void OccupancyGrid::set_log_odds(CellIndex c, float value) {
  assert(initialised_ && in_grid(c));
  const int i = index(c);
  const auto u = static_cast<std::size_t>(i);
  persistent_[u] = value > 0.0F ? 1 : 0;
  if (value > 0.0F) {
    first_hit_[u] = tick32(now_);
    last_hit_[u] = tick32(now_);
  }
  add(i, value - cells_[u], false);
  touch(c);
}

void OccupancyGrid::add(int index, float delta, bool evidence) {
  const auto u = static_cast<std::size_t>(index);
  float& l = cells_[u];
  const bool was = l >= occupied_level_;
  if (delta > 0.0F && evidence) {
    if (last_hit_[u] < 0) {
      first_hit_[u] = tick32(now_);
    } else if (now_ - first_hit_[u] >= config_.persistence_span) {
      persistent_[u] = 1;
    }
    last_hit_[u] = tick32(now_);
  }
  const auto top = static_cast<float>(persistent_[u] != 0 ? config_.max_level : config_.transient_max_level);
  l = std::clamp(l + delta, static_cast<float>(config_.min_level),
                 std::max(top, std::min(l, static_cast<float>(config_.max_level))));
  if (l <= 0.0F && evidence && delta < 0.0F) {
    // Proved free: a later hit starts a new episode (a teammate passing again is not a wall).
    persistent_[u] = 0;
    last_hit_[u] = -1;
  }
  const bool is = l >= occupied_level_;
  if (was != is) {
    occupied_bits_[u / 64] ^= std::uint64_t{1} << (u % 64);
    occupied_count_ += is ? 1 : -1;
    if (changes_.size() == ChangeLogCapacity) {  // start over: older versions now need a full look
      changes_.clear();
      changes_base_ = occupied_version_;
    }
    changes_.push_back(index);
    ++occupied_version_;
  }
}

std::optional<std::span<const int>> OccupancyGrid::occupied_changes_since(std::uint64_t version) const {
  if (version < changes_base_ || version > occupied_version_) return std::nullopt;
  return std::span<const int>(changes_).subspan(static_cast<std::size_t>(version - changes_base_));
}

void OccupancyGrid::update(const Pose2& pose, const IrReadings& ir, Tick tick, bool collision,
                           bool reversing) {
  // A broken estimate (NaN) must not reach the index arithmetic.
  if (!std::isfinite(pose.position.x) || !std::isfinite(pose.position.y) ||
      !std::isfinite(pose.heading_rad)) {
    return;
  }
  if (!initialised_) initialise(pose.position);
  now_ = tick;
  if (!last_decay_) last_decay_ = tick;
  if (tick - *last_decay_ >= config_.decay_period) {
    decay(tick - *last_decay_);
    last_decay_ = tick;
  }
  free_body(pose.position, config_.body_free_radius);
  for (std::size_t i = 0; i < ir.size(); ++i) {
    if (!ir[i] || !std::isfinite(*ir[i])) continue;
    const double dir = pose.heading_rad + config_.ir_angles_rad[i];
    const Vec2 sensor = pose.position + unit(dir) * config_.sensor_offset;
    const double v = std::clamp(*ir[i], config_.far_value, config_.max_value);
    const double carve_range =
        std::min(config_.carve_max_range, 1.0 / (v + config_.carve_value_margin) - config_.carve_margin);
    // The arc cells first: carving must not clear the ray-end cells (a cell straddling the wall face has
    // its centre in front of the face). They are the first protected_ entries of arc_.
    arc_.clear();
    protected_ = 0;
    const double d = 1.0 / v;
    const double weight =
        d <= config_.hit_full_range
            ? 1.0
            : std::max(0.0, (config_.hit_max_range - d) / (config_.hit_max_range - config_.hit_full_range));
    if (*ir[i] > config_.far_value && weight > 0.0) collect_arc(sensor, dir, d, carve_range);
    if (carve_range > 0.0) carve(sensor, dir, carve_range);
    if (!arc_.empty()) mark_arc(weight);
  }
  if (collision) mark_collision(pose.position, reversing ? pose.heading_rad + Pi : pose.heading_rad);
}

void OccupancyGrid::free_body(Vec2 c, double radius) {
  // Only cells wholly inside the disc: a cell straddling the body edge may hold the wall being touched.
  const double half_diagonal = 0.5 * std::sqrt(2.0) * config_.resolution;
  const double r = radius - half_diagonal;
  if (r <= 0.0) return;
  const CellIndex lo = clamped_cell_of(c - Vec2{r, r});
  const CellIndex hi = clamped_cell_of(c + Vec2{r, r});
  const auto step = static_cast<float>(config_.body_miss);
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const Vec2 q = centre({x, y}) - c;
      if (dot(q, q) > r * r) continue;
      add(index({x, y}), step);
      touch({x, y});
    }
  }
}

void OccupancyGrid::carve(Vec2 sensor, double direction_rad, double range) {
  const double half = config_.carve_half_angle_rad;
  const Vec2 axis = unit(direction_rad);
  const auto [lo, hi] = sector_box(sensor, direction_rad, half, 0.0, range);
  const CellIndex a = clamped_cell_of(lo);
  const CellIndex b = clamped_cell_of(hi);
  const double cos_half = std::cos(half);
  const double r2 = range * range;
  const auto step = static_cast<float>(config_.miss);
  bool any = false;
  for (int y = a.y; y <= b.y; ++y) {
    for (int x = a.x; x <= b.x; ++x) {
      const Vec2 q = centre({x, y}) - sensor;
      const double q2 = dot(q, q);
      if (q2 >= r2) continue;
      const double along = dot(q, axis);
      if (along <= 0.0 || along * along < q2 * cos_half * cos_half) continue;
      const int i = index({x, y});
      if (std::any_of(arc_.begin(), arc_.begin() + static_cast<std::ptrdiff_t>(protected_),
                      [i](const ArcCell& e) { return e.index == i; })) {
        continue;
      }
      add(i, step);
      any = true;
    }
  }
  if (any) {
    touch(a);
    touch(b);
  }
}

void OccupancyGrid::collect_arc(Vec2 sensor, double direction_rad, double d, double carve_range) {
  const double half = config_.cone_half_angle_rad;
  const auto put = [&](CellIndex c, double prior) {
    const int i = index(c);
    for (ArcCell& e : arc_) {
      if (e.index == i) {
        e.prior = std::max(e.prior, prior);
        return;
      }
    }
    arc_.push_back({i, prior});
    touch(c);
  };
  const auto put_point = [&](Vec2 p, double prior) {
    if (const std::optional<CellIndex> c = cell_of(p)) put(*c, prior);
  };
  const double res = config_.resolution;
  const double e = d + config_.hit_depth;
  const double sigma_d = std::hypot(config_.explain_value_sigma * d * d, config_.explain_sigma);
  const double half_diagonal = 0.5 * std::sqrt(2.0) * res;
  const double inner = std::max(carve_range, d - 2.0 * sigma_d - half_diagonal);
  const double outer = d + 2.0 * sigma_d + half_diagonal;
  // Directions across the cone, spaced for half a cell at the outer radius: one sincos, then rotations.
  const int n = 1 + 2 * std::max(1, static_cast<int>(std::ceil(outer * half / (0.5 * res))));
  const double step = 2.0 * half / (n - 1);
  const Vec2 rot = unit(step);
  dirs_.resize(static_cast<std::size_t>(n));
  dirs_[0] = unit(direction_rad - half);
  for (std::size_t k = 1; k < dirs_.size(); ++k) {
    const Vec2 a = dirs_[k - 1];
    dirs_[k] = {a.x * rot.x - a.y * rot.y, a.x * rot.y + a.y * rot.x};
  }
  put_point(sensor + unit(direction_rad) * e, config_.axis_weight);
  put_point(sensor + unit(direction_rad + half) * e, config_.edge_weight);
  put_point(sensor + unit(direction_rad - half) * e, config_.edge_weight);
  protected_ = arc_.size();
  // Occupied cells around the arc may explain the reading, each by how likely its distance gives this d:
  // Gaussian in how far d lies outside the cell's span of distances, with the value noise (sigma_d =
  // sigma_v d^2) and the pose error. Not nearer than the carved range: the reading says those are free.
  // The cells that reach into the annular sector [inner, outer] x [-half, half] (a cell counts as the disc
  // of its half diagonal round its centre), found through the Occupied bits of the sector's bounding box.
  const auto [lo, hi] = sector_box(sensor, direction_rad, half, inner, outer);
  const Vec2 reach{half_diagonal, half_diagonal};
  const CellIndex a = clamped_cell_of(lo - reach);
  const CellIndex b = clamped_cell_of(hi + reach);
  const Vec2 axis = unit(direction_rad);
  for (int y = a.y; y <= b.y; ++y) {
    const int first = index({a.x, y});
    const int last = index({b.x, y});
    for (int w = first / 64; w <= last / 64; ++w) {
      std::uint64_t bits = occupied_bits_[static_cast<std::size_t>(w)];
      while (bits != 0) {
        const int i = w * 64 + std::countr_zero(bits);
        bits &= bits - 1;
        if (i < first || i > last) continue;
        const CellIndex c{i % width_, y};
        const Vec2 q = centre(c) - sensor;
        const double r = norm(q);
        if (r + half_diagonal < inner || r - half_diagonal > outer || r <= half_diagonal) continue;
        const double off_axis = std::atan2(std::abs(cross(axis, q)), dot(axis, q));
        if (off_axis > half + std::asin(half_diagonal / r)) continue;
        const double z = std::max(0.0, std::abs(r - d) - half_diagonal) / sigma_d;
        put(c, config_.known_weight * std::exp(-0.5 * z * z));
      }
    }
  }
  for (const Vec2 u : dirs_) put_point(sensor + u * e, config_.arc_weight);
}

void OccupancyGrid::mark_arc(double weight) {
  // Responsibilities: each candidate's share of "being the nearest obstacle" is its prior weight times its
  // current odds; the reading's evidence mass is split by them. A known obstacle that explains the reading
  // takes most of it (a door jamb at the cone edge leaves the doorway alone).
  double total = 0.0;
  for (ArcCell& c : arc_) {
    const double l = std::clamp(belief(c.index), -3.0, 3.0);
    c.prior *= std::exp(config_.belief_gain * l);
    total += c.prior;
  }
  if (!(total > 0.0)) return;
  const double mass = config_.hit_mass * weight;
  const double cap = config_.hit_cell_max * weight;
  for (const ArcCell& c : arc_) add(c.index, static_cast<float>(std::min(cap, mass * c.prior / total)));
}

double OccupancyGrid::belief(int cell) const {
  const auto own = static_cast<double>(cells_[static_cast<std::size_t>(cell)]);
  if (config_.continuation_gap < 0.0) return own;
  const int x = cell % width_;
  const int y = cell / width_;
  float nearby = 0.0F;  // the most believed of the 8 neighbours (0 if none is positive)
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const CellIndex n{x + dx, y + dy};
      if ((dx == 0 && dy == 0) || !in_grid(n)) continue;
      nearby = std::max(nearby, cells_[static_cast<std::size_t>(index(n))]);
    }
  }
  if (nearby < occupied_level_) return own;
  return std::max(own, static_cast<double>(nearby) - config_.continuation_gap);
}

void OccupancyGrid::mark_collision(Vec2 c, double direction_rad) {
  const double r = config_.collision_range;
  const CellIndex lo = clamped_cell_of(c - Vec2{r, r});
  const CellIndex hi = clamped_cell_of(c + Vec2{r, r});
  const Vec2 axis = unit(direction_rad);
  const double cos_half = std::cos(config_.collision_half_angle_rad);
  const auto step = static_cast<float>(config_.collision_hit);
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const Vec2 q = centre({x, y}) - c;
      const double q2 = dot(q, q);
      if (q2 > r * r || q2 < RobotRadius * RobotRadius) continue;
      const double along = dot(q, axis);
      if (along <= 0.0 || along * along < q2 * cos_half * cos_half) continue;
      add(index({x, y}), step);
      touch({x, y});
    }
  }
}

void OccupancyGrid::decay(Tick elapsed) {
  if (touched_max_.x < touched_min_.x) return;
  const auto fast = static_cast<float>(config_.decay_per_tick);
  const auto slow = static_cast<float>(config_.persistent_decay_per_tick);
  const auto recover = static_cast<float>(config_.free_decay_per_tick) * static_cast<float>(elapsed);
  for (int y = touched_min_.y; y <= touched_max_.y; ++y) {
    const int row = y * width_;
    for (int x = touched_min_.x; x <= touched_max_.x; ++x) {
      const auto u = at(row + x);
      const float l = cells_[u];
      if (l == 0.0F) continue;
      float next = 0.0F;
      if (l > 0.0F) {
        // Only the part of the elapsed time after the hold counts.
        const Tick idle = std::min(elapsed, now_ - last_hit_[u] - config_.hold_ticks);
        if (idle <= 0) continue;
        next = std::max(0.0F, l - (persistent_[u] != 0 ? slow : fast) * static_cast<float>(idle));
      } else {
        // What add(next - l) does to a negative cell (it stays below Occupied, no evidence), without the
        // call: most cells of the touched box are negative.
        next = std::min(0.0F, l + recover);
        cells_[u] = std::max(static_cast<float>(config_.min_level), l + (next - l));
        continue;
      }
      if (next != l) add(row + x, next - l, false);
    }
  }
}

}  // namespace tbots::navigation
