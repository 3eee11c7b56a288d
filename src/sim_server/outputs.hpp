#pragma once
// The server's output files: the official log (PROTOCOL.md 8.4) and the JSON-lines trace (docs/simulator.md).
// Private to the module; the text builders are free functions so they can be tested without files.
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tbots/core/lab.hpp"
#include "tbots/core/tick.hpp"
#include "tbots/sim/world.hpp"

namespace tbots::sim_server::detail {

/// printf("%g", v) in the C locale.
std::string format_g(double v);

/// What the Actions datagrams of one robot set during one cycle (last value wins), for the log's <Action>.
struct ActionRecord {
  std::optional<double> left;  ///< as applied (clamped to +-0.15, like the official motor's input power)
  std::optional<double> right;
  std::optional<bool> end_led;
  std::optional<bool> returning_led;
  std::optional<bool> visiting_led;
  /// The official log writes <Action> only if a motor, EndLed or ReturningLed was received.
  [[nodiscard]] bool any() const { return left || right || end_led || returning_led; }
};

/// One robot of a LogInfo record.
struct LogRobot {
  sim::RobotStatus status;
  std::optional<ActionRecord> action;  ///< nullopt: no <Action> element
  const sim::SensorFrame* frame = nullptr;  ///< the robot's last Measures; nullptr = none (Removed)
  sim::Leds leds;                          ///< the LEDs after this cycle's actions
};

/// The log header: <Log Date="..." >, the Reply's Parameters element, the Lab and the Grid.
std::string log_header(std::string_view date, std::string_view reply_text, std::string_view lab_xml,
                       std::string_view grid_xml);
/// One <LogInfo Time="t"> ... </LogInfo> record.
std::string log_record(Tick time, const std::vector<LogRobot>& robots, sim::Buttons buttons);
/// The current local time in the official format ("Sun Dec 13 20:04:35 2026").
std::string log_date_now();

/// A line-oriented output file; throws std::runtime_error if it cannot be opened.
class OutputFile {
 public:
  OutputFile() = default;
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;

  [[nodiscard]] bool is_open() const { return file_ != nullptr; }
  /// Appends text; write errors are remembered (failed()) and never thrown.
  void write(std::string_view text);
  /// Flushes and closes; false if anything failed.
  bool close();
  [[nodiscard]] bool failed() const { return failed_; }

 private:
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

/// A server-side event of one cycle (registrations, bad input), written into the trace next to the world's.
struct ServerEvent {
  std::string kind;  ///< "Registered", "Refused", "ViewerRegistered", "BadRegistration", "MalformedAction",
                     ///< "ForeignDatagram", "SayDropped", "ViewerCommand", "BadViewerCommand", "Autostart"
  int slot = 0;      ///< robot slot, 0 if none
  std::string text;  ///< name, error message or command
};

/// One robot of a trace line.
struct TraceRobot {
  sim::RobotStatus status;
  std::optional<std::string> said;  ///< the Say the world accepted this cycle
  int ground = -1;                  ///< true ground (highest containing target index), not the sensor
};

/// One trace line (JSON object + newline).
std::string trace_line(std::uint64_t cycle, Tick time, sim::SimState sim_state,
                       const std::vector<TraceRobot>& robots, const std::vector<sim::Event>& events,
                       const std::vector<ServerEvent>& server_events);

}  // namespace tbots::sim_server::detail
