#include "tbots/sim_server/server_options.hpp"

#include <array>
#include <charconv>
#include <functional>
#include <limits>
#include <string_view>

#include "tbots/core/command_line.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace tbots::sim_server {
namespace {

std::optional<std::uint64_t> parse_u64(std::string_view text) {
  std::uint64_t value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc{} || ptr != last) return std::nullopt;
  return value;
}

Error bad_value(std::string_view option, std::string_view value, std::string_view why) {
  return Error{std::string(option), "bad value '" + std::string(value) + "': " + std::string(why)};
}

bool is_ipv4_literal(std::string_view text) {
  int parts = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t dot = text.find('.', pos);
    const std::string_view part = text.substr(pos, dot == std::string_view::npos ? std::string_view::npos : dot - pos);
    if (part.empty() || part.size() > 3 || !parse_int(part, 0, 255)) return false;
    ++parts;
    if (dot == std::string_view::npos) break;
    pos = dot + 1;
  }
  return parts == 4;
}

using Setter = std::function<Status(ServerOptions&, std::string_view option, std::string_view value)>;

struct OptionSpec {
  std::string_view name;  ///< without dashes
  bool official;          ///< the single-dash spelling -name is accepted too
  bool takes_value;
  Setter set;
};

Setter milliseconds_setter(std::chrono::milliseconds SimServerConfig::*field, long long min) {
  return [field, min](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
    const auto ms = parse_int(value, min, std::numeric_limits<int>::max());
    if (!ms) return bad_value(option, value, "expected milliseconds >= " + std::to_string(min));
    o.server.*field = std::chrono::milliseconds(*ms);
    return ok_status();
  };
}

Setter count_setter(int SimServerConfig::*field) {
  return [field](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
    const auto n = parse_int(value, 0, 1000000);
    if (!n) return bad_value(option, value, "expected an integer 0..1000000");
    o.server.*field = static_cast<int>(*n);
    return ok_status();
  };
}

Setter path_setter(std::optional<std::string> ServerOptions::*field) {
  return [field](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
    if (value.empty()) return bad_value(option, value, "empty file name");
    o.*field = std::string(value);
    return ok_status();
  };
}

Setter output_setter(std::string SimServerConfig::*field) {
  return [field](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
    if (value.empty()) return bad_value(option, value, "empty file name");
    o.server.*field = std::string(value);
    return ok_status();
  };
}

Setter probability_setter(double NetworkFaults::*field) {
  return [field](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
    const auto p = parse_double(value, 0.0, 1.0);
    if (!p) return bad_value(option, value, "expected a probability in [0, 1]");
    o.fault_overrides.emplace_back([field, q = *p](NetworkFaults& f) { f.*field = q; });
    return ok_status();
  };
}

