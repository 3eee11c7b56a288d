#include "tbots/behaviour/start_assignment.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace tbots::behaviour {

std::vector<int> start_indices_by_position(std::span<const Vec2> starts, const BehaviourConfig& config) {
  std::vector<int> slots(starts.size());
  std::iota(slots.begin(), slots.end(), 1);
  return start_indices_by_position(starts, slots, config);
}

namespace {

// The configured start index of each of `slots`.
std::vector<int> configured_indices(std::span<const int> slots, const BehaviourConfig& config) {
  std::vector<int> indices;
  for (const int slot : slots) {
    const auto k = static_cast<std::size_t>(slot - 1) % config.quest_start_index.size();
    indices.push_back(config.quest_start_index[k] % static_cast<int>(config.quest_sequence.size()));
  }
  return indices;
}

// The robots at `starts` take distinct ones of the `candidates` (at least as many): the choice of least sum
// of squared distances from each robot to its first key point, the key points laid out around the middle of
// `team`; ties go to the first in lexicographic order of the candidates.
std::vector<int> share_out(std::span<const Vec2> starts, std::span<const int> candidates, const Extent& team,
                           const BehaviourConfig& config) {
  const Vec2 shift = (team.min + team.max) * 0.5 - config.arena_size * 0.5;  // lab -> GPS, team in the middle
  const std::size_t n = starts.size();
  const std::size_t m = candidates.size();
  std::vector<Vec2> first(m);
  for (std::size_t k = 0; k < m; ++k) {
    first[k] = config.key_point_lab(config.quest_sequence[static_cast<std::size_t>(candidates[k])]) + shift;
  }
  // Robot k takes candidate order[k] (the first n of the order count). 8! = 40320 orders at most, once per
  // match.
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::size_t> best = order;
  double best_cost = std::numeric_limits<double>::infinity();
  do {
    double cost = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 d = first[order[k]] - starts[k];
      cost += d.x * d.x + d.y * d.y;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = order;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  std::vector<int> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = candidates[best[k]];
  return out;
}

Extent box_of(std::span<const Vec2> points) {
  Extent box{points[0], points[0]};
  for (const Vec2 p : points) box.include(p);
  return box;
}

}  // namespace

std::vector<int> start_indices_by_position(std::span<const Vec2> starts, std::span<const int> slots,
                                           const BehaviourConfig& config) {
  const std::size_t n = starts.size();
  if (n < 2 || n > 8 || slots.size() != n || config.quest_sequence.empty()) return {};
  return share_out(starts, configured_indices(slots, config), box_of(starts), config);
}

std::vector<int> start_indices_from_team(std::span<const Vec2> starts, std::span<const int> slots,
                                         int team_size, std::optional<Extent> team_box,
                                         const BehaviourConfig& config) {
  const std::size_t n = starts.size();
  if (n < 2 || team_size > 8 || team_size < static_cast<int>(n) || slots.size() != n ||
      config.quest_sequence.empty()) {
    return {};
  }
  Extent where = box_of(starts);
  if (team_box) where.include(*team_box);
  std::vector<int> team(static_cast<std::size_t>(team_size));
  std::iota(team.begin(), team.end(), 1);
  return share_out(starts, configured_indices(team, config), where, config);
}

}  // namespace tbots::behaviour
