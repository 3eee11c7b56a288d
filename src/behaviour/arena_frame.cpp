#include "tbots/behaviour/arena_frame.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tbots::behaviour {

void Extent::include(Vec2 p) {
  min = {std::min(min.x, p.x), std::min(min.y, p.y)};
  max = {std::max(max.x, p.x), std::max(max.y, p.y)};
}

void Extent::include(const Extent& other) {
  include(other.min);
  include(other.max);
}

namespace {
constexpr double BinSize = 0.5;     // units along a side
constexpr double EdgeTolerance = 0.5;  // a face this close to the extent's edge is at the edge
constexpr double HintAgreement = 1.0;  // two opposite hints this close in offset agree
constexpr double CornerGap = 1.0;      // two runs whose ends are this close to the extent's corner meet there
constexpr double SeenBeyond = 1.0;     // the team has been this far beyond an edge: no border there

double coordinate(Vec2 p, int axis) { return axis == 0 ? p.x : p.y; }
}  // namespace

ArenaFrame::ArenaFrame(Vec2 size, double border_run, double single_run, double span_run, double span_reach)
    : size_(size),
      border_run_(border_run),
      single_run_(single_run),
      span_run_(span_run),
      span_reach_(span_reach) {}

void ArenaFrame::observe(Vec2 gps_point) {
  if (!extent_) {
    extent_ = Extent{gps_point, gps_point};
  } else {
    extent_->include(gps_point);
  }
}

void ArenaFrame::observe_body(Vec2 c) {
  if (settles_ < StartCycles) {
    if (!start_) {
      start_ = Extent{c, c};
    } else {
      start_->include(c);
    }
  }
  for (const Vec2 d : {Vec2{0.5, 0.0}, Vec2{-0.5, 0.0}, Vec2{0.0, 0.5}, Vec2{0.0, -0.5}}) observe(c + d);
}

void ArenaFrame::observe(const Extent& extent) {
  observe(extent.min);
  observe(extent.max);
}

void ArenaFrame::observe_team(const Extent& extent) {
  if (!team_extent_) {
    team_extent_ = extent;
  } else {
    team_extent_->include(extent);
  }
}

std::optional<Extent> ArenaFrame::team_extent() const {
  if (!extent_ || !team_extent_) return extent_ ? extent_ : team_extent_;
  Extent all = *extent_;
  all.include(*team_extent_);
  return all;
}

void ArenaFrame::observe_wall(Vec2 p) {
  if (border_run_ <= 0.0) return;
  const auto add = [](BorderSide& side, double along, double across) {
    const int bin = static_cast<int>(std::floor(along / BinSize));
    const auto [it, fresh] = side.outermost.try_emplace(bin, across);
    const double outermost = side.low ? std::min(it->second, across) : std::max(it->second, across);
    if (fresh || outermost != it->second) side.measured = false;
    it->second = outermost;
  };
  add(left_, p.y, p.x);
  add(right_, p.y, p.x);
  add(bottom_, p.x, p.y);
  add(top_, p.x, p.y);
}

void ArenaFrame::measure_run(BorderSide& side, int axis) const {
  const double edge = side.low ? coordinate(extent_->min, axis) : coordinate(extent_->max, axis);
  // The run depends on the faces and the edge only: most cycles change neither (the measure was an eighth
  // of a brain's step on 2013 m2).
  const double team_edge = !team_extent_ ? edge
                           : side.low     ? std::min(edge, coordinate(team_extent_->min, axis))
                                          : std::max(edge, coordinate(team_extent_->max, axis));
  if (side.measured && edge == side.measured_edge && team_edge == side.measured_team_edge) return;
  side.measured = true;
  side.measured_edge = edge;
  side.measured_team_edge = team_edge;
  side.run.reset();
  side.stretch = 0.0;
  if (side.low ? team_edge < edge - SeenBeyond : team_edge > edge + SeenBeyond) return;
  std::vector<double> at_edge;
  int stretch_from = 0;
  int last_bin = 0;
  for (const auto& [bin, across] : side.outermost) {
    if (std::abs(across - edge) > EdgeTolerance) continue;
    const double along = (bin + 0.5) * BinSize;
    if (at_edge.empty()) side.run_from = along;
    side.run_to = along;
    if (at_edge.empty() || bin - last_bin > 2) stretch_from = bin;
    last_bin = bin;
    side.stretch = std::max(side.stretch, (bin - stretch_from + 1) * BinSize);
    at_edge.push_back(across);
  }
  if (static_cast<double>(at_edge.size()) * BinSize < border_run_) return;
  const auto middle = at_edge.begin() + static_cast<std::ptrdiff_t>(at_edge.size() / 2);
  std::nth_element(at_edge.begin(), middle, at_edge.end());
  const double border = *middle;
  side.run = side.low ? border : border - coordinate(size_, axis);
}

