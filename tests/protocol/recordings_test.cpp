// Golden tests against the real packets of the official simulators (shared/recordings): every datagram
// decodes, and the simulator-side encoders give back the recorded bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "shared_files.hpp"
#include "support/jsonl.hpp"
#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/protocol/viewer.hpp"

namespace tbots::protocol {
namespace {

namespace fs = std::filesystem;
using tbots::test::read_jsonl;
using tbots::test::RecordedDatagram;

const std::string Folder2014 = "official-2014-coop";
const std::string Folder2022 = "official-2022";

struct Recording {
  std::string folder;
  std::string name;  // file stem
  std::vector<RecordedDatagram> lines;
};

bool is_viewer_file(const std::string& name) {
  return name.size() > 7 && name.substr(name.size() - 7) == "_viewer";
}

std::vector<Recording> recordings(bool viewer_files) {
  std::vector<Recording> out;
  for (const std::string& folder : {Folder2014, Folder2022}) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(test::recordings_dir() / folder)) {
      if (e.path().extension() == ".jsonl" && is_viewer_file(e.path().stem().string()) == viewer_files) {
        files.push_back(e.path());
      }
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      out.push_back(Recording{folder, f.stem().string(), read_jsonl(f.string())});
    }
  }
  return out;
}

const RecordedDatagram* find_line(const Recording& r, const std::string& dir, int robot, long long time) {
  for (const RecordedDatagram& d : r.lines) {
    if (d.dir == dir && d.robot == robot && d.sim_time == time) return &d;
  }
  return nullptr;
}

const Recording& by_name(const std::vector<Recording>& all, const std::string& folder,
                         const std::string& name) {
  for (const Recording& r : all) {
    if (r.folder == folder && r.name == name) return r;
  }
  throw std::runtime_error("no recording " + folder + "/" + name);
}

// Each simulator datagram ends with exactly one NUL (PROTOCOL.md 1.1).
std::string_view body_of_sim_datagram(const RecordedDatagram& d) {
  EXPECT_FALSE(d.data.empty());
  EXPECT_EQ(d.data.back(), '\0') << "line " << d.line;
  EXPECT_EQ(d.data.find('\0'), d.data.size() - 1) << "line " << d.line;
  return strip_nuls(d.data);
}

TEST(Recordings, EverySimToRobotDatagramDecodesAndReencodesByteForByte) {
  TBOTS_SKIP_IF_MISSING(test::recordings_dir());
  std::map<std::string, int> measures;
  std::map<std::string, int> replies;
  for (const Recording& r : recordings(false)) {
    for (const RecordedDatagram& d : r.lines) {
      if (d.dir != "sim->robot") continue;
      const std::string_view body = body_of_sim_datagram(d);
      if (body.substr(0, 6) == "<Reply") {
        const auto reply = decode_reply(d.data);
        ASSERT_TRUE(reply.ok()) << r.name << ":" << d.line << ": " << reply.error().message();
        EXPECT_EQ(encode_reply(*reply), body) << r.name << ":" << d.line;
        ++replies[r.folder];
      } else {
        const auto m = decode_measures(d.data);
        ASSERT_TRUE(m.ok()) << r.name << ":" << d.line << ": " << m.error().message();
        EXPECT_EQ(m->time, d.sim_time) << r.name << ":" << d.line;
        EXPECT_EQ(encode_measures(*m), body) << r.name << ":" << d.line;
        ++measures[r.folder];
      }
    }
  }
  std::cout << "[recordings] sim->robot checked: " << Folder2014 << " " << measures[Folder2014]
            << " Measures + " << replies[Folder2014] << " Replies; " << Folder2022 << " "
            << measures[Folder2022] << " Measures + " << replies[Folder2022] << " Replies\n";
  // The recordings are fixed data: a count that changes means lines were skipped.
  EXPECT_EQ(measures[Folder2014], 2844);
  EXPECT_EQ(replies[Folder2014], 20);
  EXPECT_EQ(measures[Folder2022], 2137);
  EXPECT_EQ(replies[Folder2022], 16);
}

