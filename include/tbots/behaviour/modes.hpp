#pragma once
// Factories of the five modes (each in its own .cpp).
#include <memory>

#include "tbots/behaviour/mode.hpp"

namespace tbots::behaviour {

/// QUEST: tour the key points in the configured sequence, starting at this slot's start index.
std::unique_ptr<ModeBehaviour> make_quest_mode(const BehaviourConfig& config, int own_slot);
/// BEACON FOUND: head for the triangulated beacon, or along the freshest sighting.
std::unique_ptr<ModeBehaviour> make_beacon_found_mode(const BehaviourConfig& config);
/// GROUND FOUND: head for the known target area.
std::unique_ptr<ModeBehaviour> make_ground_found_mode(const BehaviourConfig& config);
/// GROUND ACCESS: leader to the centre, followers on a ring that makes space for the ones still outside.
std::unique_ptr<ModeBehaviour> make_ground_access_mode(const BehaviourConfig& config);
/// DONE: the team is all in; stop and finish (EndLed).
std::unique_ptr<ModeBehaviour> make_done_mode();

}  // namespace tbots::behaviour
