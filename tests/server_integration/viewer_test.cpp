// The viewer protocol through the server (PROTOCOL.md 1.7, 8.5): <View/>, LabReq / GridReq answers as
// recorded, Start / Stop, robot removal, and one <Robot> status datagram per robot per cycle.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "harness.hpp"
#include "tbots/protocol/viewer.hpp"

namespace tbots::server_test {
namespace {

std::string recorded_viewer_answer(const std::string& prefix) {
  for (const auto& d : test::read_jsonl((coop_recordings() / "protocol_RTSS08Leg1_viewer.jsonl").string())) {
    if (d.dir == "sim->viewer" && d.data.rfind(prefix, 0) == 0) return d.data;
  }
  return {};
}

TEST(ServerViewer, ViewLabGridStartStopRemoveAndStatusLines) {
  TBOTS_REQUIRE_SHARED();
  const std::string recorded_lab = recorded_viewer_answer("<Lab ");
  const std::string recorded_grid = recorded_viewer_answer("<Grid>");
  ASSERT_FALSE(recorded_lab.empty());
  ASSERT_FALSE(recorded_grid.empty());

  SimParameters params;
  params.sim_time = 14;
  const Lab lab = load_lab_or_throw(leg1_lab_path());
  const Grid grid = load_grid_or_throw(leg1_grid_path());
  ServerRun run(sim::World(lab, grid, params, 11), grid, test_config());  // no autostart: the viewer starts

  TestClient r1, r2, viewer;
  const auto reply1 = r1.register_at(run.port(), robot_registration("v1", 1));
  ASSERT_TRUE(reply1);
  viewer.send_to(run.port(), with_nul("<View/>\n"));
  r2.send_to(run.port(), robot_registration("v2", 2));
  ASSERT_TRUE(r1.receive_measures());
  const std::string move = with_nul("<Actions LeftMotor=\"0.03\" RightMotor=\"0.03\"/>");
  r1.send(move);
  const auto viewer_reply = viewer.receive();
  ASSERT_TRUE(viewer_reply);
  EXPECT_EQ(viewer_reply->bytes, reply1->bytes) << "viewers get the same Reply as robots";
  EXPECT_NE(viewer_reply->port, run.port());
  viewer.set_peer_port(viewer_reply->port);
  const auto reply2 = r2.receive();
  ASSERT_TRUE(reply2);
  r2.set_peer_port(reply2->port);

  std::vector<std::string> viewer_datagrams;
  const auto read_viewer = [&] {
    while (auto v = viewer.receive(std::chrono::milliseconds(0))) viewer_datagrams.push_back(v->bytes);
  };
  const auto has_viewer = [&](const std::string& prefix) {
    return std::any_of(viewer_datagrams.begin(), viewer_datagrams.end(),
                       [&](const std::string& d) { return d.rfind(prefix, 0) == 0; });
  };

  viewer.send(with_nul("<LabReq/>"));
  viewer.send(with_nul("<GridReq/>"));
  bool start_sent = false;
  bool stop_sent = false;
  bool restarted = false;
  bool remove_sent = false;
  bool r2_active = true;
  long stopped_at = -1;
  int frozen_cycles = 0;
  bool saw_stop_button = false;
  bool ended = false;
  for (int i = 0; i < 200 && !ended; ++i) {
    const auto m1 = r1.receive_measures();
    ASSERT_TRUE(m1) << "cycle " << i;
    bool r2_last = false;
    if (r2_active) {
      ASSERT_TRUE(r2.receive_measures());
      r2_last = remove_sent;  // its last Measures: the removal takes effect at the end of this cycle
    }
    read_viewer();
    ended = run_ended(*m1);
    if (ended) break;
    const long t = measures_time(*m1);
    if (!start_sent && has_viewer("<Lab ") && has_viewer("<Grid>")) {
      viewer.send(with_nul("<Start/>"));
      start_sent = true;
    } else if (!stop_sent && t == 4) {
      viewer.send(with_nul("<Stop/>"));
      stop_sent = true;
    } else if (stop_sent && !restarted) {
      if (m1->find("<Buttons Start=\"Off\" Stop=\"On\"/>") != std::string::npos) saw_stop_button = true;
      if (stopped_at == t) ++frozen_cycles;
      stopped_at = t;
      if (frozen_cycles >= 2) {
        viewer.send(with_nul("<Start/>"));
        restarted = true;
      }
    } else if (restarted && !remove_sent && t == 9) {
      viewer.send(with_nul("<Robot Id=\"2\" Removed=\"Yes\"/>"));
      remove_sent = true;
    }
    r1.send(move);
    if (r2_active) r2.send(move);  // answered, or the lock-step would wait for it
    if (r2_last) r2_active = false;
  }
  EXPECT_FALSE(r2_active);

  EXPECT_TRUE(ended);
  const auto& summary = run.join();
  read_viewer();
  EXPECT_EQ(summary.reason, sim_server::EndReason::SimTime);
  EXPECT_TRUE(saw_stop_button);
  EXPECT_EQ(run.server().counters().sync_timeouts, 0U);
  EXPECT_GE(frozen_cycles, 2) << "time stands still while stopped";
  EXPECT_FALSE(r2.receive(std::chrono::milliseconds(0))) << "a removed robot gets no Measures";

  // The Lab and Grid answers are the recorded ones, byte for byte.
  int labs = 0;
  int grids = 0;
  std::map<long, std::set<int>> ids_by_time;
  std::map<int, std::set<std::string>> states_by_id;
  std::map<int, int> lines_by_id;
  for (const std::string& d : viewer_datagrams) {
    if (d.rfind("<Lab ", 0) == 0) {
      EXPECT_EQ(d, recorded_lab);
      ++labs;
      continue;
    }
    if (d.rfind("<Grid>", 0) == 0) {
      EXPECT_EQ(d, recorded_grid);
      ++grids;
      continue;
    }
    const auto s = protocol::decode_robot_status(d);
    ASSERT_TRUE(s.ok()) << s.error().message() << "\n" << d;
    ASSERT_EQ(d.back(), '\0');
    ids_by_time[s->time].insert(s->id);
    states_by_id[s->id].insert(s->state);
    ++lines_by_id[s->id];
  }
  EXPECT_EQ(labs, 1);
  EXPECT_EQ(grids, 1);
  // One line per robot per cycle: both robots have as many lines (robot 2 is still listed once Removed).
  EXPECT_EQ(lines_by_id[1], lines_by_id[2]);
  EXPECT_EQ(static_cast<std::uint64_t>(lines_by_id[1]) * 2, run.server().counters().viewer_datagrams_sent);
  EXPECT_EQ(ids_by_time.rbegin()->first, 14);
  for (const auto& [time, ids] : ids_by_time) EXPECT_EQ(ids, (std::set<int>{1, 2})) << "time " << time;
  EXPECT_TRUE(states_by_id[1].count("Stopped"));
  EXPECT_TRUE(states_by_id[1].count("Running"));
  EXPECT_TRUE(states_by_id[2].count("Removed"));
}

}  // namespace
}  // namespace tbots::server_test
