#pragma once
// A log-odds occupancy grid in the GPS frame, built from the four IR cones (PROTOCOL.md 6.1), for the global
// planner (path_planner.hpp). Pure and deterministic: no clock, no randomness, time is the Tick argument.
//
// A reading v says: the nearest obstacle in the sensor's +-30 degree cone is at d = 1/v from the sensor.
// So (a) cells inside the cone nearer than d (minus a margin for the value noise and the pose error) are
// free, and (b) the obstacle is on the arc at d across the cone. The simulator takes d as the minimum over
// three rays (axis, +-30 degrees) and the wall corners in the cone, so for walls the nearest point is one of
// the three ray ends (an edge more often than the axis); corners and robots may be anywhere on the arc. The
// evidence of a reading is split over these candidates and the Occupied cells near the arc by their
// responsibility (prior weight times current odds): a wall seen from several poses draws it to where it
// really is, a known door jamb at the cone edge takes part of what would mark the doorway, cells other
// readings proved free get little. Far readings weigh less (value noise grows as d^2). Walls continue
// (continuation_gap): a candidate next to an Occupied cell is weighted nearly as that cell, so a wall being
// seen draws the reading along its line rather than into the open.
// Forgetting: positive evidence is held for hold_ticks after the cell's last hit, then decays linearly. A
// cell is "transient" until it is hit again at least persistence_span cycles after its first hit (a wall
// seen again later, or seen for a long time); transient cells are capped at transient_max_level and decay
// fast (a teammate seen while passing is gone some tens of cycles after it was last seen), persistent ones
// saturate at max_level and decay slowly. A cell that free-space evidence brings to log-odds <= 0 starts
// over as transient.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "tbots/core/instance_stamp.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/navigation/nav_types.hpp"

namespace tbots::navigation {

struct OccupancyGridConfig {
  double resolution = 0.2;  ///< cell side, units
  /// Grid extent, units, centred on the first pose: twice the 28 x 14 arena plus a margin holds the arena
  /// wherever the robot starts in it.
  Vec2 size{2.0 * 28.0 + 4.0, 2.0 * 14.0 + 4.0};
  std::array<double, NumIr> ir_angles_rad = DefaultIrAnglesRad;  ///< sensor directions relative to heading
  double sensor_offset = RobotRadius;                            ///< sensors sit on the perimeter
  double cone_half_angle_rad = deg_to_rad(30.0);                 ///< where the obstacle may be
  double carve_half_angle_rad = deg_to_rad(25.0);                ///< free-space carving stays off the edges
  double far_value = 0.25;       ///< values at or below: nothing within ~3.5 (carving only, as this value)
  double max_value = 25.0;       ///< values above count as this (d = 0.04)
  double carve_max_range = 2.5;  ///< from the sensor, units
  double carve_value_margin = 0.15;  ///< carve up to 1 / (v + this) - carve_margin (value noise 0.1)
  double carve_margin = 0.05;        ///< units (pose error between readings, cell size)
  double hit_full_range = 1.0;       ///< readings up to this distance place full evidence, units
  double hit_max_range = 2.2;        ///< ... linearly down to none at this distance, units
  double hit_depth = 0.03;    ///< obstacle points are put this far beyond d (inside the material), units
  double axis_weight = 1.0;   ///< prior weight of the axis ray end as the nearest obstacle (see .cpp)
  double edge_weight = 1.5;   ///< ... of each edge ray end (walls are nearest at an edge more often)
  double arc_weight = 0.05;   ///< ... of any other cell on the arc (corners, robots)
  double known_weight = 0.1;  ///< ... of an Occupied cell near the arc (times its distance likelihood)
  double belief_gain = 1.0;   ///< weights scaled by exp(belief_gain * log-odds)
  /// Walls continue: a candidate next to an Occupied cell (8-neighbourhood) is believed, for the weights
  /// above, at least as much as that neighbour's log-odds less this (negative = off). Without it the wrong
  /// ends of a cone (the inner edge of a side sensor running along a wall lands in the corridor's middle)
  /// take as much of a new wall's reading as its right end, and block two-unit corridors.
  double continuation_gap = -1.0;
  double hit_mass = 2.0;      ///< log-odds of one full-weight reading, split over its candidates
  double hit_cell_max = 1.0;  ///< cap of one reading on one cell (log-odds)
  double explain_value_sigma = 0.1;  ///< value noise: distance sigma of a reading is this * d^2 ...
  double explain_sigma = 0.07;       ///< ... combined with this (pose error), units
  double miss = -0.6;                ///< log-odds step of a carved cell
  double body_free_radius = 0.45;    ///< cells wholly within this of the centre are free every cycle
  double body_miss = -0.6;           ///< log-odds step of a body cell
  /// free_body_at (a teammate's known position): cells wholly within this are free. Larger than the own
  /// body's: the IR arcs that met the teammate lie on its surface, 0.5 from its centre, and a teammate seen
  /// for wall_persistence_cycles left them there as lasting wall, announced to the team (2013 m2's
  /// serpentine, where robots queue behind each other, was closed by them).
  double teammate_free_radius = 0.7;
  double collision_hit = 1.5;        ///< log-odds step of the cells ahead on a collision
  double collision_range = 0.75;     ///< those cells: centre distance in [RobotRadius, this], units
  double collision_half_angle_rad = deg_to_rad(35.0);  ///< ... and within this of the motion direction
  double occupied_level = 0.6;                         ///< log-odds at or above: Occupied
  double free_level = -0.3;                            ///< log-odds at or below: Free
  double min_level = -2.0;                             ///< clamp
  double max_level = 4.0;                              ///< clamp of persistent cells
  double transient_max_level = 2.0;                    ///< clamp of transient cells
  Tick persistence_span = 30;   ///< a hit this long after the first one makes a cell persistent, cycles
  Tick hold_ticks = 80;         ///< no decay of positive evidence this long after the last hit, cycles
  double decay_per_tick = 0.1;  ///< then positive log-odds lost per cycle by transient cells
  double persistent_decay_per_tick = 0.002;  ///< ... and by persistent cells
  double free_decay_per_tick = 0.005;        ///< negative log-odds recovered per cycle
  Tick decay_period = 10;                    ///< decay is applied in batches every this many cycles
  /// Ranges: resolution > 0, size >= 10 resolution, angles in (0, pi/2), 0 < far_value < max_value, ranges
  /// and steps with the right sign, min_level < free_level < 0 < occupied_level < transient_max_level <=
  /// max_level, persistence_span >= 1, hold_ticks >= 0.
  [[nodiscard]] Status validate() const;
};

enum class CellState { Unknown, Free, Occupied };

/// Name of a cell state ("Unknown", "Free", "Occupied").
const char* to_string(CellState state);

/// A cell by column and row (column along +x).
struct CellIndex {
  int x = 0;
  int y = 0;
  constexpr bool operator==(const CellIndex&) const = default;
};

class OccupancyGrid {
 public:
  /// Precondition: config.validate() is ok.
  explicit OccupancyGrid(OccupancyGridConfig config = {});

