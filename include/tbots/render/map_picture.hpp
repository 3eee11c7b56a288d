#pragma once
// One robot's occupancy map at one cycle, drawn in the lab frame over the true maze: where its beliefs about
// the walls are wrong (a gap closed by a smeared wall end, a wall missing) and where its plan runs.
// A pure text builder, like picture.hpp; tbots-trial makes the snapshot from a running match.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/lab.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/core/vec2.hpp"

namespace tbots::render {

enum class MapCell : std::uint8_t { Unknown, Free, Occupied };

/// A robot where it truly was (lab frame).
struct MapRobot {
  int slot = 0;
  Vec2 position;
  double dir_deg = 0.0;
};

struct MapSnapshot {
  Tick time = 0;
  std::optional<std::uint64_t> seed;
  MapRobot robot;                   ///< the robot whose map this is
  std::optional<Vec2> estimated;    ///< its own estimate of its position, lab frame
  std::vector<MapRobot> teammates;  ///< the others
  Vec2 origin;                      ///< lab-frame corner of cell (0, 0) (its minimum x and y)
  double cell_size = 0.2;           ///< units
  int width = 0;                    ///< cells
  int height = 0;                   ///< cells
  std::vector<MapCell> cells;       ///< row-major from origin, width * height
  std::vector<Vec2> plan;           ///< its last plan, lab frame (empty: none)
  std::optional<Vec2> goal;         ///< the goal its mode machine gave, lab frame
  std::string note;                 ///< a line under the title (mode, plan status)
  /// cell_size > 0, width and height >= 0, cells.size() == width * height.
  [[nodiscard]] Status validate() const;
};

struct MapPictureOptions {
  double scale_px = 32.0;  ///< pixels per lab unit
  double outside = 2.0;    ///< lab units shown beyond the arena on each side (plans that leave it)
  /// scale_px > 0, outside >= 0.
  [[nodiscard]] Status validate() const;
};

/// The SVG document. Occupied and Free cells are <rect class="map-occupied"> / "map-free" (runs of one row
/// merged), the plan a <polyline class="plan">, the robot a <g class="map-robot">. Precondition: both
/// validate() ok.
std::string render_map_svg(const Lab& lab, const MapSnapshot& map, const MapPictureOptions& options = {});

}  // namespace tbots::render
