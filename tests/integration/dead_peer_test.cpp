// Dead peers with the real executables over loopback UDP: the simulator killed mid-run, one agent killed
// mid-run, and run-team naming the process that died. The test watches the match as a viewer (status lines
// carry the simulation Time), so "mid-run" is a cycle number, not a delay.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "integration/spawned_process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using tbots::testing::SpawnedProcess;

// Safety nets only: a healthy run ends long before them.
constexpr auto StartDeadline = 20s;
constexpr auto RunDeadline = 120s;

const std::string SimPath = TBOTS_SIM_PATH;
const std::string TbotPath = TBOTS_TBOT_PATH;
const fs::path SourceDir = TBOTS_SOURCE_DIR;
const fs::path BuildDir = TBOTS_BUILD_DIR;

/// A fresh folder for one test's files.
fs::path test_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tbots-dead-peer-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write_parameters(const fs::path& dir, int sim_time) {
  const fs::path p = dir / "params.xml";
  std::ofstream(p) << "<Parameters SimTime=\"" << sim_time << "\"/>\n";
  return p;
}

/// The value of attribute `name` in the first tag of xml.
std::optional<double> attribute(const std::string& xml, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = xml.find(key);
  if (at == std::string::npos) return std::nullopt;
  return std::strtod(xml.c_str() + at + key.size(), nullptr);
}

/// A viewer on 127.0.0.1: registers with <View/> and reads the per-robot status lines.
class Viewer {
 public:
  explicit Viewer(int sim_port) : fd_(socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local);
    sockaddr_in sim{};
    sim.sin_family = AF_INET;
    sim.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    sim.sin_port = htons(static_cast<std::uint16_t>(sim_port));
    const std::string view("<View/>\0", 8);
    sendto(fd_, view.data(), view.size(), 0, reinterpret_cast<sockaddr*>(&sim), sizeof sim);
  }
  ~Viewer() { close(fd_); }
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Reads status lines until one has Time >= t; false if the datagrams stopped for `silence` first.
  bool wait_for_time(long t, std::chrono::milliseconds silence = StartDeadline) {
    while (latest_time_ < t) {
      if (!receive(silence)) return false;
    }
    return true;
  }
  /// Reads until the status lines stop for `silence` (the simulator ended or died).
  void read_until_silent(std::chrono::milliseconds silence) {
    while (receive(silence)) {
    }
  }
  [[nodiscard]] long latest_time() const { return latest_time_; }
  /// Path length of robot id over the status lines read so far (sum of the steps between them).
  [[nodiscard]] double travelled(int id) const {
    const auto it = travelled_.find(id);
    return it == travelled_.end() ? 0.0 : it->second;
  }

 private:
  bool receive(std::chrono::milliseconds timeout) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return false;
    char buffer[65536];
    const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
    if (n <= 0) return false;
    const std::string d(buffer, static_cast<std::size_t>(n));
    if (d.rfind("<Robot ", 0) != 0) return true;  // the Reply, Lab or Grid answers
    const auto id = attribute(d, "Id");
    const auto time = attribute(d, "Time");
    const std::size_t pos = d.find("<Position ");
    if (!id || !time || pos == std::string::npos) return true;
    latest_time_ = std::max(latest_time_, static_cast<long>(*time));
    const std::string position = d.substr(pos);
    const auto x = attribute(position, "X");
    const auto y = attribute(position, "Y");
    if (x && y) {
      const int robot = static_cast<int>(*id);
      const auto last = positions_.find(robot);
      if (last != positions_.end()) travelled_[robot] += std::hypot(*x - last->second.first, *y - last->second.second);
      positions_[robot] = {*x, *y};
    }
    return true;
  }

  int fd_;
  long latest_time_ = -1;
  std::map<int, std::pair<double, double>> positions_;
  std::map<int, double> travelled_;
};

