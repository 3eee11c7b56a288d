#include "tbots/render/trace.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

#include "tbots/render/json.hpp"

namespace tbots::render {
namespace {

constexpr double RobotRadius = 0.5;  // the whole body is inside when |c - t| <= R - 0.5

constexpr std::array<std::pair<team::TeamMode, const char*>, team::TeamModeCount> ModeNames{{
    {team::TeamMode::Quest, "Quest"},
    {team::TeamMode::BeaconFound, "BeaconFound"},
    {team::TeamMode::GroundFound, "GroundFound"},
    {team::TeamMode::GroundAccess, "GroundAccess"},
    {team::TeamMode::Done, "Done"},
}};

struct LineContext {
  std::string where;  // "file:line"
  Error error(std::string_view key, std::string_view why) const {
    return Error{where, std::string(key) + ": " + std::string(why)};
  }
};

Result<double> number_at(const JsonValue& obj, std::string_view key, const LineContext& ctx) {
  const JsonValue* v = obj.find(key);
  if (v == nullptr) return ctx.error(key, "missing");
  const auto n = v->as_number();
  if (!n) return ctx.error(key, "not a number");
  return *n;
}

std::string string_or_empty(const JsonValue& obj, std::string_view key) {
  const JsonValue* v = obj.find(key);
  const std::string* s = v == nullptr ? nullptr : v->as_string();
  return s == nullptr ? std::string() : *s;
}

long long_or_zero(const JsonValue& obj, std::string_view key) {
  const JsonValue* v = obj.find(key);
  const auto n = v == nullptr ? std::nullopt : v->as_number();
  return n ? static_cast<long>(std::llround(*n)) : 0L;
}

bool heard_value(const JsonValue* v) {
  if (v == nullptr) return false;
  switch (v->kind()) {
    case JsonValue::Kind::Null:
      return false;
    case JsonValue::Kind::Bool:
      return *v->as_bool();
    case JsonValue::Kind::Number:
      return *v->as_number() > 0.0;
    case JsonValue::Kind::String:
      return !v->as_string()->empty();
    case JsonValue::Kind::Array:
      return !v->as_array()->empty();
    case JsonValue::Kind::Object:
      return !v->as_object()->empty();
  }
  return false;
}

Result<TraceRobot> parse_robot(const JsonValue& r, const LineContext& ctx) {
  if (r.as_object() == nullptr) return ctx.error("robots[]", "not an object");
  TraceRobot out;
  auto slot = number_at(r, "slot", ctx);
  if (!slot.ok()) return slot.error();
  auto x = number_at(r, "x", ctx);
  if (!x.ok()) return x.error();
  auto y = number_at(r, "y", ctx);
  if (!y.ok()) return y.error();
  auto dir = number_at(r, "dir_deg", ctx);
  if (!dir.ok()) return dir.error();
  out.slot = static_cast<int>(*slot);
  out.position = Vec2{*x, *y};
  out.dir_deg = *dir;
  out.name = string_or_empty(r, "name");
  out.state = string_or_empty(r, "state");
  if (const JsonValue* c = r.find("collision"); c != nullptr) out.collision = c->as_bool().value_or(false);
  out.collisions = long_or_zero(r, "collisions");
  out.score = long_or_zero(r, "score");
  if (const JsonValue* g = r.find("ground"); g != nullptr && g->as_number()) {
    out.ground = static_cast<int>(*g->as_number());
  }
  if (const JsonValue* s = r.find("said"); s != nullptr && s->as_string() != nullptr)
    out.said = *s->as_string();
  out.heard = heard_value(r.find("heard"));
  if (const JsonValue* m = r.find("mode"); m != nullptr) {
    if (const std::string* name = m->as_string(); name != nullptr) {
      out.mode = parse_mode(*name);
    } else if (const auto n = m->as_number(); n && *n >= 0 && *n < team::TeamModeCount) {
      out.mode = static_cast<team::TeamMode>(static_cast<int>(*n));
    }
  }
  if (!out.mode && out.said) {
    // Not every Say is a team message (other teams, tests): undecodable text simply carries no mode.
    if (auto msg = team::decode(*out.said); msg.ok()) out.mode = msg->mode;
  }
  return out;
}

Result<TraceFrame> parse_line(std::string_view line, const LineContext& ctx) {
  auto doc = parse_json(line);
  if (!doc.ok()) return Error{ctx.where, doc.error().message()};
  const JsonValue& j = *doc;
  if (j.as_object() == nullptr) return Error{ctx.where, "not a JSON object"};
  TraceFrame f;
  auto cycle = number_at(j, "cycle", ctx);
  if (!cycle.ok()) return cycle.error();
  auto time = number_at(j, "time", ctx);
  if (!time.ok()) return time.error();
  f.cycle = static_cast<std::uint64_t>(*cycle);
  f.time = static_cast<Tick>(*time);
  f.sim_state = string_or_empty(j, "sim_state");
  const JsonValue* robots = j.find("robots");
  if (robots == nullptr || robots->as_array() == nullptr)
    return ctx.error("robots", "missing or not an array");
  for (const JsonValue& r : *robots->as_array()) {
    auto robot = parse_robot(r, ctx);
    if (!robot.ok()) return robot.error();
    f.robots.push_back(std::move(robot.value()));
  }
  if (const JsonValue* events = j.find("events"); events != nullptr && events->as_array() != nullptr) {
    for (const JsonValue& e : *events->as_array()) {
      TraceEvent ev;
      ev.kind = string_or_empty(e, "kind");
      ev.slot = static_cast<int>(long_or_zero(e, "slot"));
      ev.text = string_or_empty(e, "text");
      f.events.push_back(std::move(ev));
    }
  }
  return f;
}

}  // namespace

std::vector<int> Trace::slots() const {
  std::set<int> s;
  for (const TraceFrame& f : frames) {
    for (const TraceRobot& r : f.robots) s.insert(r.slot);
  }
  return {s.begin(), s.end()};
}

std::optional<team::TeamMode> parse_mode(std::string_view name) {
  for (const auto& [mode, text] : ModeNames) {
    if (name == text) return mode;
  }
  if (name.size() == 1 && name[0] >= '0' && name[0] < '0' + team::TeamModeCount) {
    return static_cast<team::TeamMode>(name[0] - '0');
  }
  return std::nullopt;
}

const char* mode_name(team::TeamMode mode) {
  for (const auto& [m, text] : ModeNames) {
    if (m == mode) return text;
  }
  return "?";
}

Result<Trace> parse_trace(std::string_view text, std::string_view file_name) {
  Trace trace;
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const LineContext ctx{std::string(file_name) + ":" + std::to_string(line_no)};
    auto frame = parse_line(line, ctx);
    if (!frame.ok()) return frame.error();
    trace.frames.push_back(std::move(frame.value()));
  }
  return trace;
}

Result<Trace> load_trace(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open"};
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_trace(text, path);
}

std::optional<Tick> all_in_time(const Trace& trace, const Lab& lab) {
  if (lab.targets.empty()) return std::nullopt;
  const Target& t = lab.targets.front();
  for (const TraceFrame& f : trace.frames) {
    // Like the server's tracker: only after steps that advanced the time.
    if (f.time <= 0 || f.robots.empty()) continue;
    const bool all = std::all_of(f.robots.begin(), f.robots.end(), [&](const TraceRobot& r) {
      return distance(r.position, t.position) <= t.radius - RobotRadius;
    });
    if (all) return f.time;
  }
  return std::nullopt;
}

}  // namespace tbots::render
