#include "tbots/agent_loop/tbot_options.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <functional>
#include <limits>

#include "tbots/core/command_line.hpp"

namespace tbots::agent_loop {

namespace {

Error bad_value(std::string_view option, std::string_view value, std::string_view why) {
  return Error{std::string(option), "bad value '" + std::string(value) + "': " + std::string(why)};
}

Status set_port(TbotOptions& options, std::string_view option, std::string_view value) {
  const auto port = parse_int(value, 1, 65535);
  if (!port) return bad_value(option, value, "expected a port 1..65535");
  options.port = static_cast<std::uint16_t>(*port);
  return ok_status();
}

Status set_host(TbotOptions& options, std::string_view option, std::string_view value) {
  // libRobSock accepts host:port (PROTOCOL.md 1.1); a name never holds a ':' here (IPv4 only).
  const auto colon = value.rfind(':');
  const std::string_view host = colon == std::string_view::npos ? value : value.substr(0, colon);
  if (host.empty()) return bad_value(option, value, "empty host");
  if (colon != std::string_view::npos) {
    if (auto port = set_port(options, option, value.substr(colon + 1)); !port) return port;
  }
  options.host = std::string(host);
  return ok_status();
}

Status set_log_level(TbotOptions& options, std::string_view option, std::string_view value) {
  for (const LogLevel level : {LogLevel::Error, LogLevel::Warn, LogLevel::Info, LogLevel::Debug}) {
    if (value == log_level_name(level)) {
      options.log_level = level;
      return ok_status();
    }
  }
  return bad_value(option, value, "expected error, warn, info or debug");
}

using Setter = std::function<Status(TbotOptions&, std::string_view option, std::string_view value)>;

struct OptionSpec {
  std::string_view name;  ///< without dashes
  bool single_dash;       ///< the official spelling -name is accepted too
  Setter set;
};

const std::array<OptionSpec, 10>& option_specs() {
  static const std::array<OptionSpec, 10> specs{{
      {"host", true, set_host},
      {"port", true, set_port},
      {"pos", true,
       [](TbotOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto pos = parse_int(value, 0, 1000);
         if (!pos) return bad_value(option, value, "expected a grid position 0..1000");
         o.pos = static_cast<int>(*pos);
         return ok_status();
       }},
      {"robname", true,
       [](TbotOptions& o, std::string_view option, std::string_view value) -> Status {
         if (value.empty()) return bad_value(option, value, "empty name");
         o.robname = std::string(value);
         return ok_status();
       }},
      {"config", false,
       [](TbotOptions& o, std::string_view option, std::string_view value) -> Status {
         if (value.empty()) return bad_value(option, value, "empty path");
         o.config_path = std::string(value);
         return ok_status();
       }},
      {"log-level", false, set_log_level},
      {"timeout", false,
       [](TbotOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto ms = parse_int(value, 1, 3'600'000);
         if (!ms) return bad_value(option, value, "expected milliseconds 1..3600000");
         o.timeout = std::chrono::milliseconds(*ms);
         return ok_status();
       }},
      {"end-cycles", false,
       [](TbotOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto n = parse_int(value, 1, 1'000'000);
         if (!n) return bad_value(option, value, "expected a cycle count 1..1000000");
         o.end_cycles = static_cast<int>(*n);
         return ok_status();
       }},
      {"sched", false,
       [](TbotOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto scheduling =
             parse_choice<Scheduling>(value, {{"normal", Scheduling::Normal}, {"batch", Scheduling::Batch}});
         if (!scheduling) return bad_value(option, value, "expected normal or batch");
         o.scheduling = *scheduling;
         return ok_status();
       }},
      {"spin-us", false,
       [](TbotOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto us = parse_int(value, 0, 100'000);
         if (!us) return bad_value(option, value, "expected microseconds 0..100000");
         o.spin = std::chrono::microseconds(*us);
         return ok_status();
       }},
  }};
  return specs;
}

}  // namespace

Result<TbotOptions> parse_tbot_options(std::span<const std::string_view> args) {
  TbotOptions options;
  bool robname_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (arg == "--help" || arg == "-h" || arg == "-help") {
      options.help = true;
      continue;
    }
    const auto split = split_option(arg);
    if (!split) return split.error();
    const std::string_view name = split->name;
    const bool double_dash = split->double_dash;
    const std::optional<std::string_view> inline_value = split->inline_value;
    const auto& specs = option_specs();
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const OptionSpec& s) {
      return s.name == name && (double_dash || s.single_dash);
    });
    if (spec == specs.end()) return Error{std::string(arg), "unknown option"};
    std::string_view value;
    if (inline_value) {
      value = *inline_value;
    } else {
      if (i + 1 >= args.size()) return Error{std::string(arg), "missing value"};
      value = args[++i];
    }
    const std::string option_text = (double_dash ? "--" : "-") + std::string(name);
    if (auto set = spec->set(options, option_text, value); !set) return set.error();
    if (name == "robname") robname_given = true;
  }
  if (!robname_given) options.robname = "tbot" + std::to_string(options.pos);
  return options;
}

std::string tbot_usage() {
  return "usage: tbot [--host H[:P]] [--port P] [--pos N] [--robname NAME] [--config FILE]\n"
         "            [--log-level error|warn|info|debug] [--timeout MS] [--end-cycles N]\n"
         "            [--sched normal|batch] [--spin-us N] [--help]\n"
         "       (the official -host, -port, -pos, -robname spellings are accepted too)\n";
}

std::chrono::milliseconds registration_retry(std::chrono::milliseconds timeout) {
  using std::chrono::milliseconds;
  return std::min(timeout, std::clamp(timeout / 3, milliseconds(100), milliseconds(1000)));
}

}  // namespace tbots::agent_loop