/// tbots-sim on an OS-chosen port, lock-step, output piped; returns its port (0 if it did not report one).
int start_sim(SpawnedProcess& sim) {
  while (auto line = sim.read_line(StartDeadline)) {
    const std::string key = "tbots-sim: listening on 127.0.0.1:";
    if (line->rfind(key, 0) == 0) return std::atoi(line->c_str() + key.size());
  }
  return 0;
}

std::vector<std::string> sim_command(const fs::path& params, int robots, const std::vector<std::string>& extra) {
  std::vector<std::string> argv{SimPath, "--port", "0", "--bind", "127.0.0.1", "--autostart", std::to_string(robots),
                                "--seed", "3", "--param", params.string(),
                                "--lab", (SourceDir / "config/labs/tbots-default-lab.xml").string(),
                                "--grid", (SourceDir / "config/labs/tbots-default-grid.xml").string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

std::vector<std::string> tbot_command(int port, int slot, int timeout_ms) {
  return {TbotPath, "--host", "127.0.0.1", "--port", std::to_string(port), "--pos", std::to_string(slot),
          "--robname", "tbot" + std::to_string(slot), "--config", (SourceDir / "config/tbot.conf").string(),
          "--timeout", std::to_string(timeout_ms), "--end-cycles", "1", "--log-level", "warn"};
}


TEST(DeadPeer, SimulatorKilledMidRunEveryAgentExitsWithAMessage) {
  const fs::path dir = test_dir("sim-killed");
  SpawnedProcess sim(sim_command(write_parameters(dir, 3000), 2, {"--sync", "1000"}));
  ASSERT_TRUE(sim.started());
  const int port = start_sim(sim);
  ASSERT_GT(port, 0) << sim.drain_output(1s);
  Viewer viewer(port);
  SpawnedProcess tbot1(tbot_command(port, 1, 1500), (dir / "tbot1.log").string());
  SpawnedProcess tbot2(tbot_command(port, 2, 1500), (dir / "tbot2.log").string());
  ASSERT_TRUE(viewer.wait_for_time(30)) << "the match did not reach cycle 30";

  sim.kill(SIGKILL);
  sim.wait(RunDeadline);
  for (auto* tbot : {&tbot1, &tbot2}) {
    tbot->wait(RunDeadline);
    EXPECT_FALSE(tbot->killed_by_deadline()) << "a tbot hung after the simulator died";
    ASSERT_TRUE(tbot->exit_code().has_value());
    EXPECT_EQ(*tbot->exit_code(), 1);
  }
  for (const char* log : {"tbot1.log", "tbot2.log"}) {
    const std::string text = tbots::testing::read_text_file((dir / log).string());
    EXPECT_NE(text.find("tbot: simulator silent for 1500 ms"), std::string::npos) << log << ":\n" << text;
  }
  fs::remove_all(dir);
}

TEST(DeadPeer, OneAgentKilledTheOthersAndTheSimulatorGoOn) {
  const fs::path dir = test_dir("tbot-killed");
  const fs::path result = dir / "result.json";
  SpawnedProcess sim(sim_command(write_parameters(dir, 200), 3,
                                 {"--sync", "300", "--sync-patience", "2", "--result", result.string()}));
  ASSERT_TRUE(sim.started());
  const int port = start_sim(sim);
  ASSERT_GT(port, 0) << sim.drain_output(1s);
  Viewer viewer(port);
  SpawnedProcess tbot1(tbot_command(port, 1, 5000), (dir / "tbot1.log").string());
  SpawnedProcess tbot2(tbot_command(port, 2, 5000), (dir / "tbot2.log").string());
  SpawnedProcess tbot3(tbot_command(port, 3, 5000), (dir / "tbot3.log").string());
  ASSERT_TRUE(viewer.wait_for_time(30));
  const double before_kill_1 = viewer.travelled(1);
  const double before_kill_3 = viewer.travelled(3);

  tbot2.kill(SIGKILL);
  viewer.read_until_silent(5s);
  sim.wait(RunDeadline);
  ASSERT_TRUE(sim.exit_code().has_value());
  EXPECT_EQ(*sim.exit_code(), 0) << sim.drain_output(1s);
  EXPECT_EQ(viewer.latest_time(), 200) << "the simulator did not run to SimTime without the dead agent";
  // 170 cycles of a working robot cover several units even along walls (full speed is 0.15 per cycle); the
  // net displacement is no measure: a robot may come back near where it was.
  RecordProperty("travelled_after_kill_1", std::to_string(viewer.travelled(1) - before_kill_1));
  RecordProperty("travelled_after_kill_3", std::to_string(viewer.travelled(3) - before_kill_3));
  EXPECT_GT(viewer.travelled(1) - before_kill_1, 3.0) << "robot 1 stopped working";
  EXPECT_GT(viewer.travelled(3) - before_kill_3, 3.0) << "robot 3 stopped working";
  for (auto* tbot : {&tbot1, &tbot3}) {
    tbot->wait(RunDeadline);
    ASSERT_TRUE(tbot->exit_code().has_value());
    EXPECT_EQ(*tbot->exit_code(), 0) << "a surviving agent did not see the end of the run";
  }
  const std::string json = tbots::testing::read_text_file(result.string());
  EXPECT_NE(json.find("\"end_reason\":\"sim_time\""), std::string::npos) << json;
  fs::remove_all(dir);
}

/// Pid of the child of `parent` whose command line contains `needle` (NUL-separated arguments), or 0.
pid_t child_with_argument(pid_t parent, const std::string& needle) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = tbots::testing::read_text_file((entry.path() / "stat").string());
    const std::size_t close_paren = stat.rfind(')');
    if (close_paren == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(stat.c_str() + close_paren + 1, " %c %d", &state, &ppid) != 2 || ppid != parent) continue;
    if (tbots::testing::read_text_file((entry.path() / "cmdline").string()).find(needle) != std::string::npos) {
      return static_cast<pid_t>(std::stoi(name));
    }
  }
  return 0;
}

