// tbots-render TRACE --lab FILE [--grid FILE] [--result FILE] [--seed N] [--svg OUT.svg] [--html OUT.html]
// Draws one match from its tbots-sim trace: a static SVG and/or a self-contained HTML replay.
// Exit codes: 0 written, 2 bad options or unreadable / malformed input, 1 an output could not be written.
#include <charconv>
#include <exception>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tbots/protocol/lab_files.hpp"
#include "tbots/render/json.hpp"
#include "tbots/render/picture.hpp"
#include "tbots/render/trace.hpp"

namespace {

const char* const Usage =
    "usage: tbots-render TRACE --lab FILE [--grid FILE] [--result FILE] [--seed N] [--svg OUT.svg] [--html "
    "OUT.html]\n"
    "  TRACE          the JSON-lines trace of tbots-sim --trace\n"
    "  --lab FILE     the match's lab file (walls, beacon, target)\n"
    "  --grid FILE    start poses from the grid (default: each robot's first pose in the trace)\n"
    "  --result FILE  tbots-sim --result JSON: seed and all-in cycle for the title\n"
    "  --seed N       seed for the title (when there is no result file)\n"
    "  --svg FILE     write the picture (default TRACE with .svg when neither --svg nor --html is given)\n"
    "  --html FILE    write the HTML replay\n"
    "  --scale PX     pixels per lab unit (default 32)\n";

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    std::cerr << "tbots-render: cannot write " << path << "\n";
    return false;
  }
  return true;
}

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int run(const std::vector<std::string_view>& args) {
  using namespace tbots;
  std::optional<std::string> trace_path;
  std::optional<std::string> lab_path;
  std::optional<std::string> grid_path;
  std::optional<std::string> result_path;
  std::optional<std::string> svg_path;
  std::optional<std::string> html_path;
  std::optional<std::uint64_t> seed;
  render::PictureOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << Usage;
      return 0;
    }
    const bool takes_value = a == "--lab" || a == "--grid" || a == "--result" || a == "--svg" ||
                             a == "--html" || a == "--seed" || a == "--scale";
    if (takes_value && i + 1 >= args.size()) {
      std::cerr << "tbots-render: " << a << ": missing value\n" << Usage;
      return 2;
    }
    if (a == "--lab") {
      lab_path = std::string(args[++i]);
    } else if (a == "--grid") {
      grid_path = std::string(args[++i]);
    } else if (a == "--result") {
      result_path = std::string(args[++i]);
    } else if (a == "--svg") {
      svg_path = std::string(args[++i]);
    } else if (a == "--html") {
      html_path = std::string(args[++i]);
    } else if (a == "--seed" || a == "--scale") {
      const std::string_view v = args[++i];
      double number = 0.0;
      const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), number);
      if (ec != std::errc{} || ptr != v.data() + v.size() || number < 0) {
        std::cerr << "tbots-render: " << a << ": bad value '" << v << "'\n";
        return 2;
      }
      if (a == "--seed") {
        seed = static_cast<std::uint64_t>(number);
      } else {
        options.scale_px = number;
      }
    } else if (!a.starts_with("-") && !trace_path) {
      trace_path = std::string(a);
    } else {
      std::cerr << "tbots-render: " << a << ": unexpected argument\n" << Usage;
      return 2;
    }
  }
  if (!trace_path || !lab_path) {
    std::cerr << "tbots-render: a TRACE and --lab FILE are required\n" << Usage;
    return 2;
  }
  if (Status s = options.validate(); !s.ok()) {
    std::cerr << "tbots-render: " << s.error().message() << "\n";
    return 2;
  }
  if (!svg_path && !html_path) {
    std::string base = *trace_path;
    if (const auto dot = base.rfind('.');
        dot != std::string::npos && base.find('/', dot) == std::string::npos) {
      base.resize(dot);
    }
    svg_path = base + ".svg";
  }
  const auto lab = protocol::load_lab(*lab_path);
  if (!lab.ok()) {
    std::cerr << "tbots-render: " << lab.error().message() << "\n";
    return 2;
  }
  const auto trace = render::load_trace(*trace_path);
  if (!trace.ok()) {
    std::cerr << "tbots-render: " << trace.error().message() << "\n";
    return 2;
  }
  render::MatchInfo info;
  if (result_path) {
    const auto text = read_file(*result_path);
    if (!text) {
      std::cerr << "tbots-render: " << *result_path << ": cannot open\n";
      return 2;
    }
    const auto json = render::parse_json(*text);
    if (!json.ok()) {
      std::cerr << "tbots-render: " << *result_path << ": " << json.error().message() << "\n";
      return 2;
    }
    info = render::match_info_from_result(*json);
  }
  if (seed) info.seed = seed;
  if (grid_path) {
    const auto grid = protocol::load_grid(*grid_path);
    if (!grid.ok()) {
      std::cerr << "tbots-render: " << grid.error().message() << "\n";
      return 2;
    }
    info.starts = grid->positions;
  }
  bool ok = true;
  if (svg_path) ok = write_file(*svg_path, render::render_svg(*lab, *trace, info, options)) && ok;
  if (html_path) ok = write_file(*html_path, render::render_html(*lab, *trace, info, options)) && ok;
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string_view>(argv + 1, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "tbots-render: " << e.what() << "\n";
    return 2;
  }
}