  /// Place the grid centred on `centre` (GPS frame) and forget everything. update() does it on first use.
  void initialise(Vec2 centre);
  [[nodiscard]] bool initialised() const { return initialised_; }
  /// Forget everything, the grid staying where it is. Precondition: initialised().
  void forget() { initialise(origin_ + half_extent()); }

  /// One cycle: the body disc is free, each present reading carves its cone and marks its arc, a collision
  /// marks the cells ahead in the direction of motion (heading, or heading + pi when `reversing`); batch
  /// decay every decay_period. pose: estimated, GPS frame (a non-finite pose is ignored). Cells off the grid
  /// are skipped.
  void update(const Pose2& pose, const IrReadings& ir, Tick tick, bool collision = false,
              bool reversing = false);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] double resolution() const { return config_.resolution; }
  /// GPS-frame corner of cell (0, 0) (its minimum x and y).
  [[nodiscard]] Vec2 origin() const { return origin_; }
  /// The cell holding p, or nullopt off the grid.
  [[nodiscard]] std::optional<CellIndex> cell_of(Vec2 p) const;
  /// The cell holding p, clamped onto the grid.
  [[nodiscard]] CellIndex clamped_cell_of(Vec2 p) const;
  /// Centre of a cell, GPS frame.
  [[nodiscard]] Vec2 centre(CellIndex c) const;
  [[nodiscard]] bool in_grid(CellIndex c) const {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  /// Row-major index of an in-grid cell.
  [[nodiscard]] int index(CellIndex c) const { return c.y * width_ + c.x; }

  /// Log-odds of an in-grid cell (0 = never observed or forgotten).
  [[nodiscard]] float log_odds(CellIndex c) const { return cells_[static_cast<std::size_t>(index(c))]; }
  [[nodiscard]] CellState state(CellIndex c) const;
  /// State of the cell holding p; Unknown off the grid.
  [[nodiscard]] CellState state_at(Vec2 p) const;
  [[nodiscard]] bool occupied(int index) const {
    const auto u = static_cast<std::size_t>(index);
    return ((occupied_bits_[u / 64] >> (u % 64)) & 1U) != 0;
  }
  /// The Occupied bits: bit i % 64 of word i / 64 is cell i (row-major), for scans that skip empty stretches.
  [[nodiscard]] std::span<const std::uint64_t> occupied_words() const { return occupied_bits_; }
  /// All log-odds, row-major, width() * height().
  [[nodiscard]] const std::vector<float>& cells() const { return cells_; }
  /// Cells wholly within teammate_free_radius of `centre` take a body_miss step, as the robot's own body's
  /// do each update: for a teammate's known position, where no wall can be.
  void free_body_at(Vec2 centre) {
    if (initialised_ && std::isfinite(centre.x) && std::isfinite(centre.y)) {
      free_body(centre, config_.teammate_free_radius);
    }
  }
  /// Set one cell (map seeding from teammates or tests); clamped to [min_level, max_level]; a positive value
  /// makes the cell persistent.
  void set_log_odds(CellIndex c, float value);

  /// Inclusive cell box that holds every cell ever changed (empty: min > max).
  [[nodiscard]] CellIndex touched_min() const { return touched_min_; }
  [[nodiscard]] CellIndex touched_max() const { return touched_max_; }
  /// Bumped whenever a cell enters or leaves Occupied (the planner's obstacle field is stale then).
  [[nodiscard]] std::uint64_t occupied_version() const { return occupied_version_; }
  /// Differs between grids, copies of a grid and one grid before and after initialise(): versions and
  /// change logs compare only under the same stamp.
  [[nodiscard]] std::uint64_t stamp() const { return stamp_.value(); }
  /// The cells (row-major indices, repeats possible) that entered or left Occupied since `version`, an
  /// earlier occupied_version(); nullopt when the log no longer reaches back that far (it holds the latest
  /// ChangeLogCapacity changes and starts over on initialise()): the caller must then look at every cell.
  [[nodiscard]] std::optional<std::span<const int>> occupied_changes_since(std::uint64_t version) const;
  static constexpr std::size_t ChangeLogCapacity = 4096;
  /// True if the cell was re-seen after persistence_span (slow decay).
  [[nodiscard]] bool persistent(CellIndex c) const {
    return persistent_[static_cast<std::size_t>(index(c))] != 0;
  }
  /// Number of Occupied cells.
  [[nodiscard]] int occupied_count() const { return occupied_count_; }
  [[nodiscard]] const OccupancyGridConfig& config() const { return config_; }

 private:
  [[nodiscard]] Vec2 half_extent() const {
    return Vec2{0.5 * width_ * config_.resolution, 0.5 * height_ * config_.resolution};
  }
  void add(int index, float delta, bool evidence = true);
  void touch(CellIndex c);
  void free_body(Vec2 centre, double radius);
  void carve(Vec2 sensor, double direction_rad, double range);
  void collect_arc(Vec2 sensor, double direction_rad, double d, double carve_range);
  void mark_arc(double weight);
  // The log-odds a candidate of a reading is weighted by (continuation_gap).
  [[nodiscard]] double belief(int cell) const;
  void mark_collision(Vec2 centre, double direction_rad);
  void decay(Tick elapsed);

  OccupancyGridConfig config_;
  float occupied_level_;
  bool initialised_ = false;
  int width_ = 0;
  int height_ = 0;
  Vec2 origin_;
  std::vector<float> cells_;
  // One bit per cell, set while log-odds >= occupied_level: the hot queries fit the L1 cache (cells_ does not).
  std::vector<std::uint64_t> occupied_bits_;
  std::vector<std::uint8_t> persistent_;
  // Ticks as 32 bits (a run is far shorter than 2^31 cycles): half the memory a first touch must fault in.
  std::vector<std::int32_t> first_hit_;  // tick of the first hit since the cell was last proved free
  std::vector<std::int32_t> last_hit_;   // tick of the latest hit (-1: none since last proved free)
  Tick now_ = 0;
  CellIndex touched_min_{0, 0};
  CellIndex touched_max_{-1, -1};
  std::uint64_t occupied_version_ = 0;
  std::vector<int> changes_;        // cells of the changes that took the version from changes_base_ on
  std::uint64_t changes_base_ = 0;  // occupied_version_ before changes_[0]
  InstanceStamp stamp_;
  int occupied_count_ = 0;
  std::optional<Tick> last_decay_;
  struct ArcCell {
    int index;
    double prior;  // weight as the nearest obstacle, then its responsibility
  };
  std::vector<ArcCell> arc_;   // scratch, reused (no per-cycle allocation)
  std::size_t protected_ = 0;  // the first entries of arc_ that carving must not clear
  std::vector<Vec2> dirs_;     // scratch: unit directions across the cone
};

}  // namespace tbots::navigation
