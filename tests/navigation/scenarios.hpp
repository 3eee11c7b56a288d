#pragma once
// Small deterministic 2-D worlds for the Tangent Bug and go-to-point tests (20 x 14 room, lab frame).
#include <string>
#include <vector>

#include "navigation/test_world.hpp"

namespace tbots::navigation::testing {

struct Scenario {
  std::string name;
  std::vector<Segment> walls;
  Vec2 start;
  Vec2 goal;
  bool reachable = true;
};

inline std::vector<Segment> room() {
  return block(0, 0, 20, 14);
}

inline std::vector<Segment> with(std::vector<Segment> a, const std::vector<Segment>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

inline std::vector<Scenario> scenarios() {
  std::vector<Scenario> s;
  s.push_back({"open room", room(), {3, 3}, {16, 11}, true});
  // A thick wall across the straight line.
  s.push_back({"around a wall", with(room(), block(9.5, 2.5, 10.5, 11.5)), {4, 7}, {16, 7.5}, true});
  // A U open towards the start: the robot walks into it and must get out.
  s.push_back({"U-shaped trap",
               with(room(), with(block(8, 3.5, 12.5, 4.0),
                                 with(block(12, 3.5, 12.5, 10.5), block(8, 10.0, 12.5, 10.5)))),
               {4.5, 7},
               {16.5, 7},
               true});
  // A barrier from wall to wall, crossed by one corridor of width 2 and length 4.
  s.push_back({"along a corridor",
               with(room(), with(block(8, 0, 12, 6), block(8, 8, 12, 14))),
               {3, 3},
               {17, 11},
               true});
  // The goal inside a closed box.
  s.push_back({"goal enclosed", with(room(), block(12.5, 5, 15.5, 9)), {4, 7}, {14, 7}, false});
  // A concave corner between the robot and the goal.
  s.push_back({"corner",
               with(room(), with(block(10, 3, 10.5, 11), block(4, 10.5, 10.5, 11))),
               {6, 6},
               {15, 12.5},
               true});
  return s;
}

}  // namespace tbots::navigation::testing
