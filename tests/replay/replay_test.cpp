// Exact replay of the official noise-free reference runs (shared/recordings/*/noise_free_reference*): the
// recorded motor script is fed into World and EVERY compared Measures field of every robot and cycle must be
// equal. Two independent set-ups: (a) the lab built by hand from the recordings' README (Leg1 lab, 11 walls)
// and the Measures read by the local extractor of recording.hpp; (b) the official lab, grid and parameter
// files read by tbots::protocol's loaders and the Measures decoded by tbots::protocol::decode_measures.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "recording.hpp"
#include "support/jsonl.hpp"
#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/sim/world.hpp"

namespace tbots::replay {
namespace {

using sim::World;

Wall polygon(double height, std::vector<Vec2> corners) {
  return Wall{height, std::move(corners)};
}
Wall rect(double x0, double x1, double y0, double y1, double height) {
  return polygon(height, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// CiberRTSS08_Leg1Lab.xml as the README lists it (the two L-shapes as single 6-corner polygons).
Lab leg1_lab() {
  Lab lab;
  lab.name = "CiberRTSS2007 Stage 1";
  lab.width = 28;
  lab.height = 14;
  lab.beacons.push_back(Beacon{{22, 7}, 2.0});
  lab.targets.push_back(Target{{22, 7}, 2.0});
  lab.walls = {
      polygon(3, {{5.5, 12}, {0, 12}, {0, 11.5}, {5, 11.5}, {5, 8.5}, {5.5, 8.5}}),
      polygon(3, {{5.5, 5.5}, {5, 5.5}, {5, 2.5}, {0, 2.5}, {0, 2}, {5.5, 2}}),
      rect(8, 13, 5, 5.5, 3),
      rect(8, 13, 8.5, 9, 3),
      rect(15.5, 16, 2, 12, 3),
      rect(18.5, 19, 4.5, 9.5, 1),
      rect(25.5, 26, 4.5, 9.5, 1),
      rect(20, 24.5, 2, 2.5, 1),
      rect(20, 24.5, 11.5, 12, 1),
      rect(8, 13, 2, 2.5, 3),
      rect(8, 13, 11.5, 12, 3),
  };
  return lab;
}

Grid leg1_grid() {
  return Grid{{{{3.4, 7}, 0}, {{3.5, 4}, -180}, {{2, 8.5}, 0}, {{3.5, 10}, -90}, {{2, 5.5}, -180}}};
}

// files/param_noise_free.xml of both folders.
SimParameters noise_free_parameters() {
  SimParameters p;
  p.sim_time = 300;
  p.motors_noise = p.obstacle_noise = p.compass_noise = p.beacon_noise = 0.0;
  p.gps_lin_noise = p.gps_dir_noise = 0.0;
  p.gps = true;
  p.score_sensor = false;
  p.obstacle_requestable = p.beacon_requestable = p.ground_requestable = p.compass_requestable = false;
  p.collision_requestable = false;
  p.obstacle_latency = p.beacon_latency = p.ground_latency = p.compass_latency = p.collision_latency = 0;
  return p;
}

struct Tally {
  long compared = 0;
  long equal = 0;
  std::map<std::string, long> mismatches;  // field -> count
  std::vector<std::string> examples;
  void check(bool same, const std::string& field, const std::string& detail) {
    ++compared;
    if (same) {
      ++equal;
      return;
    }
    ++mismatches[field];
    if (examples.size() < 40) examples.push_back(field + " " + detail);
  }
  [[nodiscard]] double percent() const {
    return compared == 0 ? 0.0 : 100.0 * static_cast<double>(equal) / static_cast<double>(compared);
  }
};

template <typename T>
std::string show(const std::optional<T>& v) {
  if (!v) return "absent";
  std::ostringstream s;
  s << *v;
  return s.str();
}

void compare(Tally& tally, int robot, const sim::SensorFrame& f, const RecordedMeasures& m) {
  const std::string where = "robot " + std::to_string(robot) + " t " + std::to_string(m.time) + ": ";
  tally.check(f.time == m.time, "Time", where + std::to_string(f.time) + " vs " + std::to_string(m.time));
  tally.check(f.collision == m.collision, "Collision",
              where + show(f.collision) + " vs " + show(m.collision));
  tally.check(f.compass_deg == m.compass, "Compass", where + show(f.compass_deg) + " vs " + show(m.compass));
  tally.check(f.ground == m.ground, "Ground", where + show(f.ground) + " vs " + show(m.ground));
  for (std::size_t i = 0; i < 4; ++i) {
    tally.check(f.ir[i] == m.ir[i], "IRSensor" + std::to_string(i),
                where + show(f.ir[i]) + " vs " + show(m.ir[i]));
  }
  const bool beacon_present = !f.beacons.empty();
  const std::optional<int> beacon = beacon_present ? f.beacons[0].value_deg : std::nullopt;
  tally.check(beacon_present == m.beacon_present && beacon == m.beacon, "Beacon0",
              where + show(beacon) + " vs " + show(m.beacon));
  const std::optional<double> gx = f.gps ? std::optional<double>(f.gps->x) : std::nullopt;
  const std::optional<double> gy = f.gps ? std::optional<double>(f.gps->y) : std::nullopt;
  tally.check(gx == m.gps_x, "GPS.X", where + show(gx) + " vs " + show(m.gps_x));
  tally.check(gy == m.gps_y, "GPS.Y", where + show(gy) + " vs " + show(m.gps_y));
  tally.check(
      f.leds.end == m.end_led && f.leds.returning == m.returning_led && f.leds.visiting == m.visiting_led,
      "Leds", where);
  tally.check(f.buttons.start == m.start && f.buttons.stop == m.stop, "Buttons", where);
}

struct Case {
  std::string folder;
  SimParameters parameters;
  sim::WorldOptions options;
  Lab lab = leg1_lab();
  Grid grid = leg1_grid();
  std::optional<MeasuresByRobot> recorded;  ///< nullopt: read with the local extractor
};

// Facts of the README seen in our own frames (so an all-equal tally cannot be vacuous).
struct Facts {
  std::map<int, std::vector<long>> collision_times;  // robot -> times with Collision Yes
  long first_beacon_robot1 = -1;
  long ground0_robot1 = 0;
  long ir100_robot3 = 0;
};

// Runs the script; returns the tally over Time 1..300 (first Measures of each Time) in `main`, and over the
// extra frames (the last Time 0 with Start On, the second Time 300 with both buttons Off) in `extra`.
void replay(const Case& c, Tally& main, Tally& extra, Facts& facts) {
  const std::string dir = std::string(TBOTS_SHARED_DIR) + "/recordings/" + c.folder;
  const MeasuresByRobot recorded =
      c.recorded ? *c.recorded : read_measures(dir + "/noise_free_reference.jsonl");
  const std::vector<MotorCommand> commands = read_commands(dir + "/noise_free_reference_commands.csv");
  std::map<std::pair<int, int>, MotorCommand> by_step;
  for (const MotorCommand& m : commands) by_step[{m.robot, m.step}] = m;
  const auto command_for = [&by_step](int robot, int step) {
    const MotorCommand& m = by_step.at({robot, step});
    sim::RobotCommand rc;
    rc.left = m.left;
    rc.right = m.right;
    return rc;
  };
  const auto first_at = [&recorded](int robot, long time, int nth) -> const RecordedMeasures* {
    int seen = 0;
    for (const RecordedMeasures& m : recorded.at(robot)) {
      if (m.time == time && seen++ == nth) return &m;
    }
    return nullptr;
  };
  const auto last_at = [&recorded](int robot, long time) -> const RecordedMeasures* {
    const RecordedMeasures* found = nullptr;
    for (const RecordedMeasures& m : recorded.at(robot)) {
      if (m.time == time) found = &m;
    }
    return found;
  };

  World w(c.lab, c.grid, c.parameters, 1, c.options);
  for (int r = 1; r <= 3; ++r) {
    std::string name = "nf";
    name += std::to_string(r);
    ASSERT_EQ(*w.register_robot(name, r), r);
  }
  w.step();                                                          // Ready -> Stopped
  for (int r = 1; r <= 3; ++r) w.set_command(r, command_for(r, 1));  // answer to the first Measures Time 0
  w.step();
  w.start();
  w.step();  // the cycle in which the viewer's Start is read: Time 0, Start On
  for (int r = 1; r <= 3; ++r) {
    const RecordedMeasures* m = last_at(r, 0);
    ASSERT_NE(m, nullptr);
    compare(extra, r, *w.frame(r), *m);
  }
  for (int k = 1; k <= 300; ++k) {
    if (k >= 2) {
      for (int r = 1; r <= 3; ++r) w.set_command(r, command_for(r, k));
    }
    w.step();
    for (int r = 1; r <= 3; ++r) {
      const RecordedMeasures* m = first_at(r, k, 0);
      ASSERT_NE(m, nullptr) << "no recorded Measures robot " << r << " time " << k;
      const sim::SensorFrame& f = *w.frame(r);
      compare(main, r, f, *m);
      if (f.collision.value_or(false)) facts.collision_times[r].push_back(k);
      if (r == 1 && facts.first_beacon_robot1 < 0 && !f.beacons.empty() && f.beacons[0].value_deg) {
        facts.first_beacon_robot1 = k;
      }
      if (r == 1 && f.ground == 0) ++facts.ground0_robot1;
      if (r == 3 && f.ir[0] == 100.0) ++facts.ir100_robot3;
    }
  }
  w.step();  // after the end: Time 300, both buttons Off
  for (int r = 1; r <= 3; ++r) {
    const RecordedMeasures* m = first_at(r, 300, 1);
    ASSERT_NE(m, nullptr);
    compare(extra, r, *w.frame(r), *m);
  }
}

void report(const std::string& name, const Tally& main, const Tally& extra) {
  std::cout << name << ": Time 1..300: " << main.equal << "/" << main.compared << " fields equal ("
            << main.percent() << " %); extra frames: " << extra.equal << "/" << extra.compared << "\n";
  for (const auto& [field, n] : main.mismatches) std::cout << "  mismatch " << field << " x" << n << "\n";
  for (const auto& [field, n] : extra.mismatches)
    std::cout << "  extra mismatch " << field << " x" << n << "\n";
  for (const std::string& e : main.examples) std::cout << "    " << e << "\n";
  for (const std::string& e : extra.examples) std::cout << "    extra " << e << "\n";
}

std::vector<long> range(long a, long b) {
  std::vector<long> v;
  for (long t = a; t <= b; ++t) v.push_back(t);
  return v;
}

void check_common_facts(const Facts& f) {
  EXPECT_EQ(f.collision_times.at(1), range(281, 300));  // wall 20..24.5 * 11.5..12
  EXPECT_EQ(f.collision_times.at(2), range(102, 110));  // wall face y = 2.5
  EXPECT_EQ(f.collision_times.at(3), range(53, 60));    // robot-robot, robot 2 not blamed
  EXPECT_EQ(f.ground0_robot1, 253 - 192 + 1);
  EXPECT_GT(f.ir100_robot3, 0);
}

bool have_recordings(const std::string& folder) {
  return std::filesystem::exists(std::string(TBOTS_SHARED_DIR) + "/recordings/" + folder +
                                 "/noise_free_reference.jsonl");
}

TEST(ExactReplay, Official2014CooperativeNoiseFree) {
  if (!have_recordings("official-2014-coop")) GTEST_SKIP() << "shared/recordings/official-2014-coop missing";
  Case c;
  c.folder = "official-2014-coop";
  c.parameters = noise_free_parameters();
  c.parameters.n_requests_per_cycle = 4;
  c.options.gps_offset = sim::OfficialGpsOffset;
  Tally main;
  Tally extra;
  Facts facts;
  replay(c, main, extra, facts);
  report("V22 2014", main, extra);
  check_common_facts(facts);
  EXPECT_EQ(facts.first_beacon_robot1, 156);  // within 5.0 of the beacon
  EXPECT_EQ(main.compared, 300L * 3 * 13);
  EXPECT_EQ(main.equal, main.compared);
  EXPECT_EQ(extra.equal, extra.compared);
}

TEST(ExactReplay, Official2022NoiseFreeWithCurSettings) {
  if (!have_recordings("official-2022")) GTEST_SKIP() << "shared/recordings/official-2022 missing";
  Case c;
  c.folder = "official-2022";
  c.parameters = noise_free_parameters();
  c.parameters.n_requests_per_cycle = 0;
  c.parameters.beacon_range = 1e10;  // CUR: no limit
  c.parameters.beacon_sensor = true;
  c.parameters.compass_sensor = true;
  c.parameters.rules = Rules::Competitive;
  c.options.gps_offset = sim::OfficialGpsOffset;
  c.options.gps_forced_on = false;
  Tally main;
  Tally extra;
  Facts facts;
  replay(c, main, extra, facts);
  report("CUR 2022", main, extra);
  check_common_facts(facts);
  EXPECT_EQ(facts.first_beacon_robot1, 122);  // out of the shadow of the wall 15.5..16
  EXPECT_EQ(main.equal, main.compared);
  EXPECT_EQ(extra.equal, extra.compared);
}

// ---- (b) the protocol module's loaders and decoder --------------------------------------------------------

RecordedMeasures from_protocol(const protocol::Measures& m) {
  RecordedMeasures r;
  r.time = static_cast<long>(m.time);
  r.collision = m.collision;
  if (m.compass_deg) r.compass = static_cast<int>(*m.compass_deg);
  r.ground = m.ground;
  r.ir = m.ir;
  if (!m.beacons.empty()) {
    r.beacon_present = true;
    if (m.beacons[0].value_deg) r.beacon = static_cast<int>(*m.beacons[0].value_deg);
  }
  if (m.gps) {
    r.gps_x = m.gps->x;
    r.gps_y = m.gps->y;
  }
  r.end_led = m.leds.end;
  r.returning_led = m.leds.returning;
  r.visiting_led = m.leds.visiting;
  r.start = m.buttons.start;
  r.stop = m.buttons.stop;
  return r;
}

MeasuresByRobot decode_recording(const std::string& path) {
  MeasuresByRobot out;
  for (const test::RecordedDatagram& d : test::read_jsonl(path)) {
    if (d.dir != "sim->robot" || !d.sim_time) continue;
    const auto m = protocol::decode_measures(d.data);
    if (!m.ok()) throw std::runtime_error(path + ":" + std::to_string(d.line) + ": " + m.error().message());
    out[d.robot].push_back(from_protocol(*m));
  }
  return out;
}

Case loaded_case(const std::string& folder, const SimParameters& base) {
  const std::string shared = TBOTS_SHARED_DIR;
  const std::string dir = shared + "/recordings/" + folder;
  auto lab = protocol::load_lab(shared + "/labs/CiberRTSS2008/CiberRTSS08_Leg1Lab.xml");
  auto grid = protocol::load_grid(shared + "/labs/CiberRTSS2008/CiberRTSS08_Leg1Grid.xml");
  auto params = protocol::load_parameters(dir + "/files/param_noise_free.xml", base);
  if (!lab.ok() || !grid.ok() || !params.ok()) throw std::runtime_error("cannot load the official files");
  Case c;
  c.folder = folder;
  c.parameters = *params;
  c.lab = *lab;
  c.grid = *grid;
  c.options.gps_offset = sim::OfficialGpsOffset;
  c.recorded = decode_recording(dir + "/noise_free_reference.jsonl");
  return c;
}

TEST(ExactReplayLoaded, Official2014CooperativeNoiseFree) {
  if (!have_recordings("official-2014-coop")) GTEST_SKIP() << "shared/recordings/official-2014-coop missing";
  const Case c = loaded_case("official-2014-coop", SimParameters{});  // V22 built-in defaults underneath
  EXPECT_EQ(c.parameters.n_requests_per_cycle, 4);
  EXPECT_EQ(c.lab.walls.size(), 11U);
  Tally main;
  Tally extra;
  Facts facts;
  replay(c, main, extra, facts);
  report("V22 2014 (protocol loaders)", main, extra);
  check_common_facts(facts);
  EXPECT_EQ(main.compared, 300L * 3 * 13);
  EXPECT_EQ(main.equal, main.compared);
  EXPECT_EQ(extra.equal, extra.compared);
}

TEST(ExactReplayLoaded, Official2022NoiseFreeWithCurSettings) {
  if (!have_recordings("official-2022")) GTEST_SKIP() << "shared/recordings/official-2022 missing";
  SimParameters cur;  // CUR built-ins where the file is silent
  cur.n_requests_per_cycle = 0;
  cur.beacon_range = 1e10;
  cur.rules = Rules::Competitive;
  Case c = loaded_case("official-2022", cur);
  c.options.gps_forced_on = false;
  EXPECT_EQ(c.parameters.beacon_sensor, std::optional<bool>(true));
  Tally main;
  Tally extra;
  Facts facts;
  replay(c, main, extra, facts);
  report("CUR 2022 (protocol loaders)", main, extra);
  check_common_facts(facts);
  EXPECT_EQ(facts.first_beacon_robot1, 122);
  EXPECT_EQ(main.equal, main.compared);
  EXPECT_EQ(extra.equal, extra.compared);
}

}  // namespace
}  // namespace tbots::replay
