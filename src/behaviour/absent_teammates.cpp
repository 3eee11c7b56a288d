#include "tbots/behaviour/absent_teammates.hpp"

namespace tbots::behaviour {

bool teammate_gone_while_others_in(const team::TeamKnowledge& team, Tick now, int absent_after) {
  if (absent_after <= 0) return false;
  bool any_gone = false;
  for (int slot = 1; slot <= team.config().team_size; ++slot) {
    if (team.on_ground(slot, now)) continue;
    const Tick news = team.last_news_at(slot).value_or(0);
    if (now - news <= absent_after) return false;  // still out there, maybe on its way
    any_gone = true;
  }
  return any_gone;
}

}  // namespace tbots::behaviour
