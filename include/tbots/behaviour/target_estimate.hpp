#pragma once
// Where the target area is, from what the team knows: the triangulated beacon (the contest mazes put the
// beacon at the centre of target 0) checked against the on-ground fixes, else the fixes alone.
#include <optional>

#include "tbots/behaviour/behaviour_config.hpp"
#include "tbots/team/team_knowledge.hpp"

namespace tbots::behaviour {

struct TargetEstimate {
  Vec2 centre;            ///< GPS frame
  bool from_beacon = false;  ///< triangulated beacon (else the mean of on-ground positions)
};

/// Minimum spread and maximum residual for a triangulated beacon to be trusted.
inline constexpr double MinTrustedSpread = 0.15;
inline constexpr double MaxTrustedResidual = 0.6;

/// The beacon position if the sightings triangulate well, else nullopt.
std::optional<Vec2> trusted_beacon(const team::TeamKnowledge& team);

/// The target centre estimate, or nullopt if neither beacon nor ground is known well enough.
std::optional<TargetEstimate> estimate_target(const team::TeamKnowledge& team, const BehaviourConfig& config);

}  // namespace tbots::behaviour
