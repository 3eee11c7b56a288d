#pragma once
// The one pure transition function of the mode machine (paper section 2 and Figure 3).
#include <string>

#include "tbots/behaviour/mode.hpp"

namespace tbots::behaviour {

/// What the transition function looks at, already reduced to facts.
struct TransitionFacts {
  bool returning_led = false;   ///< the simulator says the whole team is in (cooperative Returning)
  bool on_ground = false;       ///< own ground sensor reads target 0 now
  bool ground_known = false;    ///< the target area's location is known (own or relayed)
  bool beacon_known = false;    ///< a beacon sighting is known (own or relayed)
  bool gave_up = false;         ///< the current mode reported it cannot go on
  std::string gave_up_reason;
  bool beacon_found_cooling = false;  ///< BEACON FOUND gave up recently: do not re-enter yet
  bool ground_found_cooling = false;  ///< GROUND FOUND gave up recently
  bool in_but_teammate_gone = false;  ///< we are Waiting well inside, every other robot is inside or long silent
};

struct Transition {
  Mode next = Mode::Quest;
  std::string reason;  ///< empty when the mode stays
};

/// Next mode from the current one. Priority: Done > GroundAccess > GroundFound > BeaconFound > Quest.
Transition next_mode(Mode current, const TransitionFacts& facts);

}  // namespace tbots::behaviour
