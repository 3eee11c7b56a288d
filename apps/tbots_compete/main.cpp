// tbots-compete: many lock-step matches (mazes x seeds) as real processes, in parallel, with the oracle
// lower bound, pictures and a Markdown / CSV / JSON summary. --summarize DIR rebuilds the summary of
// existing run folders. Exit codes: 0 done (whatever the matches' outcomes), 1 some match could not be
// run (failed / timed out), 2 bad options or inputs, 130 interrupted.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "tbots/oracle/oracle.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots_compete/options.hpp"
#include "tbots_compete/pairing.hpp"
#include "tbots_compete/runner.hpp"
#include "tbots_compete/summary.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tbots;
using namespace tbots::compete;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) {
  g_stop.store(true);
}

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
}

bool executable(const fs::path& p) {
  return ::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p);
}

// TBOTS_SIM / TBOTS_TBOT, then next to this executable (installed) or in the build tree, then PATH.
std::string find_executable(const char* env, const std::string& name, const std::string& build_dir) {
  if (const char* e = std::getenv(env); e != nullptr && *e != '\0') return e;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = self.parent_path();
    for (const fs::path& c : {dir / name, dir / ".." / build_dir / name}) {
      if (executable(c)) return c.lexically_normal().string();
    }
  }
  const char* path = std::getenv("PATH");
  const std::string dirs = path != nullptr ? path : "";
  std::size_t pos = 0;
  while (pos <= dirs.size() && !dirs.empty()) {
    const std::size_t end = std::min(dirs.find(':', pos), dirs.size());
    const fs::path c = fs::path(dirs.substr(pos, end - pos)) / name;
    if (executable(c)) return c.string();
    pos = end + 1;
  }
  return {};
}

std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char buf[32];
  const std::size_t n = std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &local);
  return std::string(buf, n);
}

std::string duration_text(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lds", s);
  }
  return buf;
}

bool write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  out.close();
  if (!out) std::cerr << "tbots-compete: cannot write " << p.string() << "\n";
  return static_cast<bool>(out);
}

std::optional<Tick> oracle_cycles(const std::string& lab_path, const std::string& grid_path, int robots) {
  const auto lab = protocol::load_lab(lab_path);
  const auto grid = protocol::load_grid(grid_path);
  if (!lab.ok() || !grid.ok() || lab->targets.empty()) return std::nullopt;
  return oracle::team_lower_bound(*lab, *grid, robots).team_cycles;
}

bool write_summary(const fs::path& dir, const std::string& title, const std::vector<MatchRecord>& records,
                   const OracleTable& oracle) {
  const auto summaries = summarize(records, oracle);
  bool ok = write_text(dir / "summary.md", summary_markdown(title, summaries, records));
  ok = write_text(dir / "summary.csv", summary_csv(summaries)) && ok;
  ok = write_text(dir / "summary.json", summary_json(summaries, records)) && ok;
  ok = write_text(dir / "matches.csv", matches_csv(records)) && ok;
  std::cout << summary_csv(summaries);
  std::cout << "tbots-compete: summary in " << (dir / "summary.md").string() << "\n";
  return ok;
}

std::string outcome_text(const MatchRecord& r) {
  std::string s = r.maze + " seed " + std::to_string(r.seed) + ": ";
  if (!r.has_result) return s + to_string(r.status) + (r.message.empty() ? "" : " (" + r.message + ")");
  s += r.all_in ? "all in at cycle " + std::to_string(r.all_in_cycle.value_or(0))
                : std::to_string(r.robots_in) + "/" + std::to_string(r.robots) + " in";
  s += ", " + std::to_string(r.collisions) + " collisions";
  char buf[32];
  std::snprintf(buf, sizeof buf, " (%.1f s)", r.wall_seconds);
  return s + buf;
}

