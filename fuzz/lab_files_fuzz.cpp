// The Lab, Grid and Parameters loaders (tbots-sim's --lab, --grid, --param files). The first byte picks the
// loader (mod 3), the rest is the file's text.
// Properties:
// - An Error says "fuzz.xml:LINE" (LINE within the text), then ": Element@Attribute" if it names one, and
//   a reason: the format of every loader error (lab_files.hpp).
// - A loaded Lab is usable: positive finite size, finite beacons/targets/walls, target radii > 0, walls of
//   at least 3 corners. Its LabReq text (encode_lab) loads again; when every number of the lab is exact in
//   %g (6 significant digits), the reload gives the same text. (Otherwise rounding may legitimately change a
//   wall's shape: the official LabReq answer has the same 6 digits.)
// - A loaded Grid's GridReq text loads again, with the same positions as %g sees them.
// - Loaded Parameters travel in a Reply: encode_reply then decode_reply succeeds and gives the same Reply text.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_check.hpp"
#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/lab_files.hpp"
#include "tbots/protocol/viewer.hpp"

namespace {

using tbots::fuzz::require;
using namespace tbots;
using namespace tbots::protocol;

constexpr std::string_view FileName = "fuzz.xml";

void check_error_format(const Error& error, std::string_view text) {
  const std::string message = error.message();
  require(error.where.compare(0, FileName.size() + 1, std::string(FileName) + ":") == 0,
          "a loader error starts with file:", message);
  const std::string_view rest = std::string_view(error.where).substr(FileName.size() + 1);
  const std::size_t digits = rest.find_first_not_of("0123456789");
  const std::string_view line = rest.substr(0, digits);
  require(!line.empty() && line.size() < 10, "a loader error has a line number", message);
  const long n = std::strtol(std::string(line).c_str(), nullptr, 10);
  const auto lines = 1 + static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  require(n >= 1 && n <= lines, "a loader error's line is within the text", message);
  if (digits != std::string_view::npos) {
    require(rest.substr(digits, 2) == ": " && rest.size() > digits + 2, "file:line is followed by ': place'",
            message);
  }
  require(!error.what.empty(), "a loader error says why", message);
}

bool exact_in_g(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return std::strtod(buffer, nullptr) == v;
}

bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

bool all_exact_in_g(const Lab& lab) {
  bool exact = exact_in_g(lab.width) && exact_in_g(lab.height);
  for (const Beacon& b : lab.beacons) exact = exact && exact_in_g(b.position.x) && exact_in_g(b.position.y) &&
                                                exact_in_g(b.height);
  for (const Target& t : lab.targets) exact = exact && exact_in_g(t.position.x) && exact_in_g(t.position.y) &&
                                                exact_in_g(t.radius);
  for (const Wall& w : lab.walls) {
    exact = exact && exact_in_g(w.height);
    for (const Vec2& c : w.corners) exact = exact && exact_in_g(c.x) && exact_in_g(c.y);
  }
  return exact;
}

void check_lab(std::string_view text) {
  const auto lab = parse_lab(text, FileName);
  if (!lab.ok()) {
    check_error_format(lab.error(), text);
    return;
  }
  require(std::isfinite(lab->width) && lab->width > 0 && std::isfinite(lab->height) && lab->height > 0,
          "a loaded lab has a positive finite size");
  for (const Beacon& b : lab->beacons) {
    require(finite(b.position) && std::isfinite(b.height) && b.height >= 0, "a loaded beacon is finite");
  }
  for (const Target& t : lab->targets) {
    require(finite(t.position) && std::isfinite(t.radius) && t.radius > 0, "a loaded target is usable");
  }
  for (const Wall& w : lab->walls) {
    require(w.corners.size() >= 3 && std::isfinite(w.height) && w.height >= 0, "a loaded wall is usable");
    for (const Vec2& c : w.corners) require(finite(c), "a loaded wall corner is finite");
  }
  const std::string answer = encode_lab(*lab);
  const auto again = parse_lab(answer, FileName);
  if (!all_exact_in_g(*lab)) return;
  require(again.ok(), "the LabReq text of a loaded lab loads again", answer,
          again.ok() ? std::string() : again.error().message());
  require(again->name == lab->name, "the LabReq text keeps the lab name", answer, again->name);
  require(encode_lab(*again) == answer, "the LabReq text of an exact lab is stable", answer, encode_lab(*again));
}

void check_grid(std::string_view text) {
  const auto grid = parse_grid(text, FileName);
  if (!grid.ok()) {
    check_error_format(grid.error(), text);
    return;
  }
  require(!grid->positions.empty(), "a loaded grid has a position");
  const std::string answer = encode_grid(*grid);
  const auto again = parse_grid(answer, FileName);
  require(again.ok(), "the GridReq text of a loaded grid loads again", answer,
          again.ok() ? std::string() : again.error().message());
  require(again->positions.size() == grid->positions.size() && encode_grid(*again) == answer,
          "the GridReq text is stable", answer, encode_grid(*again));
}

void check_parameters(std::string_view text) {
  const auto parameters = parse_parameters(text, FileName, SimParameters{});
  if (!parameters.ok()) {
    check_error_format(parameters.error(), text);
    return;
  }
  const Status valid = parameters->validate();
  require(valid.ok(), "loaded parameters are valid", valid.ok() ? std::string() : valid.error().message());
  const std::string reply = encode_reply(Reply{ReplyStatus::Ok, *parameters});
  const auto decoded = decode_reply(reply);
  require(decoded.ok(), "loaded parameters travel in a Reply", reply,
          decoded.ok() ? std::string() : decoded.error().message());
  require(encode_reply(*decoded) == reply, "the Reply of loaded parameters is stable", reply,
          encode_reply(*decoded));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text = tbots::fuzz::as_text(data + 1, size - 1);
  switch (data[0] % 3) {
    case 0:
      check_lab(text);
      break;
    case 1:
      check_grid(text);
      break;
    default:
      check_parameters(text);
      break;
  }
  return 0;
}
