#pragma once
// Where the ground sensors of the team read inside and outside target 0, used to correct the centre
// estimate. The beacon triangulation is a few tenths off at times, and a ring of spots round a centre that is
// off puts the spots on one side over the rim: a follower there drifts out, or waits outside blocked by the
// leader, who stands at the wrong centre (seen: the whole team Waiting until SimTime). A reading is a fact
// about the true centre: inside means it is within inside_radius of the robot, outside means it is not.
#include <cstddef>
#include <vector>

#include "tbots/core/vec2.hpp"

namespace tbots::behaviour {

struct GroundFixesConfig {
  double inside_radius = 1.5;    ///< target radius minus the body radius: the ground sensor's containment
  double margin = 0.1;           ///< position error allowed for (estimated poses, a reading a cycle old)
  double max_correction = 0.6;   ///< the centre moves at most this far from the estimate
  double merge_distance = 0.05;  ///< a fix this close to one of the same kind replaces it
  std::size_t max_fixes = 48;    ///< per kind; the oldest go first
};

class GroundFixes {
 public:
  explicit GroundFixes(const GroundFixesConfig& config = {}) : config_(config) {}

  /// A ground reading (inside or not) taken at `position` (GPS frame).
  void add(Vec2 position, bool inside);
  void clear();
  [[nodiscard]] std::size_t inside_count() const { return inside_.size(); }
  [[nodiscard]] std::size_t outside_count() const { return outside_.size(); }

  /// The centre nearest `estimate` (approximately: alternating projections) that keeps every inside fix
  /// within inside_radius + margin and every outside fix beyond inside_radius - margin, moved at most
  /// max_correction. With no fix against it, the estimate itself.
  [[nodiscard]] Vec2 correct(Vec2 estimate) const;

 private:
  static void add_to(std::vector<Vec2>& fixes, Vec2 position, const GroundFixesConfig& config);

  GroundFixesConfig config_;
  std::vector<Vec2> inside_;
  std::vector<Vec2> outside_;
};

}  // namespace tbots::behaviour
