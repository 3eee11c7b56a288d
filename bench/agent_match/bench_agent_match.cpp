// The simulator's speed bar (issue 3): whole lock-step matches with the real executables, tbots-sim
// (--sync, --autostart 5, the default maze) and five tbot processes over loopback UDP, each repetition a new
// seed. The time runs from spawning the simulator to its exit, so it includes starting all six processes
// (posix_spawn, as tbots-compete does: a shell's fork costs tens of milliseconds more on this machine).
//
// usage: bench_agent_match [--config FILE] [--first-seed S] [--sim PATH] [--tbot PATH] [--sched normal|batch]
//                          [--lab FILE --grid FILE] [--spin-us N] [Google Benchmark flags]
//   --config FILE  tbot configuration (default config/tbot.conf); --first-seed S: seeds S, S+1, ... (default 1)
//   --sched        the agents' tbot --sched (default batch, as run-team and tbots-compete run them)
//   --sim, --tbot  other executables (default: this build's), e.g. to compare two versions
//   --lab, --grid  another maze (default: the simulator's, config/labs), e.g. one where teams take 1800 cycles
//   --spin-us N    passed to the simulator and the agents (default: not passed, their default), 0 to compare
//   e.g. --benchmark_repetitions=9: nine matches, with their median.
// Exit status 1 if a match did not end normally (its folder, with the agents' log, is kept and named).
// Counters: cycles (the match's final cycle: a team that finishes early ends it sooner), startup_ms (until
// the five agents are started), per_1800_ms (the startup plus the cycles' time scaled to 1800 cycles).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

std::string config_file = std::string(TBOTS_CONFIG_DIR) + "/tbot.conf";
std::string sim_exe = TBOTS_SIM_EXE;
std::string tbot_exe = TBOTS_TBOT_EXE;
std::string agent_sched = "batch";
std::vector<std::string> maze_args;  // --lab FILE --grid FILE for the simulator, if given
std::vector<std::string> spin_args;  // --spin-us N for the simulator and the agents, if given
int next_seed = 1;
bool any_failed = false;  // a match that did not end normally: the program's exit status says so

/// A child process; killed and reaped if still running when this goes away.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const posix_spawn_file_actions_t* files) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (const int e = posix_spawn(&pid_, args[0], files, nullptr, args.data(), environ); e != 0) {
      throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(e));
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      (void)wait();
    }
  }
  /// Waits for the exit; the exit status (-1 if killed by a signal).
  int wait() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
};

/// The port in the simulator's "listening on ADDRESS:PORT" line, read from its output pipe (at most 10 s).
int read_port(int fd, std::string& seen) {
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  std::array<char, 512> buf{};
  while (Clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n <= 0) break;
    seen.append(buf.data(), static_cast<std::size_t>(n));
    const std::size_t at = seen.find("listening on ");
    if (at == std::string::npos) continue;
    const std::size_t colon = seen.find(':', at);
    const std::size_t end = seen.find_first_not_of("0123456789", colon + 1);
    if (colon != std::string::npos && end != std::string::npos) return std::stoi(seen.substr(colon + 1, end - colon - 1));
  }
  throw std::runtime_error("the simulator reported no port: " + seen);
}

std::optional<long> json_integer(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nullopt;
  return std::stol(text.substr(at + key.size() + 3));
}