const std::vector<OptionSpec>& option_specs() {
  static const std::vector<OptionSpec> specs{
      {"seed", false, true,
       [](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto seed = parse_u64(value);
         if (!seed) return bad_value(option, value, "expected an unsigned integer");
         o.seed = *seed;
         o.server.seed = *seed;
         return ok_status();
       }},
      {"lab", true, true, path_setter(&ServerOptions::lab_file)},
      {"grid", true, true, path_setter(&ServerOptions::grid_file)},
      {"param", true, true, path_setter(&ServerOptions::param_file)},
      {"port", true, true,
       [](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto port = parse_int(value, 0, 65535);
         if (!port) return bad_value(option, value, "expected a port 0..65535 (0 = OS-chosen)");
         o.server.port = static_cast<std::uint16_t>(*port);
         return ok_status();
       }},
      {"bind", false, true,
       [](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
         if (!is_ipv4_literal(value)) return bad_value(option, value, "expected an IPv4 address like 127.0.0.1");
         o.server.bind_address = std::string(value);
         return ok_status();
       }},
      {"realtime", false, false,
       [](ServerOptions& o, std::string_view, std::string_view) -> Status {
         o.server.pacing = Pacing::Realtime;
         return ok_status();
       }},
      {"sync-patience", false, true, count_setter(&SimServerConfig::sync_patience)},
      {"autostart", false, true, count_setter(&SimServerConfig::autostart)},
      {"log", true, true, output_setter(&SimServerConfig::log_path)},
      {"trace", false, true, output_setter(&SimServerConfig::trace_path)},
      {"result", false, true, output_setter(&SimServerConfig::result_path)},
      {"linger", false, true, count_setter(&SimServerConfig::linger)},
      {"idle-timeout", false, true, milliseconds_setter(&SimServerConfig::idle_timeout, 0)},
      {"spin-us", false, true,
       [](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto us = parse_int(value, 0, 100'000);
         if (!us) return bad_value(option, value, "expected microseconds 0..100000");
         o.server.answer_spin = std::chrono::microseconds(*us);
         return ok_status();
       }},
      {"max-wall-time", false, true, milliseconds_setter(&SimServerConfig::max_wall_time, 0)},
      {"gps-offset", false, true,
       [](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto mode =
             parse_choice<GpsOffsetMode>(value, {{"official", GpsOffsetMode::Official}, {"seed", GpsOffsetMode::Seed}});
         if (!mode) return bad_value(option, value, "expected official or seed");
         o.gps_offset = *mode;
         return ok_status();
       }},
      {"rules", false, true,
       [](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto rules =
             parse_choice<Rules>(value, {{"cooperative", Rules::Cooperative}, {"competitive", Rules::Competitive}});
         if (!rules) return bad_value(option, value, "expected cooperative or competitive");
         o.rules = *rules;
         return ok_status();
       }},
      {"measures-loss", false, true, probability_setter(&NetworkFaults::measures_loss)},
      {"measures-duplicate", false, true, probability_setter(&NetworkFaults::measures_duplicate)},
      {"actions-loss", false, true, probability_setter(&NetworkFaults::actions_loss)},
      {"actions-duplicate", false, true, probability_setter(&NetworkFaults::actions_duplicate)},
      {"actions-delay", false, true,
       [](ServerOptions& o, std::string_view option, std::string_view value) -> Status {
         const auto n = parse_int(value, 0, NetworkFaults::MaxActionsDelay);
         if (!n) {
           return bad_value(option, value,
                            "expected cycles 0.." + std::to_string(NetworkFaults::MaxActionsDelay));
         }
         o.fault_overrides.emplace_back([cycles = static_cast<int>(*n)](NetworkFaults& f) { f.actions_delay = cycles; });
         return ok_status();
       }},
      // Official switches with no effect here: V22 forces GPS on; actions are never shown (no GUI).
      {"gps", true, false, [](ServerOptions&, std::string_view, std::string_view) { return ok_status(); }},
      {"showactions", true, false, [](ServerOptions&, std::string_view, std::string_view) { return ok_status(); }},
  };
  return specs;
}

bool is_decimal(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

}  // namespace

Result<ServerOptions> parse_server_options(const std::vector<std::string>& args) {
  ServerOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (arg == "--help" || arg == "-h" || arg == "-help") {
      o.help = true;
      continue;
    }
    const auto split = split_option(arg);
    if (!split) return split.error();
    const std::string_view name = split->name;
    const bool double_dash = split->double_dash;
    const std::optional<std::string_view> inline_value = split->inline_value;
    // --sync [TIMEOUT_MS]: the value is optional, taken only if the next argument is a number.
    if (name == "sync" && double_dash) {
      o.server.pacing = Pacing::Sync;
      std::optional<std::string_view> value = inline_value;
      if (!value && i + 1 < args.size() && is_decimal(args[i + 1])) value = args[++i];
      if (value) {
        const auto ms = parse_int(*value, 1, std::numeric_limits<int>::max());
        if (!ms) return bad_value(arg, *value, "expected a timeout in milliseconds >= 1");
        o.server.sync_timeout = std::chrono::milliseconds(*ms);
      }
      continue;
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& s : option_specs()) {
      if (s.name == name && (double_dash || s.official)) spec = &s;
    }
    if (spec == nullptr) return Error{std::string(arg), "unknown option"};
    std::string_view value;
    if (spec->takes_value) {
      if (inline_value) {
        value = *inline_value;
      } else if (i + 1 < args.size()) {
        value = args[++i];
      } else {
        return Error{std::string(arg), "missing value"};
      }
    } else if (inline_value) {
      return Error{std::string(arg), "takes no value"};
    }
    if (Status s = spec->set(o, arg.substr(0, arg.find('=')), value); !s.ok()) return s.error();
  }
  if (Status s = o.server.validate(); !s.ok()) return s.error();
  return o;
}

