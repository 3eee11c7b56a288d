#include "tbots/agent/wall_sharing.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace tbots::agent {
Status WallSharingConfig::validate() const {
  if (scan_period < 1) return Error{"wall_sharing", "scan_period must be >= 1"};
  if (!(heard_level > 0.0F)) return Error{"wall_sharing", "heard_level must be > 0"};
  if (!(heard_step > 0.0F)) return Error{"wall_sharing", "heard_step must be > 0"};
  return ok_status();
}

WallSharing::WallSharing(WallSharingConfig config) : config_(config) {}

void WallSharing::fit(const navigation::OccupancyGrid& grid) {
  if (grid_stamp_ == grid.stamp()) return;
  // A new grid (or one placed again): nothing on it was announced or heard yet.
  grid_stamp_ = grid.stamp();
  known_.assign(static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height()), 0);
  applied_.clear();
  queue_.clear();
  queue_head_ = 0;
  history_.clear();
  turn_ = 0;
}

bool WallSharing::announceable(const navigation::OccupancyGrid& grid, int x, int y) const {
  const int i = grid.index({x, y});
  return grid.occupied(i) && grid.persistent({x, y}) && known_[static_cast<std::size_t>(i)] == 0;
}

void WallSharing::scan(const navigation::OccupancyGrid& grid, Tick now) {
  if (!config_.enabled || !grid.initialised()) return;
  if (last_scan_ && now >= *last_scan_ && now - *last_scan_ < config_.scan_period) return;
  last_scan_ = now;
  fit(grid);
  const navigation::CellIndex lo = grid.touched_min();
  const navigation::CellIndex hi = grid.touched_max();
  const double res = grid.resolution();
  const int max_cells = static_cast<int>(std::floor(team::MaxWallRunLength / res + 1e-9)) + 1;
  const std::span<const std::uint64_t> words = grid.occupied_words();
  for (int y = lo.y; y <= hi.y; ++y) {
    // Only the Occupied cells of the row are looked at: a row of the arena is a few words of bits.
    const int row = y * grid.width();
    for (int i = row + lo.x; i <= row + hi.x;) {
      const std::uint64_t word = words[static_cast<std::size_t>(i / 64)] >> (i % 64);
      if (word == 0) {
        i += 64 - i % 64;
        continue;
      }
      i += std::countr_zero(word);
      if (i > row + hi.x) break;
      const int x = i++ - row;
      if (!announceable(grid, x, y)) continue;
      // Row-major order: (x, y) is the left end of its row run and the bottom end of its column run.
      int along_x = 1;
      while (along_x < max_cells && x + along_x <= hi.x && announceable(grid, x + along_x, y)) ++along_x;
      int along_y = 1;
      while (along_y < max_cells && y + along_y <= hi.y && announceable(grid, x, y + along_y)) ++along_y;
      const bool vertical = along_y > along_x;
      const int n = vertical ? along_y : along_x;
      for (int k = 0; k < n; ++k) {
        const int cell = vertical ? grid.index({x, y + k}) : grid.index({x + k, y});
        known_[static_cast<std::size_t>(cell)] = 1;
      }
      queue_.push_back(team::WallRun{grid.centre({x, y}), vertical, (n - 1) * res});
    }
  }
}

std::span<const team::WallRun> WallSharing::next(const navigation::OccupancyGrid& grid) {
  out_.clear();
  if (!config_.enabled || !grid.initialised()) return out_;
  fit(grid);
  const auto wanted = static_cast<std::size_t>(team::MaxWallRunsPerMessage);
  while (out_.size() < wanted && queue_head_ < queue_.size()) {
    const team::WallRun& run = queue_[queue_head_++];
    out_.push_back(run);
    if (config_.max_history == 0) continue;
    if (history_.size() >= config_.max_history) history_.erase(history_.begin());
    history_.push_back(run);
  }
  if (queue_head_ == queue_.size()) {
    queue_.clear();
    queue_head_ = 0;
  }
  // Repeat older runs for teammates that were out of range; each is said at most once per call.
  // Each pass either says a run or drops one, so the loop ends.
  for (std::size_t looked = 0; out_.size() < wanted && looked < history_.size();) {
    if (turn_ >= history_.size()) turn_ = 0;
    const team::WallRun& run = history_[turn_];
    if (grid.state_at(run.start) == navigation::CellState::Occupied ||
        grid.state_at(run.end()) == navigation::CellState::Occupied) {
      if (std::find(out_.begin(), out_.end(), run) == out_.end()) out_.push_back(run);
      ++turn_;
      ++looked;
    } else {
      history_.erase(history_.begin() + static_cast<std::ptrdiff_t>(turn_));  // gone from the map
    }
  }
  return out_;
}

void WallSharing::apply(navigation::OccupancyGrid& grid, const team::WallRun& run) {
  if (!config_.enabled || !grid.initialised()) return;
  fit(grid);
  if (!applied_.insert(team::wire_key(run)).second) return;
  // Points every half cell along the run: every cell it passes through, each once.
  const double step = 0.5 * grid.resolution();
  const int points = static_cast<int>(std::ceil(run.length / step - 1e-9)) + 1;
  std::optional<navigation::CellIndex> last;
  for (int k = 0; k < points; ++k) {
    const double s = std::min(run.length, k * step);
    const Vec2 p = run.along_y ? Vec2{run.start.x, run.start.y + s} : Vec2{run.start.x + s, run.start.y};
    const std::optional<navigation::CellIndex> c = grid.cell_of(p);
    if (!c || c == last) continue;
    last = c;
    known_[static_cast<std::size_t>(grid.index(*c))] = 1;
    const float l = grid.log_odds(*c);
    if (l < config_.heard_level) grid.set_log_odds(*c, std::min(config_.heard_level, l + config_.heard_step));
  }
}

}  // namespace tbots::agent
