#pragma once
// Mirror images of a maze about the arena's vertical (x) and/or horizontal (y) centre line. A mirrored
// official maze is one nobody has tuned on, with the same walls, distances and oracle bound, so it checks
// that the team is not fitted to the handedness of the mazes it was measured on (which side the robots
// start on, which way round the walls are, which grid slot starts where).
#include <optional>
#include <string_view>

#include "tbots/core/lab.hpp"

namespace tbots {

struct MirrorAxes {
  bool x = false;  ///< x -> width - x, headings d -> 180 - d
  bool y = false;  ///< y -> height - y, headings d -> -d
};

/// "x", "y" or "xy"; anything else is nullopt.
std::optional<MirrorAxes> parse_mirror_axes(std::string_view text);

/// The lab mirrored: beacons, targets and wall corners (each wall stays counter-clockwise).
Lab mirrored(Lab lab, MirrorAxes axes);

/// The start poses mirrored inside `lab`'s arena (the lab before or after mirroring: same size), headings
/// wrapped to [-180, 180).
Grid mirrored(Grid grid, const Lab& lab, MirrorAxes axes);

}  // namespace tbots
