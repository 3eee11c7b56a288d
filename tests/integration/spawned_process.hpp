#pragma once
// Child processes that run alongside the test (run_child in child_process.hpp waits for the end): the output goes
// to a pipe the test reads line by line, or to a log file; every wait has a kill-after deadline that is a
// safety net for a hung child, not a measured figure.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace tbots::testing {

class SpawnedProcess {
 public:
  /// Starts argv[0] with stdout+stderr into log_path, or into a pipe read by read_line() if it is empty.
  SpawnedProcess(const std::vector<std::string>& argv, const std::string& log_path = "") {
    int fds[2] = {-1, -1};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (log_path.empty()) {
      if (pipe(fds) != 0) return;
      posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
      posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
      posix_spawn_file_actions_addclose(&actions, fds[0]);
      posix_spawn_file_actions_addclose(&actions, fds[1]);
    } else {
      posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&actions, 1, 2);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int rc = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (fds[1] >= 0) close(fds[1]);
    output_fd_ = fds[0];
    if (rc != 0) pid_ = -1;
  }
  ~SpawnedProcess() {
    if (running()) {
      kill(SIGKILL);
      (void)wait(std::chrono::seconds(10));
    }
    if (output_fd_ >= 0) close(output_fd_);
  }
  SpawnedProcess(const SpawnedProcess&) = delete;
  SpawnedProcess& operator=(const SpawnedProcess&) = delete;

  [[nodiscard]] bool started() const { return pid_ > 0; }
  [[nodiscard]] pid_t pid() const { return pid_; }
  [[nodiscard]] bool running() const { return pid_ > 0 && !status_; }
  void kill(int signal) const {
    if (running()) ::kill(pid_, signal);
  }

  /// The next line of a piped output (without the newline), or nullopt at EOF or after `deadline`.
  std::optional<std::string> read_line(std::chrono::milliseconds deadline) {
    const auto until = std::chrono::steady_clock::now() + deadline;
    for (;;) {
      const std::size_t nl = pending_.find('\n');
      if (nl != std::string::npos) {
        std::string line = pending_.substr(0, nl);
        pending_.erase(0, nl + 1);
        all_output_ += line + "\n";
        return line;
      }
      if (output_fd_ < 0 || !read_some(until)) return std::nullopt;
    }
  }

  /// Everything read from the pipe so far plus the rest until EOF (bounded by deadline).
  std::string drain_output(std::chrono::milliseconds deadline) {
    const auto until = std::chrono::steady_clock::now() + deadline;
    while (output_fd_ >= 0 && read_some(until)) {
    }
    all_output_ += pending_;
    pending_.clear();
    return all_output_;
  }

  /// Waits for the exit; after `deadline` the child is killed (and the result says so). The wait status.
  int wait(std::chrono::milliseconds deadline) {
    if (pid_ <= 0) return -1;
    if (status_) return *status_;
    const auto until = std::chrono::steady_clock::now() + deadline;
    const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
    for (;;) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        status_ = status;
        break;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      if (left.count() <= 0) {
        ::kill(pid_, SIGKILL);
        killed_by_deadline_ = true;
        waitpid(pid_, &status, 0);
        status_ = status;
        break;
      }
      if (pidfd >= 0) {
        pollfd p{pidfd, POLLIN, 0};
        poll(&p, 1, static_cast<int>(left.count()));
      } else {
        poll(nullptr, 0, 20);  // no pidfd (old kernel): check again shortly
      }
    }
    if (pidfd >= 0) close(pidfd);
    return *status_;
  }

  [[nodiscard]] bool killed_by_deadline() const { return killed_by_deadline_; }
  /// The exit code if the child exited by itself, else nullopt (killed by a signal, or still running).
  [[nodiscard]] std::optional<int> exit_code() const {
    if (!status_ || !WIFEXITED(*status_)) return std::nullopt;
    return WEXITSTATUS(*status_);
  }

 private:
  bool read_some(std::chrono::steady_clock::time_point until) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{output_fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    char buffer[4096];
    const ssize_t n = ::read(output_fd_, buffer, sizeof buffer);
    if (n <= 0) {
      close(output_fd_);
      output_fd_ = -1;
      return false;
    }
    pending_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int output_fd_ = -1;
  std::string pending_;
  std::string all_output_;
  std::optional<int> status_;
  bool killed_by_deadline_ = false;
};

/// The whole text of a file ("" if it cannot be read).
inline std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace tbots::testing
