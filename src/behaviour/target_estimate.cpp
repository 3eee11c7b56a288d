#include "tbots/behaviour/target_estimate.hpp"

namespace tbots::behaviour {

std::optional<Vec2> trusted_beacon(const team::TeamKnowledge& team) {
  const auto estimate = team.beacon_estimate();
  if (!estimate.ok()) return std::nullopt;
  if (estimate->spread < MinTrustedSpread || estimate->rms_residual > MaxTrustedResidual) return std::nullopt;
  return estimate->position;
}

std::optional<TargetEstimate> estimate_target(const team::TeamKnowledge& team, const BehaviourConfig& config) {
  const auto beacon = trusted_beacon(team);
  const auto ground = team.ground();
  if (beacon && (!ground || distance(*beacon, ground->position) < config.target_radius)) {
    return TargetEstimate{*beacon, true};
  }
  if (ground) return TargetEstimate{ground->position, false};
  return std::nullopt;
}

}  // namespace tbots::behaviour