TEST(Recordings, SpotChecksAgainstTheText) {
  TBOTS_SKIP_IF_MISSING(test::recordings_dir());
  const auto all = recordings(false);

  // 2014 noise-free run, robot 1 at Time 0: exact values.
  const auto* d = find_line(by_name(all, Folder2014, "noise_free_reference"), "sim->robot", 1, 0);
  ASSERT_NE(d, nullptr);
  auto m = decode_measures(d->data);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->collision, false);
  EXPECT_EQ(m->compass_deg, 0.0);
  EXPECT_EQ(m->ground, -1);
  EXPECT_EQ(m->ir[0], 0.2);
  EXPECT_EQ(m->ir[1], 0.6);
  EXPECT_EQ(m->ir[2], 0.6);
  EXPECT_EQ(m->ir[3], 0.3);
  ASSERT_EQ(m->beacons.size(), 1U);
  EXPECT_FALSE(m->beacons[0].value_deg.has_value());  // NotVisible
  ASSERT_TRUE(m->gps.has_value());
  EXPECT_EQ(m->gps->x, 843.6);
  EXPECT_EQ(m->gps->y, 401.4);
  EXPECT_FALSE(m->buttons.start);
  EXPECT_TRUE(m->buttons.stop);

  // Protocol recording: the 100-character message of robot 2 (said at t=30) heard by robot 1 in Measures 31.
  const Recording& protocol = by_name(all, Folder2014, "protocol_RTSS08Leg1");
  d = find_line(protocol, "sim->robot", 1, 31);
  ASSERT_NE(d, nullptr);
  m = decode_measures(d->data);
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m->messages.size(), 1U);
  EXPECT_EQ(m->messages[0].from, 2);
  EXPECT_EQ(m->messages[0].text.size(), 100U);
  EXPECT_EQ(m->messages[0].text.substr(0, 12), "R2-100chars:");
  EXPECT_EQ(m->ir[0], 1.1);
  EXPECT_FALSE(m->compass_deg.has_value());  // not requested that cycle (V22: requestable)

  // A Say without CDATA (robot 1 at t=60) is delivered, re-emitted as CDATA.
  bool plain = false;
  for (const RecordedDatagram& line : protocol.lines) {
    if (line.dir != "sim->robot" || line.sim_time != 61) continue;
    const auto mm = decode_measures(line.data);
    ASSERT_TRUE(mm.ok());
    for (const HeardMessage& h : mm->messages) plain |= h.text == "plain text, no CDATA, from robot 1";
  }
  EXPECT_TRUE(plain);

  // The end of a simulation: Time frozen at SimTime, first Start On, then both buttons Off.
  const Recording& endsim = by_name(all, Folder2014, "endsim_simtime40");
  int both_off = 0;
  for (const RecordedDatagram& line : endsim.lines) {
    if (line.dir != "sim->robot" || line.sim_time != 40) continue;
    const auto mm = decode_measures(line.data);
    ASSERT_TRUE(mm.ok());
    if (!mm->buttons.start && !mm->buttons.stop) ++both_off;
  }
  EXPECT_GT(both_off, 10);

  // Cooperative: in Measures 45 the simulator itself switched ReturningLed on for all five robots.
  const Recording& coop = by_name(all, Folder2014, "coop_5robots_enter_target");
  for (int robot = 1; robot <= 5; ++robot) {
    d = find_line(coop, "sim->robot", robot, 45);
    ASSERT_NE(d, nullptr) << robot;
    m = decode_measures(d->data);
    ASSERT_TRUE(m.ok());
    EXPECT_TRUE(m->leds.returning) << robot;
    EXPECT_TRUE(m->leds.visiting) << robot;
  }

  // 2022 say recording: <&>'" inside CDATA, and a UTF-8 text re-encoded to Latin-1 by the simulator.
  const Recording& say = by_name(all, Folder2022, "d_say");
  bool specials = false;
  bool latin1 = false;
  for (const RecordedDatagram& line : say.lines) {
    if (line.dir != "sim->robot" || !line.sim_time) continue;
    const auto mm = decode_measures(line.data);
    ASSERT_TRUE(mm.ok());
    for (const HeardMessage& h : mm->messages) {
      specials |= h.text.substr(0, 5) == "<&>'\"" && h.text.size() == 100;
      latin1 |= h.text.find("ol\xe1") != std::string::npos;
    }
  }
  EXPECT_TRUE(specials);
  EXPECT_TRUE(latin1);

  // 2022 all sensors: Score element, visible beacon.
  d = find_line(by_name(all, Folder2022, "b_wall_allsensors"), "sim->robot", 1, 0);
  ASSERT_NE(d, nullptr);
  m = decode_measures(d->data);
  ASSERT_TRUE(m.ok());
  ASSERT_TRUE(m->score.has_value());
  EXPECT_EQ(m->score->visited_mask, "0");
  ASSERT_EQ(m->beacons.size(), 1U);
  EXPECT_EQ(m->beacons[0].value_deg, 89.0);
}

