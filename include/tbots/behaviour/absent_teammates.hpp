#pragma once
// Teammates the team stops waiting for: a robot removed by a viewer, or whose agent died, says nothing
// any more, and no teammate relays news of it. Radio range is short, so silence alone proves nothing while
// robots are spread out; it is only acted on once every other robot is inside the area, by robots well inside
// (ground sensor, near the estimated centre). A robot finishes where it stands: with the centre estimate off
// by a few tenths, its body may overlap the edge of the area (its centre is on it).
#include "tbots/core/tick.hpp"
#include "tbots/team/team_knowledge.hpp"

namespace tbots::behaviour {

/// True if at least one teammate has had no news (direct or relayed) for more than absent_after cycles
/// (never heard counts from cycle 0) and every other slot is known on the ground now. absent_after <= 0:
/// never.
[[nodiscard]] bool teammate_gone_while_others_in(const team::TeamKnowledge& team, Tick now, int absent_after);

}  // namespace tbots::behaviour