void BM_AgentMatch(benchmark::State& state) {
  const std::filesystem::path work = std::filesystem::temp_directory_path() / ("bench_agent_match." + std::to_string(::getpid()));
  std::filesystem::create_directories(work);
  const std::string result_path = (work / "result.json").string();
  for (auto _ : state) {
    const int seed = next_seed++;
    std::filesystem::remove(result_path);
    std::array<int, 2> out{};
    if (::pipe(out.data()) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t sim_files;
    posix_spawn_file_actions_init(&sim_files);
    posix_spawn_file_actions_adddup2(&sim_files, out[1], 1);
    posix_spawn_file_actions_adddup2(&sim_files, out[1], 2);
    posix_spawn_file_actions_addclose(&sim_files, out[0]);
    posix_spawn_file_actions_t agent_files;
    posix_spawn_file_actions_init(&agent_files);
    posix_spawn_file_actions_addopen(&agent_files, 1, (work / "agents.log").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&agent_files, 1, 2);

    const auto t0 = Clock::now();
    // --idle-timeout: agents that die (a config they reject) end the match instead of a wait forever.
    std::vector<std::string> sim_args{sim_exe, "--port", "0", "--bind", "127.0.0.1", "--sync", "1000",
                                      "--autostart", "5", "--seed", std::to_string(seed), "--result",
                                      result_path, "--idle-timeout", "5000"};
    sim_args.insert(sim_args.end(), maze_args.begin(), maze_args.end());
    sim_args.insert(sim_args.end(), spin_args.begin(), spin_args.end());
    Child sim(sim_args, &sim_files);
    ::close(out[1]);
    std::string sim_output;
    const int port = read_port(out[0], sim_output);
    std::vector<std::unique_ptr<Child>> agents;
    for (int pos = 1; pos <= 5; ++pos) {
      std::vector<std::string> agent_args{tbot_exe,    "--port",       std::to_string(port),
                                          "--pos",     std::to_string(pos), "--config",
                                          config_file, "--end-cycles", "1",
                                          "--sched",   agent_sched};
      agent_args.insert(agent_args.end(), spin_args.begin(), spin_args.end());
      agents.push_back(std::make_unique<Child>(agent_args, &agent_files));
    }
    const auto started = Clock::now();
    // The simulator's output is drained so that it never blocks on a full pipe.
    std::array<char, 512> buf{};
    while (::read(out[0], buf.data(), buf.size()) > 0) {
    }
    const int sim_status = sim.wait();
    const auto end = Clock::now();
    for (auto& a : agents) (void)a->wait();
    ::close(out[0]);
    posix_spawn_file_actions_destroy(&sim_files);
    posix_spawn_file_actions_destroy(&agent_files);

    std::ifstream in(result_path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string result = text.str();
    const auto cycles = json_integer(result, "final_cycle");
    const bool normal = result.find("\"end_reason\":\"sim_time\"") != std::string::npos ||
                        result.find("\"end_reason\":\"all_finished\"") != std::string::npos;
    if (sim_status != 0 || !cycles || *cycles <= 0 || !normal) {
      any_failed = true;  // the folder stays, with the agents' log
      state.SkipWithError(("seed " + std::to_string(seed) + ": the match did not end normally (see " +
                           (work / "agents.log").string() + "): " + result.substr(0, 200))
                              .c_str());
      return;
    }
    const double seconds = std::chrono::duration<double>(end - t0).count();
    const double startup = std::chrono::duration<double>(started - t0).count();
    state.SetIterationTime(seconds);
    state.counters["seed"] = seed;
    state.counters["cycles"] = static_cast<double>(*cycles);
    state.counters["startup_ms"] = 1e3 * startup;
    state.counters["per_1800_ms"] = 1e3 * (startup + (seconds - startup) * 1800.0 / static_cast<double>(*cycles));
  }
  std::filesystem::remove_all(work);
}
BENCHMARK(BM_AgentMatch)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  // Our flags first; the rest go to Google Benchmark.
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) {
      config_file = std::filesystem::absolute(argv[++i]).string();
    } else if (a == "--sim" && i + 1 < argc) {
      sim_exe = std::filesystem::absolute(argv[++i]).string();
    } else if (a == "--sched" && i + 1 < argc) {
      agent_sched = argv[++i];
    } else if (a == "--tbot" && i + 1 < argc) {
      tbot_exe = std::filesystem::absolute(argv[++i]).string();
    } else if ((a == "--lab" || a == "--grid") && i + 1 < argc) {
      maze_args.push_back(a);
      maze_args.push_back(std::filesystem::absolute(argv[++i]).string());
    } else if (a == "--spin-us" && i + 1 < argc) {
      spin_args = {a, argv[++i]};
    } else if (a == "--first-seed" && i + 1 < argc) {
      next_seed = std::stoi(argv[++i]);
    } else {
      rest.push_back(argv[i]);
    }
  }
  for (const std::string& exe : {sim_exe, tbot_exe, config_file}) {
    if (::access(exe.c_str(), R_OK) != 0) {
      std::fprintf(stderr, "bench_agent_match: cannot read %s\n", exe.c_str());
      return 2;
    }
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return any_failed ? 1 : 0;
}