int summarize_only(const CompeteOptions& o) {
  std::vector<std::string> warnings;
  std::map<std::string, MazeFiles> by_name;
  if (!o.inputs.empty()) {
    auto mazes = collect_mazes(o.inputs, warnings);
    if (!mazes.ok()) {
      std::cerr << "tbots-compete: " << mazes.error().message() << "\n";
      return 2;
    }
    for (const MazeFiles& m : *mazes) by_name[m.name] = m;
  }
  const auto found = scan_run_folder(*o.summarize_dir, warnings);
  for (const std::string& w : warnings) std::cerr << "tbots-compete: warning: " << w << "\n";
  if (found.empty()) {
    std::cerr << "tbots-compete: no match folder (result.json or match.json) under " << *o.summarize_dir
              << "\n";
    return 2;
  }
  std::vector<MatchRecord> records;
  OracleTable oracle;
  for (const FoundMatch& f : found) {
    records.push_back(f.record);
    if (oracle.count(f.record.maze) != 0U) continue;
    const int robots = f.record.robots > 0 ? f.record.robots : o.robots;
    if (const auto it = by_name.find(f.record.maze); it != by_name.end()) {
      oracle[f.record.maze] = oracle_cycles(it->second.lab, it->second.grid, robots);
    } else if (f.meta) {
      oracle[f.record.maze] = oracle_cycles(f.meta->lab, f.meta->grid, robots);
    } else {
      oracle[f.record.maze] = std::nullopt;
    }
  }
  return write_summary(*o.summarize_dir, "t-bots competition: " + *o.summarize_dir, records, oracle) ? 0 : 1;
}

