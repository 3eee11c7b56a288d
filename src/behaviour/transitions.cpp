#include "tbots/behaviour/transitions.hpp"

namespace tbots::behaviour {

const char* to_string(Mode mode) {
  switch (mode) {
    case Mode::Quest: return "Quest";
    case Mode::BeaconFound: return "BeaconFound";
    case Mode::GroundFound: return "GroundFound";
    case Mode::GroundAccess: return "GroundAccess";
    case Mode::Done: return "Done";
  }
  return "?";
}

namespace {

Transition stay(Mode m) { return {m, ""}; }

// The best "approach" mode from what is known, for modes that have not reached the ground.
Transition approach(Mode current, const TransitionFacts& f) {
  if (f.ground_known && !f.ground_found_cooling) {
    if (current == Mode::GroundFound) return stay(current);
    return {Mode::GroundFound, "target area location known"};
  }
  if (f.beacon_known && !f.beacon_found_cooling) {
    if (current == Mode::BeaconFound) return stay(current);
    return {Mode::BeaconFound, "beacon sighting known"};
  }
  if (current == Mode::Quest) return stay(current);
  return {Mode::Quest, "nothing to approach: back to the quest"};
}

}  // namespace

Transition next_mode(Mode current, const TransitionFacts& f) {
  if (current == Mode::Done) return stay(current);
  if (f.returning_led) return {Mode::Done, "the simulator reports the whole team inside (ReturningLed)"};
  if (current == Mode::GroundAccess && f.in_but_teammate_gone) {
    return {Mode::Done, "inside, and a teammate has been silent too long: not waiting for it"};
  }
  if (current == Mode::GroundAccess) return stay(current);  // once inside, a robot stays and holds
  if (f.on_ground) return {Mode::GroundAccess, "ground sensor reads the target area"};
  switch (current) {
    case Mode::Quest:
      return approach(current, f);
    case Mode::BeaconFound:
    case Mode::GroundFound: {
      if (f.gave_up) {
        TransitionFacts cooled = f;
        if (current == Mode::BeaconFound) cooled.beacon_found_cooling = true;
        if (current == Mode::GroundFound) cooled.ground_found_cooling = true;
        Transition t = approach(Mode::Quest, cooled);
        t.reason = std::string(to_string(current)) + " gave up (" + f.gave_up_reason + "): " +
                   (t.reason.empty() ? "back to the quest" : t.reason);
        return t;
      }
      return approach(current, f);
    }
    case Mode::GroundAccess:
    case Mode::Done:
      break;
  }
  return stay(current);
}

}  // namespace tbots::behaviour
