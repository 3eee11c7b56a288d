#pragma once
// Which robot starts the QUEST tour where. The configured start indices (quest_start_index) give slot k
// its first key point whatever the grid: they were chosen on the official mazes, and on those mazes
// mirrored top to bottom the same slots start on the other side of the team and cross it (2012 final: 2.2
// -> 3.8 x the oracle). With the start positions known, the same set of start indices is shared out by
// where the robots stand instead.
#include <optional>
#include <span>
#include <vector>

#include "tbots/behaviour/arena_frame.hpp"
#include "tbots/behaviour/behaviour_config.hpp"
#include "tbots/core/vec2.hpp"

namespace tbots::behaviour {

/// Start indices (into quest_sequence) for the robots at `starts` (slot order, slot 1 first): the first
/// starts.size() configured indices, permuted among the robots to minimise the sum of squared distances
/// from each robot to its first key point, with the key points laid out around the middle of the team (the
/// arena frame's middle estimate: the same for every robot, whatever each has sensed). Ties go to the first
/// permutation in lexicographic order of the configured order, so robots given the same numbers agree.
/// Empty for more than 8 robots or fewer than 2.
std::vector<int> start_indices_by_position(std::span<const Vec2> starts, const BehaviourConfig& config);
/// The same for part of the team: starts[k] is where slot slots[k] stands (slots 1..9, ascending), and the
/// start indices shared out are those configured for these slots. Empty if the sizes differ.
std::vector<int> start_indices_by_position(std::span<const Vec2> starts, std::span<const int> slots,
                                           const BehaviourConfig& config);
/// Part of a team of team_size robots shares out the whole team's starts (quest_start_part_from_team):
/// distinct start indices from those configured for slots 1..team_size, the ones left over being for the
/// robots not heard, with the key points laid out around the middle of `team_box` (where the team is known to
/// be, relayed teammates included) grown to hold the starts. Sharing out only the part's own starts loses
/// the key points configured for the slots not heard: on 2014 m1 mirrored north to south, the robot at the
/// north end hears the middle one and its neighbour, whose slots head for key points 1, 5 and 4, and went
/// south with two others while nobody took key point 3. Empty if the sizes differ or team_size is not
/// in [starts.size(), 8].
std::vector<int> start_indices_from_team(std::span<const Vec2> starts, std::span<const int> slots,
                                         int team_size, std::optional<Extent> team_box,
                                         const BehaviourConfig& config);

}  // namespace tbots::behaviour