template <typename T>
std::optional<Error> error_of(const Result<T>& r) {
  if (r.ok()) return std::nullopt;
  return r.error();
}

bool rejected_by_the_official_simulator(const std::string& body, std::size_t raw_size) {
  static const std::set<std::string> rejected = {
      R"(<Robot Name="badreg" Id="1")",
      "<Hello/>",
      "garbage",
      R"(<Actions LeftMotor="0.1" RightMotor="0.1">)",
      R"(<Actions LeftMotor=0.05 RightMotor="0.05"/>)",
      "this is not xml",
      "",
      R"(<Foo Bar="1"/>)",
      R"(<Actions LeftMotor="0.05" RightMotor="0.05"/><Actions/>)",
      "\xff\xfe",
      R"(<Actions><SensorRequests IRSensor0="Yes"></Actions>)",
      R"(<actions leftmotor="0.1" rightmotor="0.1"/>)",
  };
  // Longer than the official 1023-byte read buffer: cut, then not well-formed.
  return rejected.count(body) > 0 || raw_size > 1024;
}

TEST(Recordings, EveryRobotToSimDatagramDecodesUnlessTheSimulatorRejectedIt) {
  TBOTS_SKIP_IF_MISSING(test::recordings_dir());
  std::map<std::string, int> accepted;
  std::map<std::string, int> refused;
  int strict_only = 0;
  for (const Recording& r : recordings(false)) {
    int registration_port = -1;
    for (const RecordedDatagram& d : r.lines) {
      if (d.dir != "robot->sim") continue;
      if (registration_port < 0) registration_port = d.port;
      const std::string body(strip_nuls(d.data));
      const bool registration = d.port == registration_port;
      const std::optional<Error> error =
          registration ? error_of(decode_registration(d.data)) : error_of(decode_actions(d.data));
      const std::string at = r.folder + "/" + r.name + ":" + std::to_string(d.line);
      if (body == R"(<Actions LeftMotor="abc" RightMotor="0.1"/>)") {
        // Accepted by the official simulator (read as 0), refused by our strict decoder (documented).
        EXPECT_TRUE(error.has_value()) << at;
        ++strict_only;
      } else if (rejected_by_the_official_simulator(body, d.data.size())) {
        EXPECT_TRUE(error.has_value()) << at << ": " << body.substr(0, 80);
        ++refused[r.folder];
      } else {
        EXPECT_FALSE(error.has_value()) << at << ": " << error->message() << " in " << body.substr(0, 120);
        ++accepted[r.folder];
      }
    }
  }
  std::cout << "[recordings] robot->sim checked: " << Folder2014 << " " << accepted[Folder2014]
            << " accepted; " << Folder2022 << " " << accepted[Folder2022] << " accepted, "
            << refused[Folder2022] << " refused as by the official simulator, " << strict_only
            << " refused by our strict decoder only\n";
  EXPECT_EQ(refused[Folder2014], 0);
  // e_malformed: 3 registrations and 10 actions (one of them oversized); d_say: one oversized action.
  EXPECT_EQ(refused[Folder2022], 14);
  EXPECT_EQ(strict_only, 1);
  EXPECT_EQ(accepted[Folder2014], 20 + 3576);
  EXPECT_EQ(accepted[Folder2022], 1878);
}

