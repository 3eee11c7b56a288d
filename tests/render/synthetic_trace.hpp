#pragma once
// A trace in tbots-sim's format, made up for the picture tests: n robots drive east from x = 2 along their
// own lines, say team messages whose mode changes at 1/3 and 2/3 of the way, robot 1 collides at cycle 10.
#include <cmath>
#include <string>

#include "tbots/render/json.hpp"
#include "tbots/team/team_message.hpp"

namespace tbots::render::testing {

inline std::string synthetic_trace(int robots, int cycles) {
  std::string out;
  for (int c = 0; c <= cycles; ++c) {
    std::string line = "{\"cycle\":" + std::to_string(c + 1) + ",\"time\":" + std::to_string(c) +
                       ",\"sim_state\":\"" + (c == 0 ? "Stopped" : "Running") + "\",\"robots\":[";
    for (int k = 1; k <= robots; ++k) {
      const double x = 2.0 + 0.15 * c;
      const double y = 1.0 + 2.0 * k + 0.5 * std::sin(0.05 * c + k);
      team::TeamMessage m;
      m.sender_slot = k;
      m.sequence = c;
      m.mode = c < cycles / 3
                   ? team::TeamMode::Quest
                   : (c < 2 * cycles / 3 ? team::TeamMode::BeaconFound : team::TeamMode::GroundAccess);
      m.position = Vec2{x + 100.0, y + 200.0};
      const std::string said = c == 0 ? std::string("null") : json_quote(team::encode(m));
      if (k > 1) line += ",";
      line += "{\"slot\":" + std::to_string(k) + ",\"name\":\"tbot" + std::to_string(k) +
              "\",\"x\":" + json_number(x) + ",\"y\":" + json_number(y) +
              ",\"dir_deg\":" + json_number(10.0 * k) +
              ",\"state\":\"Running\",\"leds\":{\"end\":false,\"returning\":false,\"visiting\":false}," +
              "\"collision\":" + (k == 1 && c >= 10 && c < 12 ? "true" : "false") +
              ",\"collisions\":" + (k == 1 && c >= 10 ? "1" : "0") + ",\"score\":0,\"said\":" + said +
              ",\"ground\":-1}";
    }
    line += "],\"events\":[";
    if (c == 10) line += "{\"kind\":\"CollisionStarted\",\"slot\":1,\"wall\":2,\"robot\":0}";
    line += "]}\n";
    out += line;
  }
  return out;
}

}  // namespace tbots::render::testing