std::string usage_text() {
  return "usage: tbots-sim [options]\n"
         "  --seed N               run seed (default 1)\n"
         "  --lab FILE, -lab       lab file (default: config/labs/tbots-default-lab.xml)\n"
         "  --grid FILE, -grid     grid file (default: config/labs/tbots-default-grid.xml)\n"
         "  --param FILE, -param   parameters file, read first (its Lab=/Grid= load those files)\n"
         "  --port N, -port        registration port (default 6000, 0 = OS-chosen)\n"
         "  --bind ADDR            IPv4 address to bind (default 0.0.0.0)\n"
         "  --realtime             one cycle every CycleTime ms (default, the official pacing)\n"
         "  --sync [TIMEOUT_MS]    lock-step: a cycle as soon as every robot answered (timeout default 1000)\n"
         "  --sync-patience N      lock-step: stop waiting for a robot silent for N timeouts (default 3, 0 = never)\n"
         "  --spin-us N            lock-step: look for the answers without sleeping for up to N us\n"
         "                         first, while they come that fast (default 1000, 0 = never)\n"
         "  --autostart N          start once N robots are registered (default: wait for a viewer <Start/>)\n"
         "  --log FILE, -log       official log file\n"
         "  --trace FILE           JSON lines, one per cycle (true poses, events)\n"
         "  --result FILE          JSON result of the match\n"
         "  --linger N             cycles of end-of-run Measures after the end (default 20)\n"
         "  --idle-timeout MS      end when no datagram arrived for MS ms (default 0 = never)\n"
         "  --max-wall-time MS     end after MS ms in any case (default 0 = never)\n"
         "  --gps-offset MODE      seed (drawn from the seed, default) or official (840.19, 394.38)\n"
         "  --rules RULES          cooperative (default) or competitive\n"
         "  --measures-loss P      network fault: each Measures datagram is lost with probability P (default 0)\n"
         "  --measures-duplicate P network fault: each Measures datagram is sent twice with probability P\n"
         "  --actions-loss P       network fault: each received Actions datagram is discarded with probability P\n"
         "  --actions-duplicate P  network fault: each received Actions datagram is applied twice with probability P\n"
         "  --actions-delay N      network fault: every received Actions datagram is applied N cycles late (0..100)\n"
         "  --help                 this text\n";
}

Result<WorldSetup> load_world_setup(const ServerOptions& options, const std::string& config_dir) {
  WorldSetup setup;
  SimParameters params;  // the V22 built-in defaults
  if (options.param_file) {
    auto loaded = protocol::load_parameters(*options.param_file, params);
    if (!loaded.ok()) return loaded.error();
    params = std::move(loaded.value());
  }
  if (options.rules) params.rules = *options.rules;
  for (const auto& apply : options.fault_overrides) apply(params.network_faults);

  // A lab or grid named by the user is shown in the Reply (Lab=/Grid=); the built-in default maze is not,
  // like the official built-in lab.
  std::optional<std::string> lab_path = options.lab_file ? options.lab_file : params.lab;
  std::optional<std::string> grid_path = options.grid_file ? options.grid_file : params.grid;
  params.lab = lab_path;
  params.grid = grid_path;
  const std::string lab_file = lab_path ? *lab_path : config_dir + "/labs/tbots-default-lab.xml";
  const std::string grid_file = grid_path ? *grid_path : config_dir + "/labs/tbots-default-grid.xml";

  auto lab = protocol::load_lab(lab_file);
  if (!lab.ok()) return lab.error();
  auto grid = protocol::load_grid(grid_file);
  if (!grid.ok()) return grid.error();
  params.n_beacons = static_cast<int>(lab->beacons.size());
  if (Status s = params.validate(); !s.ok()) return s.error();

  setup.lab = std::move(lab.value());
  setup.grid = std::move(grid.value());
  setup.parameters = std::move(params);
  if (options.gps_offset == GpsOffsetMode::Official) setup.world_options.gps_offset = sim::OfficialGpsOffset;
  return setup;
}

}  // namespace tbots::sim_server
