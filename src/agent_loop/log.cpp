#include "tbots/agent_loop/log.hpp"

namespace tbots::agent_loop {

std::string_view log_level_name(LogLevel level) {
  switch (level) {
    case LogLevel::Error:
      return "error";
    case LogLevel::Warn:
      return "warn";
    case LogLevel::Info:
      return "info";
    case LogLevel::Debug:
      return "debug";
  }
  return "?";
}

void LogSink::write(LogLevel severity, std::string_view text) const {
  if (!enabled(severity)) return;
  *out << "tbot: " << log_level_name(severity) << ": " << text << '\n';
}

}  // namespace tbots::agent_loop
