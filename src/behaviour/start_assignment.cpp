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

std::vector<int> start_indices_by_position(std::span<const Vec2> starts, std::span<const int> slots,
                                           const BehaviourConfig& config) {
  const std::size_t n = starts.size();
  if (n < 2 || n > 8 || slots.size() != n || config.quest_sequence.empty()) return {};
  Vec2 low = starts[0];
  Vec2 high = starts[0];
  for (const Vec2 s : starts) {
    low = {std::min(low.x, s.x), std::min(low.y, s.y)};
    high = {std::max(high.x, s.x), std::max(high.y, s.y)};
  }
  const Vec2 shift = (low + high) * 0.5 - config.arena_size * 0.5;  // lab -> GPS, team in the middle
  std::vector<int> indices(n);
  std::vector<Vec2> first(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto slot = static_cast<std::size_t>(slots[k] - 1) % config.quest_start_index.size();
    indices[k] = config.quest_start_index[slot] % static_cast<int>(config.quest_sequence.size());
    first[k] = config.key_point_lab(config.quest_sequence[static_cast<std::size_t>(indices[k])]) + shift;
  }
  // order[k]: which configured start robot k takes. 8! = 40320 permutations at most, once per match.
  std::vector<std::size_t> order(n);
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
  for (std::size_t k = 0; k < n; ++k) out[k] = indices[best[k]];
  return out;
}

}  // namespace tbots::behaviour