int run(const CompeteOptions& o) {
  RunnerConfig config;
  config.sim_exe = o.sim_exe ? *o.sim_exe : find_executable("TBOTS_SIM", "tbots-sim", "tbots_sim");
  config.tbot_exe = o.tbot_exe ? *o.tbot_exe : find_executable("TBOTS_TBOT", "tbot", "tbot");
  config.robots = o.robots;
  config.param_file = o.param_file;
  config.tbot_config = o.tbot_config;
  config.sim_args = o.sim_args;
  config.tbot_args = o.tbot_args;
  config.match_timeout = std::chrono::seconds(o.timeout_s);
  config.render = o.render;
  if (Status s = config.validate(); !s.ok()) {
    std::cerr << "tbots-compete: " << s.error().message() << " (give --sim / --tbot)\n";
    return 2;
  }
  for (const std::string& exe : {config.sim_exe, config.tbot_exe}) {
    if (!executable(exe)) {
      std::cerr << "tbots-compete: not an executable: " << exe << "\n";
      return 2;
    }
  }
  if (o.param_file && !fs::is_regular_file(*o.param_file)) {
    std::cerr << "tbots-compete: no such parameters file: " << *o.param_file << "\n";
    return 2;
  }
  // Checked here, not by every tbot of every match: a typo should not fail each match one by one.
  if (o.tbot_config && !fs::is_regular_file(*o.tbot_config)) {
    std::cerr << "tbots-compete: no such tbot config file: " << *o.tbot_config << "\n";
    return 2;
  }
  std::vector<std::string> warnings;
  auto mazes = collect_mazes(o.inputs, warnings);
  for (const std::string& w : warnings) std::cerr << "tbots-compete: warning: " << w << "\n";
  if (!mazes.ok()) {
    std::cerr << "tbots-compete: " << mazes.error().message() << "\n";
    return 2;
  }
  // Check every maze before the first match: a typo should not surface after an hour of running.
  std::map<std::string, int> robots_of;
  for (const MazeFiles& m : *mazes) {
    const auto lab = protocol::load_lab(m.lab);
    if (!lab.ok()) {
      std::cerr << "tbots-compete: " << lab.error().message() << "\n";
      return 2;
    }
    const auto grid = protocol::load_grid(m.grid);
    if (!grid.ok()) {
      std::cerr << "tbots-compete: " << grid.error().message() << "\n";
      return 2;
    }
    const int n = std::min<int>(o.robots, static_cast<int>(grid->positions.size()));
    if (n < o.robots) {
      std::cerr << "tbots-compete: warning: " << m.name << ": the grid has " << n << " positions, running "
                << n << " robots\n";
    }
    robots_of[m.name] = n;
  }

  fs::path run_dir = o.out_dir ? fs::path(*o.out_dir) : fs::path("runs") / timestamp();
  if (!o.out_dir) {
    for (int k = 2; fs::exists(run_dir); ++k)
      run_dir = fs::path("runs") / (timestamp() + "-" + std::to_string(k));
  }
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  if (ec) {
    std::cerr << "tbots-compete: cannot create " << run_dir.string() << ": " << ec.message() << "\n";
    return 2;
  }

  std::vector<MatchJob> jobs;
  for (const MazeFiles& m : *mazes) {
    for (const std::uint64_t seed : o.seeds) {
      MatchJob j;
      j.maze = m;
      j.seed = seed;
      j.robots = robots_of[m.name];
      j.folder_in_run = m.name + "/" + std::to_string(seed);
      j.folder = (run_dir / m.name / std::to_string(seed)).string();
      jobs.push_back(std::move(j));
    }
  }
  std::cerr << "tbots-compete: " << jobs.size() << " matches (" << mazes->size() << " mazes x "
            << o.seeds.size() << " seeds), -j " << o.jobs << ", run folder " << run_dir.string() << "\n";

  OracleTable oracle;
  for (const MazeFiles& m : *mazes) oracle[m.name] = oracle_cycles(m.lab, m.grid, robots_of[m.name]);

  install_signal_handlers();
  const bool tty = ::isatty(2) != 0;
  std::vector<MatchRecord> records(jobs.size());
  std::mutex mutex;
  std::condition_variable cv;
  std::size_t next = 0;
  std::size_t done = 0;
  int running = 0;
  int failures = 0;
  std::vector<std::string> lines;
  const auto t0 = Clock::now();
  const auto worker = [&] {
    for (;;) {
      std::size_t index = 0;
      {
        std::lock_guard lock(mutex);
        if (next >= jobs.size() || g_stop.load()) return;
        index = next++;
        ++running;
      }
      MatchRecord r = run_match(config, jobs[index], g_stop);
      std::lock_guard lock(mutex);
      --running;
      ++done;
      if (r.status != MatchStatus::Ok) ++failures;
      lines.push_back(outcome_text(r));
      records[index] = std::move(r);
      cv.notify_all();
    }
  };
  std::vector<std::thread> threads;
  const int n_threads = std::min<int>(o.jobs, static_cast<int>(jobs.size()));
  for (int k = 0; k < n_threads; ++k) threads.emplace_back(worker);
  {
    std::unique_lock lock(mutex);
    while (done < jobs.size() && !(g_stop.load() && running == 0)) {
      cv.wait_for(lock, std::chrono::milliseconds(250));
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      const std::string eta =
          done > 0
              ? duration_text(elapsed / static_cast<double>(done) * static_cast<double>(jobs.size() - done))
              : "?";
      const std::string progress = "[" + std::to_string(done) + "/" + std::to_string(jobs.size()) + "] " +
                                   std::to_string(running) + " running, " + std::to_string(failures) +
                                   " failed, elapsed " + duration_text(elapsed) + ", ETA " + eta;
      for (const std::string& l : lines) {
        if (tty) {
          std::cerr << "\r\033[K" << l << "\n";
        } else {
          std::cerr << "tbots-compete: " << l << " | " << progress << "\n";
        }
      }
      lines.clear();
      if (tty) std::cerr << "\r\033[K" << progress << std::flush;
    }
  }
  for (std::thread& t : threads) t.join();
  if (tty) std::cerr << "\n";
  // Matches never started (interrupted) are not in the summary.
  std::vector<MatchRecord> finished;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (i < next) finished.push_back(records[i]);
  }
  if (o.summary && !finished.empty()) {
    write_summary(run_dir, "t-bots competition: " + run_dir.string(), finished, oracle);
  }
  if (g_stop.load()) {
    std::cerr << "tbots-compete: interrupted; every child process was stopped\n";
    return 130;
  }
  return failures > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    auto options = parse_compete_options(args);
    if (!options.ok()) {
      std::cerr << "tbots-compete: " << options.error().message() << "\n" << compete_usage();
      return 2;
    }
    if (options->help) {
      std::cout << compete_usage();
      return 0;
    }
    if (options->summarize_dir) return summarize_only(*options);
    return run(*options);
  } catch (const std::exception& e) {
    std::cerr << "tbots-compete: " << e.what() << "\n";
    return 2;
  }
}