TEST(Recordings, AcceptedActionsCarryWhatTheSimulatorApplied) {
  auto a = decode_actions(
      std::string(R"(<Actions><SensorRequests IRSensor0="Yes" IRSensor0="Yes" Ground="Yes"/></Actions>)") +
      '\0');
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->sensor_requests, (std::vector<SensorName>{"IRSensor0", "IRSensor0", "Ground"}));
  a = decode_actions(std::string(R"(<Actions LeftMotor="0.04" RightMotor="0.04"/>)") + '\0' +
                     "<garbage after NUL");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->left_motor, 0.04);
  a = decode_actions(R"(<?xml version="1.0"?><Actions LeftMotor="0.05" RightMotor="0.05"/>)");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->right_motor, 0.05);
  a = decode_actions(
      std::string(
          R"(<Actions LeftMotor="0.02" RightMotor="0.02"><SensorRequests Ground="Yes" )"
          R"(Beacon0="Yes"/><Say><![CDATA[one datagram: motors+requests+say (robot 2)]]></Say></Actions>)") +
      "\n" + '\0');
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->sensor_requests.size(), 2U);
  EXPECT_EQ(a->say, "one datagram: motors+requests+say (robot 2)");
}

std::string grid_path_of(const std::string& folder, const std::string& reply_grid) {
  if (reply_grid.rfind("Labs/", 0) == 0) return (test::labs_dir() / reply_grid.substr(5)).string();
  return (test::recordings_dir() / folder / reply_grid).string();
}

TEST(Recordings, ViewerTrafficRoundTripsAndLabGridAnswersAreReproduced) {
  TBOTS_SKIP_IF_MISSING(test::recordings_dir());
  TBOTS_SKIP_IF_MISSING(test::labs_dir());
  const auto leg1 = load_lab((test::labs_dir() / "CiberRTSS2008/CiberRTSS08_Leg1Lab.xml").string());
  ASSERT_TRUE(leg1.ok()) << leg1.error().message();
  const std::string leg1_xml = encode_lab(*leg1);
  std::map<std::string, int> status_lines;
  std::map<std::string, int> other;
  int labs = 0;
  int grids = 0;
  for (const Recording& r : recordings(true)) {
    std::optional<std::string> grid_file;
    for (const RecordedDatagram& d : r.lines) {
      const std::string at = r.folder + "/" + r.name + ":" + std::to_string(d.line);
      if (d.dir == "viewer->sim") {
        const std::string body(strip_nuls(d.data));
        if (body.rfind("<View/>", 0) == 0) {
          const auto reg = decode_registration(d.data);
          ASSERT_TRUE(reg.ok()) << at;
          EXPECT_EQ(reg->kind, ClientKind::View);
        } else {
          const auto c = decode_viewer_command(d.data);
          ASSERT_TRUE(c.ok()) << at << ": " << c.error().message();
          EXPECT_EQ(encode_viewer_command(*c), body) << at;
        }
        ++other[r.folder];
        continue;
      }
      const std::string_view body = body_of_sim_datagram(d);
      if (body.rfind("<Robot", 0) == 0) {
        const auto s = decode_robot_status(d.data);
        ASSERT_TRUE(s.ok()) << at << ": " << s.error().message();
        EXPECT_EQ(encode_robot_status(*s), body) << at;
        ++status_lines[r.folder];
      } else if (body.rfind("<Reply", 0) == 0) {
        const auto reply = decode_reply(d.data);
        ASSERT_TRUE(reply.ok()) << at << ": " << reply.error().message();
        EXPECT_EQ(encode_reply(*reply), body) << at;
        grid_file = reply->parameters->grid;
        ++other[r.folder];
      } else if (body.rfind("<Lab", 0) == 0) {
        // LabReq answer: the official lab file loaded and written back gives the recorded bytes.
        EXPECT_EQ(leg1_xml, body) << at;
        const auto parsed = parse_lab(body, "recorded Lab");
        ASSERT_TRUE(parsed.ok()) << parsed.error().message();
        EXPECT_EQ(encode_lab(*parsed), body);
        ++labs;
      } else if (body.rfind("<Grid", 0) == 0) {
        ASSERT_TRUE(grid_file.has_value()) << at;
        const auto grid = load_grid(grid_path_of(r.folder, *grid_file));
        ASSERT_TRUE(grid.ok()) << grid.error().message();
        EXPECT_EQ(encode_grid(*grid), body) << at << " (" << *grid_file << ")";
        ++grids;
      } else {
        ADD_FAILURE() << at << ": unexpected " << body.substr(0, 40);
      }
    }
  }
  std::cout << "[recordings] viewer checked: " << Folder2014 << " " << status_lines[Folder2014]
            << " status lines + " << other[Folder2014] << " other; " << Folder2022 << " "
            << status_lines[Folder2022] << " status lines + " << other[Folder2022] << " other; " << labs
            << " Lab and " << grids << " Grid answers\n";
  EXPECT_EQ(status_lines[Folder2014], 605 + 505 + 146 + 954 + 486);
  EXPECT_EQ(status_lines[Folder2022], 60 + 216 + 216 + 126 + 126 + 332 + 61 + 990);
  EXPECT_EQ(labs, 6);
  EXPECT_EQ(grids, 6);
}

