#include "tbots_compete/runner.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "tbots/protocol/lab_files.hpp"
#include "tbots/render/json.hpp"
#include "tbots/render/picture.hpp"
#include "tbots/render/trace.hpp"
#include "tbots_compete/process.hpp"

namespace tbots::compete {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto PollPeriod = std::chrono::milliseconds(5);

std::optional<std::string> read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

std::string first_line(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.size() > 200 ? line.substr(0, 200) + "..." : line;
}

std::string last_line(const std::string& text) {
  std::size_t end = text.find_last_not_of("\n");
  if (end == std::string::npos) return {};
  const std::size_t begin = text.rfind('\n', end);
  return first_line(text.substr(begin == std::string::npos ? 0 : begin + 1,
                                end + 1 - (begin == std::string::npos ? 0 : begin + 1)));
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

Status RunnerConfig::validate() const {
  if (sim_exe.empty()) return Error{"--sim", "no tbots-sim executable"};
  if (tbot_exe.empty()) return Error{"--tbot", "no tbot executable"};
  if (robots < 1 || robots > 99) return Error{"--robots", "must be in 1..99"};
  if (match_timeout.count() <= 0) return Error{"--timeout", "must be > 0"};
  if (port_timeout.count() <= 0 || agent_grace.count() < 0) return Error{"timeouts", "must be > 0"};
  return ok_status();
}

std::vector<std::string> sim_command(const RunnerConfig& config, const MatchJob& job) {
  const fs::path f(job.folder);
  std::vector<std::string> cmd{config.sim_exe,
                               "--port",
                               "0",
                               "--bind",
                               "127.0.0.1",
                               "--sync",
                               "--autostart",
                               std::to_string(job.robots),
                               "--seed",
                               std::to_string(job.seed),
                               "--lab",
                               job.maze.lab,
                               "--grid",
                               job.maze.grid};
  if (config.param_file) {
    cmd.push_back("--param");
    cmd.push_back(*config.param_file);
  }
  // The simulator's own guards end a match whose agents died. Our timeout kills a match that runs too long
  // (status Timeout); the simulator's wall-time guard only ends one whose runner is gone, so it comes 5 s
  // later: with the same limit the two raced, and a loaded machine let the guard win (status Ok).
  const auto wall_ms = config.match_timeout.count() + 5000;
  cmd.insert(cmd.end(), {"--result", (f / "result.json").string(), "--trace", (f / "trace.jsonl").string(),
                         "--log", (f / "sim.log").string(), "--idle-timeout", "10000", "--max-wall-time",
                         std::to_string(wall_ms)});
  cmd.insert(cmd.end(), config.sim_args.begin(), config.sim_args.end());
  return cmd;
}

std::vector<std::string> tbot_command(const RunnerConfig& config, const MatchJob&, int slot, int port) {
  std::vector<std::string> cmd{config.tbot_exe, "--host", "127.0.0.1", "--port", std::to_string(port),
                               "--pos", std::to_string(slot), "--robname", "tbot" + std::to_string(slot),
                               // The simulator lingers 20 cycles without waiting for answers; an agent
                               // that reads only the newest of queued Measures may see just one of them.
                               "--end-cycles", "1",
                               // Lock-step: an agent woken by its Measures does not preempt the simulator
                               // sending the others' (tbot --sched; a --tbot-arg given later wins).
                               "--sched", "batch"};
  if (config.tbot_config) {
    cmd.push_back("--config");
    cmd.push_back(*config.tbot_config);
  }
  cmd.insert(cmd.end(), config.tbot_args.begin(), config.tbot_args.end());
  return cmd;
}

std::optional<int> parse_listening_port(const std::string& sim_output) {
  const std::string marker = "listening on ";
  const std::size_t at = sim_output.find(marker);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t end = sim_output.find_first_of(" \n", at + marker.size());
  const std::string addr = sim_output.substr(
      at + marker.size(), end == std::string::npos ? std::string::npos : end - at - marker.size());
  const std::size_t colon = addr.rfind(':');
  if (colon == std::string::npos || colon + 1 >= addr.size()) return std::nullopt;
  int port = 0;
  for (std::size_t i = colon + 1; i < addr.size(); ++i) {
    if (addr[i] < '0' || addr[i] > '9') return std::nullopt;
    port = port * 10 + (addr[i] - '0');
    if (port > 65535) return std::nullopt;
  }
  return port > 0 ? std::optional<int>(port) : std::nullopt;
}

Status render_match_folder(const std::string& folder, const Lab& lab,
                           const std::vector<GridPosition>& starts) {
  const fs::path f(folder);
  auto trace = render::load_trace((f / "trace.jsonl").string());
  if (!trace.ok()) return trace.error();
  render::MatchInfo info;
  if (const auto text = read_text(f / "result.json")) {
    if (const auto json = render::parse_json(*text); json.ok()) info = render::match_info_from_result(*json);
  }
  info.starts = starts;
  if (!write_text(f / "picture.svg", render::render_svg(lab, *trace, info)))
    return Error{folder, "cannot write picture.svg"};
  if (!write_text(f / "replay.html", render::render_html(lab, *trace, info)))
    return Error{folder, "cannot write replay.html"};
  return ok_status();
}

MatchRecord run_match(const RunnerConfig& config, const MatchJob& job, const std::atomic<bool>& stop) {
  const auto t0 = Clock::now();
  MatchRecord record;
  record.maze = job.maze.name;
  record.seed = job.seed;
  record.robots = job.robots;
  record.folder = job.folder_in_run;
  const fs::path f(job.folder);
  std::error_code ec;
  fs::create_directories(f, ec);
  MatchMeta meta{
      job.maze.name, job.maze.lab, job.maze.grid, job.seed, job.robots, MatchStatus::Failed, "", 0.0};
  const auto finish = [&](MatchStatus status, std::string message) {
    record.status = status;
    record.message = std::move(message);
    record.wall_seconds = seconds_since(t0);
    if (const auto text = read_text(f / "result.json"); text && status == MatchStatus::Ok) {
      const auto json = render::parse_json(*text);
      const Status s = json.ok() ? read_result(*json, record) : Status(json.error());
      if (!s.ok()) {
        record.status = MatchStatus::Failed;
        record.message = "result.json: " + s.error().message();
      }
    } else if (status == MatchStatus::Ok) {
      record.status = MatchStatus::Failed;
      record.message = "the simulator wrote no result.json";
    }
    if (config.render && fs::exists(f / "trace.jsonl", ec)) {
      const auto lab = protocol::load_lab(job.maze.lab);
      const auto grid = protocol::load_grid(job.maze.grid);
      if (lab.ok() && grid.ok()) {
        const Status s = render_match_folder(job.folder, *lab, grid->positions);
        record.has_picture = s.ok();
        record.has_replay = s.ok();
        if (!s.ok() && record.message.empty()) record.message = "pictures: " + s.error().message();
      }
    }
    meta.status = record.status;
    meta.message = record.message;
    meta.wall_seconds = record.wall_seconds;
    (void)write_text(f / "match.json", match_meta_json(meta));
    return record;
  };
  if (ec) return finish(MatchStatus::Failed, "cannot create " + job.folder + ": " + ec.message());

  auto sim = spawn(sim_command(config, job), (f / "sim.out").string());
  if (!sim.ok()) return finish(MatchStatus::Failed, sim.error().message());
  const auto deadline = t0 + config.match_timeout;

  // The simulator prints "listening on 127.0.0.1:PORT" once bound (port 0 = OS-chosen, so no retry).
  std::optional<int> port;
  const auto port_deadline = Clock::now() + config.port_timeout;
  while (!port) {
    port = parse_listening_port(read_text(f / "sim.out").value_or(""));
    if (port) break;
    if (sim->poll()) {
      return finish(MatchStatus::Failed, "tbots-sim exited with code " +
                                             std::to_string(sim->exit_code().value_or(-1)) + ": " +
                                             first_line(read_text(f / "sim.out").value_or("")));
    }
    if (stop.load() || Clock::now() > port_deadline) {
      sim->kill_and_reap(std::chrono::milliseconds(500));
      return finish(MatchStatus::Failed, stop.load() ? "interrupted" : "tbots-sim did not report its port");
    }
    std::this_thread::sleep_for(PollPeriod);
  }

  std::vector<Child> agents;
  for (int slot = 1; slot <= job.robots; ++slot) {
    auto agent = spawn(tbot_command(config, job, slot, *port),
                       (f / ("tbot" + std::to_string(slot) + ".log")).string());
    if (!agent.ok()) {
      for (Child& a : agents) a.kill_and_reap(std::chrono::milliseconds(500));
      sim->kill_and_reap(std::chrono::milliseconds(500));
      return finish(MatchStatus::Failed, agent.error().message());
    }
    agents.push_back(std::move(agent.value()));
  }

  const auto kill_all = [&] {
    for (Child& a : agents) a.kill_and_reap(std::chrono::milliseconds(500));
    sim->kill_and_reap(std::chrono::milliseconds(1000));
  };
  while (!sim->poll()) {
    if (stop.load()) {
      kill_all();
      return finish(MatchStatus::Failed, "interrupted");
    }
    if (Clock::now() > deadline) {
      kill_all();
      return finish(MatchStatus::Timeout,
                    "killed after " + std::to_string(config.match_timeout.count() / 1000) + " s");
    }
    std::this_thread::sleep_for(PollPeriod);
  }
  // The simulator ended (it sent the end-of-run Measures): the agents end on their own shortly after.
  const auto agent_deadline = Clock::now() + config.agent_grace;
  bool agents_done = false;
  while (!agents_done && Clock::now() < agent_deadline && !stop.load()) {
    agents_done = true;
    for (Child& a : agents) agents_done = a.poll() && agents_done;
    if (!agents_done) std::this_thread::sleep_for(PollPeriod);
  }
  int lingering = 0;
  for (Child& a : agents) {
    if (a.running()) ++lingering;
    a.kill_and_reap(std::chrono::milliseconds(200));
  }
  const int sim_code = sim->exit_code().value_or(-1);
  if (sim_code != 0) {
    return finish(MatchStatus::Failed, "tbots-sim exited with code " + std::to_string(sim_code) + ": " +
                                           last_line(read_text(f / "sim.out").value_or("")));
  }
  return finish(MatchStatus::Ok,
                lingering > 0 ? std::to_string(lingering) + " agent(s) killed after the end" : "");
}

}  // namespace tbots::compete
