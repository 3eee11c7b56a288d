#pragma once
// Pictures of a match: a static SVG (maze, paths coloured by FSM mode, markers, final poses) and a
// self-contained HTML replay (inline SVG + inline script, no external files). Pure text builders.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tbots/core/lab.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/render/json.hpp"
#include "tbots/render/trace.hpp"

namespace tbots::render {

/// What the title says and where the robots started; fields left empty are taken from the trace.
struct MatchInfo {
  std::optional<std::uint64_t> seed;
  bool all_in_known = false;  ///< all_in_cycle comes from the result file (else from the trace)
  std::optional<Tick> all_in_cycle;
  std::vector<GridPosition> starts;  ///< start poses by slot - 1; empty = each robot's first trace pose
};

/// The seed and all-in cycle of a result.json document (fields it lacks stay unset).
MatchInfo match_info_from_result(const JsonValue& result);

struct PictureOptions {
  double scale_px = 32.0;  ///< pixels per lab unit (robot diameter)
  Tick marker_every = 50;  ///< at most one "said"/"heard" marker per robot per this many cycles
  double min_step = 0.05;  ///< path points closer than this (lab units) to the previous are dropped
  /// Ranges: scale_px > 0, marker_every >= 1, min_step >= 0.
  [[nodiscard]] Status validate() const;
};

/// The SVG document (UTF-8, with an XML declaration). Each robot's path is one <g class="robot-path">.
std::string render_svg(const Lab& lab, const Trace& trace, const MatchInfo& info,
                       const PictureOptions& options = {});

/// The HTML replay document: play/pause, speed, time slider, cycle number; when its script has run the
/// body carries data-robots="N", data-frames="F" and data-ready="1".
std::string render_html(const Lab& lab, const Trace& trace, const MatchInfo& info,
                        const PictureOptions& options = {});

}  // namespace tbots::render