TEST(DeadPeer, RunTeamNamesTheAgentThatWasKilled) {
  if (!fs::exists(SourceDir / "scripts/run-team") || !fs::exists("/usr/bin/python3")) {
    GTEST_SKIP() << "scripts/run-team or python3 not found";
  }
  const fs::path dir = test_dir("run-team");
  SpawnedProcess run_team({"/bin/bash", (SourceDir / "scripts/run-team").string(), "--build-dir", BuildDir.string(),
                           "--robots", "2", "--param", write_parameters(dir, 200).string(),
                           "--out", (dir / "run").string()});
  ASSERT_TRUE(run_team.started());
  int port = 0;
  while (auto line = run_team.read_line(StartDeadline)) {
    const std::string key = "run-team: tbots-sim on 127.0.0.1:";
    if (line->rfind(key, 0) == 0) {
      port = std::atoi(line->c_str() + key.size());
      break;
    }
  }
  ASSERT_GT(port, 0) << run_team.drain_output(1s);
  Viewer viewer(port);
  ASSERT_TRUE(viewer.wait_for_time(20));
  const pid_t tbot2 = child_with_argument(run_team.pid(), std::string("--pos\0" "2\0", 8));
  ASSERT_GT(tbot2, 0) << "tbot2 not found among run-team's children";
  kill(tbot2, SIGKILL);

  const std::string output = run_team.drain_output(RunDeadline);
  run_team.wait(RunDeadline);
  ASSERT_TRUE(run_team.exit_code().has_value());
  EXPECT_EQ(*run_team.exit_code(), 1) << output;
  EXPECT_NE(output.find("run-team: tbot2 was killed by signal 9 (SIGKILL)"), std::string::npos) << output;
  EXPECT_EQ(output.find("run-team: tbot1"), std::string::npos) << "tbot1 is reported although it ended well:\n" << output;
  EXPECT_NE(output.find("ended at cycle 200"), std::string::npos) << output;
  fs::remove_all(dir);
}

}  // namespace