bool ArenaFrame::spread_by_start(const BorderSide& side, int axis) const {
  if (span_run_ <= 0.0 || !side.run || !start_ || side.run_to - side.run_from < span_run_) return false;
  const double border = side.low ? *side.run : *side.run + coordinate(size_, axis);
  const double gap =
      side.low ? coordinate(start_->min, axis) - border : border - coordinate(start_->max, axis);
  return gap <= span_reach_;
}

void ArenaFrame::settle_hints() {
  if (border_run_ <= 0.0 || !extent_) return;
  ++settles_;
  measure_run(left_, 0);
  measure_run(right_, 0);
  measure_run(bottom_, 1);
  measure_run(top_, 1);
  // An inner wall often bounds what the team has seen; a corner of two runs at two edges is the arena's.
  const auto meet = [this](const BorderSide& vertical, const BorderSide& horizontal) {
    if (!vertical.run || !horizontal.run) return false;
    const double corner_y = horizontal.low ? extent_->min.y : extent_->max.y;
    const double corner_x = vertical.low ? extent_->min.x : extent_->max.x;
    const double y_end = horizontal.low ? vertical.run_from : vertical.run_to;
    const double x_end = vertical.low ? horizontal.run_from : horizontal.run_to;
    return std::abs(y_end - corner_y) <= CornerGap && std::abs(x_end - corner_x) <= CornerGap;
  };
  // A corner makes a hint; its run alone keeps it (the extent grows along the border as the team explores).
  const auto settle = [this](BorderSide& side, int axis, bool cornered) {
    // A border runs unbroken along a whole side; an inner wall that bounds the seen part has doors or ends.
    const bool long_run =
        (single_run_ > 0.0 && side.run && side.stretch >= single_run_) || spread_by_start(side, axis);
    const std::optional<double> hint = cornered || long_run || side.hint ? side.run : std::nullopt;
    if (hint && !side.hint) side.since = settles_;
    side.hint = hint;
  };
  settle(left_, 0, meet(left_, bottom_) || meet(left_, top_));
  settle(right_, 0, meet(right_, bottom_) || meet(right_, top_));
  settle(bottom_, 1, meet(left_, bottom_) || meet(right_, bottom_));
  settle(top_, 1, meet(left_, top_) || meet(right_, top_));
}

std::optional<ArenaFrame::Hint> ArenaFrame::chosen_hint(int axis) const {
  if (border_run_ <= 0.0 || !extent_) return std::nullopt;
  const BorderSide& low_side = axis == 0 ? left_ : bottom_;
  const BorderSide& high_side = axis == 0 ? right_ : top_;
  const auto standing = [&](const BorderSide& side) -> std::optional<Hint> {
    if (!side.hint || refuted(axis, *side.hint)) return std::nullopt;
    return Hint{*side.hint, side.since};
  };
  const std::optional<Hint> low = standing(low_side);
  const std::optional<Hint> high = standing(high_side);
  if (low && high) {
    if (std::abs(low->offset - high->offset) <= HintAgreement) {
      return Hint{(low->offset + high->offset) / 2.0, std::min(low->since, high->since)};
    }
    if (low->since != high->since) return low->since < high->since ? low : high;
    return std::nullopt;  // begun together: nothing tells the border from the inner wall, no side first
  }
  return low ? low : high;
}

