#pragma once
// A minimal leveled one-line log for the agent's I/O shell (the brain never logs).
#include <ostream>
#include <string_view>

namespace tbots::agent_loop {

/// Severity, most severe first.
enum class LogLevel { Error, Warn, Info, Debug };

/// Writes "tbot: <level>: <text>" lines at or above `level` to `out`; silent when `out` is null.
struct LogSink {
  LogLevel level = LogLevel::Warn;
  std::ostream* out = nullptr;

  /// True if a message of `severity` would be written.
  [[nodiscard]] bool enabled(LogLevel severity) const {
    return out != nullptr && static_cast<int>(severity) <= static_cast<int>(level);
  }
  /// Writes one line if enabled.
  void write(LogLevel severity, std::string_view text) const;
};

/// "error", "warn", "info" or "debug".
std::string_view log_level_name(LogLevel level);

}  // namespace tbots::agent_loop