TEST(Recordings, AStatusLineFromPlainValues) {
  TBOTS_SKIP_IF_MISSING(test::recordings_dir());
  const RobotStatus s{
      .name = "rec2", .id = 2, .visited_mask = "0", .state = "Stopped", .x = 3.5, .y = 4, .dir_deg = -180};
  const auto lines =
      read_jsonl((test::recordings_dir() / Folder2014 / "protocol_RTSS08Leg1_viewer.jsonl").string());
  bool found = false;
  for (const RecordedDatagram& d : lines) {
    found |= d.dir == "sim->viewer" && strip_nuls(d.data) == encode_robot_status(s);
  }
  EXPECT_TRUE(found) << encode_robot_status(s);
}

struct ParamRun {
  std::string folder;
  std::string recording;
  std::string param_file;  // empty: built-in defaults
};

SimParameters current_release_defaults() {
  SimParameters p;
  p.gps = false;
  p.beacon_sensor = false;
  p.compass_sensor = true;
  p.n_requests_per_cycle = 0;
  p.obstacle_requestable = p.beacon_requestable = p.ground_requestable = p.compass_requestable = false;
  p.beacon_latency = p.compass_latency = 0;
  return p;
}

TEST(Recordings, ParameterFilesGiveTheRecordedReplies) {
  TBOTS_SKIP_IF_MISSING(test::recordings_dir());
  const ParamRun runs[] = {
      {Folder2014, "protocol_RTSS08Leg1", ""},
      {Folder2014, "coop_5robots_enter_target", ""},
      {Folder2014, "endsim_simtime40", "simtime40.xml"},
      {Folder2014, "noise_free_reference", "param_noise_free.xml"},
      {Folder2022, "a_registration", ""},
      {Folder2022, "b_wall_allsensors", "param_b_allsensors.xml"},
      {Folder2022, "b_wall_requestable", "param_b_requestable.xml"},
      {Folder2022, "c_target", "param_c_target.xml"},
      {Folder2022, "d_say", "param_d_say.xml"},
      {Folder2022, "e_malformed", "param_e.xml"},
      {Folder2022, "noise_free_reference", "param_noise_free.xml"},
  };
  for (const ParamRun& run : runs) {
    const auto lines =
        read_jsonl((test::recordings_dir() / run.folder / (run.recording + ".jsonl")).string());
    const auto it = std::find_if(lines.begin(), lines.end(), [](const RecordedDatagram& d) {
      return d.dir == "sim->robot" && strip_nuls(d.data).find("Status=\"Ok\"") != std::string_view::npos;
    });
    ASSERT_NE(it, lines.end()) << run.recording;
    const auto recorded = decode_reply(it->data);
    ASSERT_TRUE(recorded.ok());
    const SimParameters base = run.folder == Folder2014 ? SimParameters{} : current_release_defaults();
    SimParameters p = base;
    if (!run.param_file.empty()) {
      const auto loaded =
          load_parameters((test::recordings_dir() / run.folder / "files" / run.param_file).string(), base);
      ASSERT_TRUE(loaded.ok()) << loaded.error().message();
      p = *loaded;
    }
    p.lab = recorded->parameters->lab;
    p.grid = recorded->parameters->grid;
    EXPECT_EQ(encode_reply(Reply{ReplyStatus::Ok, p}), strip_nuls(it->data))
        << run.folder << "/" << run.recording;
  }
}

}  // namespace
}  // namespace tbots::protocol
