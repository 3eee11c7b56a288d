#include "tbots_compete/options.hpp"

#include <algorithm>
#include <charconv>
#include <set>

namespace tbots::compete {
namespace {

std::optional<std::uint64_t> to_u64(std::string_view s) {
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc{} || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<int> to_int(std::string_view s, int lo, int hi) {
  const auto v = to_u64(s);
  if (!v || *v < static_cast<std::uint64_t>(lo) || *v > static_cast<std::uint64_t>(hi)) return std::nullopt;
  return static_cast<int>(*v);
}

constexpr std::uint64_t MaxSeeds = 100000;

}  // namespace

Result<std::vector<std::uint64_t>> parse_seeds(std::string_view spec) {
  const Error bad{"--seeds", "bad value '" + std::string(spec) + "': expected N, A-B, A..B or a list a,b,c"};
  std::vector<std::uint64_t> out;
  if (spec.find_first_of(",-.") == std::string_view::npos) {
    const auto n = to_u64(spec);
    if (!n || *n == 0 || *n > MaxSeeds) return bad;
    for (std::uint64_t s = 1; s <= *n; ++s) out.push_back(s);
    return out;
  }
  std::set<std::uint64_t> seen;
  std::size_t pos = 0;
  while (pos <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', pos), spec.size());
    const std::string_view item = spec.substr(pos, comma - pos);
    pos = comma + 1;
    std::uint64_t first = 0;
    std::uint64_t last = 0;
    const std::size_t dots = item.find("..");
    const std::size_t dash = item.find('-');
    if (dots != std::string_view::npos || dash != std::string_view::npos) {
      const std::size_t at = dots != std::string_view::npos ? dots : dash;
      const std::size_t skip = dots != std::string_view::npos ? 2 : 1;
      const auto a = to_u64(item.substr(0, at));
      const auto b = to_u64(item.substr(at + skip));
      if (!a || !b || *b < *a || *b - *a >= MaxSeeds) return bad;
      first = *a;
      last = *b;
    } else {
      const auto a = to_u64(item);
      if (!a) return bad;
      first = last = *a;
    }
    for (std::uint64_t s = first; s <= last; ++s) {
      if (seen.insert(s).second) out.push_back(s);
      if (out.size() > MaxSeeds) return bad;
    }
  }
  return out;
}

Result<CompeteOptions> parse_compete_options(const std::vector<std::string>& args) {
  CompeteOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    std::optional<std::string> inline_value;
    if (a.starts_with("--")) {
      if (const auto eq = a.find('='); eq != std::string::npos) {
        inline_value = a.substr(eq + 1);
        a.resize(eq);
      }
    }
    const auto value = [&]() -> Result<std::string> {
      if (inline_value) return *inline_value;
      if (i + 1 >= args.size()) return Error{a, "missing value"};
      return args[++i];
    };
    const auto set_path = [&](std::optional<std::string>& field) -> Status {
      auto v = value();
      if (!v.ok()) return v.error();
      if (v->empty()) return Error{a, "empty file name"};
      field = *v;
      return ok_status();
    };
    Status s = ok_status();
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--seeds") {
      auto v = value();
      if (!v.ok()) return v.error();
      auto seeds = parse_seeds(*v);
      if (!seeds.ok()) return seeds.error();
      o.seeds = std::move(seeds.value());
    } else if (a == "--robots" || a == "-j" || a == "--jobs" || a == "--timeout") {
      auto v = value();
      if (!v.ok()) return v.error();
      const auto n = a == "--timeout" ? to_int(*v, 1, 86400) : to_int(*v, 1, a == "--robots" ? 99 : 256);
      if (!n) return Error{a, "bad value '" + *v + "'"};
      if (a == "--robots") {
        o.robots = *n;
      } else if (a == "--timeout") {
        o.timeout_s = *n;
      } else {
        o.jobs = *n;
      }
    } else if (a.starts_with("-j") && a.size() > 2 && a[2] != '-') {
      const auto n = to_int(std::string_view(a).substr(2), 1, 256);
      if (!n) return Error{a, "bad value"};
      o.jobs = *n;
    } else if (a == "--param") {
      s = set_path(o.param_file);
    } else if (a == "--out") {
      s = set_path(o.out_dir);
    } else if (a == "--summarize") {
      s = set_path(o.summarize_dir);
    } else if (a == "--sim") {
      s = set_path(o.sim_exe);
    } else if (a == "--tbot") {
      s = set_path(o.tbot_exe);
    } else if (a == "--tbot-config") {
      s = set_path(o.tbot_config);
    } else if (a == "--sim-arg" || a == "--tbot-arg") {
      auto v = value();
      if (!v.ok()) return v.error();
      (a == "--sim-arg" ? o.sim_args : o.tbot_args).push_back(*v);
    } else if (a == "--no-render") {
      o.render = false;
    } else if (a == "--no-summary") {
      o.summary = false;
    } else if (a.starts_with("-") && a.size() > 1) {
      return Error{a, "unknown option"};
    } else {
      o.inputs.push_back(a);
    }
    if (!s.ok()) return s.error();
  }
  if (!o.help && !o.summarize_dir && o.inputs.empty()) return Error{"", "no lab/grid input (see --help)"};
  return o;
}

std::string compete_usage() {
  return "usage: tbots-compete [options] INPUT...      run matches (mazes x seeds) and summarize them\n"
         "       tbots-compete --summarize DIR [INPUT...] summary of existing run folders, no matches\n"
         "  INPUT              LAB GRID (two .xml files), a folder (XLab.xml + XGrid.xml, X-lab.xml +\n"
         "                     X-grd.xml, searched recursively) or a pairs file (lines \"LAB GRID [NAME]\")\n"
         "  --seeds SPEC       N (seeds 1..N, default 1), A-B, A..B or a list 1,5,9-12\n"
         "  --robots N         robots per match (default 5; at most the grid's positions)\n"
         "  --param FILE       simulator parameters file (tbots-sim --param)\n"
         "  -j N, --jobs N     matches run in parallel (default 1)\n"
         "  --out DIR          run folder (default runs/<YYYYmmdd-HHMMSS>)\n"
         "  --timeout S        wall-clock limit per match in seconds (default 300)\n"
         "  --sim PATH         tbots-sim executable (default: next to tbots-compete in the build tree, or "
         "PATH)\n"
         "  --tbot PATH        tbot executable (same search)\n"
         "  --tbot-config FILE passed to every tbot as --config\n"
         "  --sim-arg ARG      extra tbots-sim argument (repeatable)\n"
         "  --tbot-arg ARG     extra tbot argument (repeatable)\n"
         "  --no-render        no picture.svg / replay.html\n"
         "  --no-summary       no summary files (one task of a distributed run; see --summarize)\n"
         "  --help             this text\n";
}

}  // namespace tbots::compete
