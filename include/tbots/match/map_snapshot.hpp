#pragma once
// A robot's occupancy map in the lab frame, with the true poses the in-process match knows: the input of
// render::render_map_svg (tbots-trial --map).
#include <cstdint>
#include <optional>

#include "tbots/agent/team_brain.hpp"
#include "tbots/render/map_picture.hpp"
#include "tbots/sim/world.hpp"

namespace tbots::match {

/// The brain's grid, last plan and goal (GPS frame, moved by the world's GPS offset into the lab frame),
/// its own slot's true pose and its teammates' (every other registered robot) at world.time().
render::MapSnapshot map_snapshot(const agent::TeamBrain& brain, const sim::World& world,
                                 std::optional<std::uint64_t> seed = std::nullopt);

}  // namespace tbots::match