bool ArenaFrame::refuted(int axis, double offset) const {
  const auto& wrong = refuted_[static_cast<std::size_t>(axis)];
  return std::any_of(wrong.begin(), wrong.end(),
                     [&](double r) { return std::abs(offset - r) <= HintAgreement; });
}

void ArenaFrame::adopt_team_hint(int axis, std::optional<double> offset) {
  std::optional<Hint>& team = team_hint_[static_cast<std::size_t>(axis)];
  if (!offset) {
    team.reset();
  } else if (!team || std::abs(team->offset - *offset) > HintAgreement) {
    team = Hint{*offset, settles_};
  } else {
    team->offset = *offset;  // the same border: it has held since it was first heard
  }
}

std::optional<ArenaFrame::InUse> ArenaFrame::hint_in_use(int axis) const {
  if (!extent_) return std::nullopt;
  const double lo = coordinate(extent_->max - size_, axis);
  const double hi = coordinate(extent_->min, axis);
  if (lo > hi) return std::nullopt;
  const std::optional<Hint> own = chosen_hint(axis);
  std::optional<Hint> team = team_hint_[static_cast<std::size_t>(axis)];
  if (team && (refuted(axis, team->offset) || team->offset < lo - HintAgreement ||
               team->offset > hi + HintAgreement)) {
    team.reset();
  }
  // As between two sides, the older of two that disagree stays: a teammate's hint taken on before the
  // robot's own began is not undone by an inner wall it meets later (2012 m1 seed 76: the west border heard
  // at cycle 40, an inner wall 9 units east of it taken for the east border at 80, and three robots turned
  // back).
  const bool team_first =
      team && (!own || (std::abs(team->offset - own->offset) > HintAgreement && team->since < own->since));
  if (team_first) return InUse{std::clamp(team->offset, lo, hi), team->offset, false};
  if (own) return InUse{std::clamp(own->offset, lo, hi), own->offset, true};
  return std::nullopt;
}

std::optional<double> ArenaFrame::own_hint(int axis) const {
  const std::optional<InUse> hint = hint_in_use(axis);
  return hint && hint->own ? std::optional<double>(hint->offset) : std::nullopt;
}

std::optional<double> ArenaFrame::border_hint(int axis) const {
  const std::optional<InUse> hint = hint_in_use(axis);
  return hint ? std::optional<double>(hint->offset) : std::nullopt;
}

std::optional<double> ArenaFrame::seen_border(int axis, bool low, double min_stretch) const {
  const std::optional<InUse> hint = hint_in_use(axis);
  if (!hint || !hint->own) return std::nullopt;  // a teammate's hint: no side of this robot's own to bound by
  const BorderSide& side = axis == 0 ? (low ? left_ : right_) : (low ? bottom_ : top_);
  const bool own_side = side.hint && std::abs(*side.hint - hint->raw) <= HintAgreement;
  if (!own_side || side.stretch < min_stretch) return std::nullopt;
  const double offset = coordinate(offset_estimate(), axis);  // the hint's, or the true one (--know-frame)
  return low ? offset : offset + coordinate(size_, axis);
}

bool ArenaFrame::refute_hint(int axis) {
  const std::optional<InUse> hint = hint_in_use(axis);
  if (!hint) return false;
  refuted_[static_cast<std::size_t>(axis)].push_back(hint->raw);
  return true;
}

Vec2 ArenaFrame::offset_estimate() const {
  if (known_offset_) return *known_offset_;
  if (!extent_) return {};
  // offset in [max - size, min] per axis; a spread larger than the arena (noise) collapses to its middle.
  const Vec2 lo = extent_->max - size_;
  const Vec2 hi = extent_->min;
  const Vec2 middle = (lo + hi) / 2.0;
  return {border_hint(0).value_or(middle.x), border_hint(1).value_or(middle.y)};
}

Vec2 ArenaFrame::offset_uncertainty() const {
  if (known_offset_) return {};
  if (!extent_) return size_;
  const Vec2 spread = extent_->max - extent_->min;
  return {border_hint(0) ? 0.0 : std::max(0.0, (size_.x - spread.x) / 2.0),
          border_hint(1) ? 0.0 : std::max(0.0, (size_.y - spread.y) / 2.0)};
}

}  // namespace tbots::behaviour
