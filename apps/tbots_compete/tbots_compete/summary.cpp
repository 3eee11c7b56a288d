#include "tbots_compete/summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "tbots_compete/stats.hpp"

namespace tbots::compete {
namespace {

namespace fs = std::filesystem;
using render::json_number;
using render::json_quote;
using render::JsonValue;

std::string fixed(double v, int decimals) {
  std::array<char, 48> buf{};
  std::snprintf(buf.data(), buf.size(), "%.*f", decimals, v);
  return buf.data();
}

std::string opt(const std::optional<double>& v, int decimals, const char* none = "") {
  return v ? fixed(*v, decimals) : std::string(none);
}

std::string opt_json(const std::optional<double>& v) {
  return v ? json_number(*v) : std::string("null");
}

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string md_escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '|' || c == '*' || c == '_' || c == '[' || c == ']' || c == '`') out += '\\';
    out += c;
  }
  return out;
}

Status need_number(const JsonValue& obj, std::string_view key, double& out) {
  const JsonValue* v = obj.find(key);
  if (v == nullptr || !v->as_number()) return Error{std::string(key), "missing or not a number"};
  out = *v->as_number();
  return ok_status();
}

std::optional<std::string> read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

const char* to_string(MatchStatus s) {
  switch (s) {
    case MatchStatus::Ok:
      return "ok";
    case MatchStatus::Timeout:
      return "timeout";
    case MatchStatus::Failed:
      return "failed";
  }
  return "failed";
}

std::optional<MatchStatus> parse_status(std::string_view s) {
  for (const MatchStatus m : {MatchStatus::Ok, MatchStatus::Timeout, MatchStatus::Failed}) {
    if (s == to_string(m)) return m;
  }
  return std::nullopt;
}

Status read_result(const JsonValue& result, MatchRecord& record) {
  if (result.as_object() == nullptr) return Error{"result", "not a JSON object"};
  double seed = 0;
  double final_cycle = 0;
  if (Status s = need_number(result, "seed", seed); !s.ok()) return s;
  if (Status s = need_number(result, "final_cycle", final_cycle); !s.ok()) return s;
  const JsonValue* team = result.find("team");
  const JsonValue* all_in = team == nullptr ? nullptr : team->find("all_in_target");
  const JsonValue* cycle = team == nullptr ? nullptr : team->find("all_in_cycle");
  if (all_in == nullptr || !all_in->as_bool()) return Error{"team.all_in_target", "missing or not a boolean"};
  if (cycle == nullptr || !(cycle->is_null() || cycle->as_number())) {
    return Error{"team.all_in_cycle", "missing or not a number / null"};
  }
  const JsonValue* robots = result.find("robots");
  if (robots == nullptr || robots->as_array() == nullptr) return Error{"robots", "missing or not an array"};
  MatchRecord r = record;
  r.seed = static_cast<std::uint64_t>(seed);
  r.final_cycle = static_cast<Tick>(final_cycle);
  r.all_in = *all_in->as_bool();
  r.all_in_cycle =
      cycle->as_number() ? std::optional<Tick>(static_cast<Tick>(*cycle->as_number())) : std::nullopt;
  r.robots = static_cast<int>(robots->as_array()->size());
  r.robots_in = 0;
  r.collisions = 0;
  r.score = 0;
  for (const JsonValue& robot : *robots->as_array()) {
    double collisions = 0;
    double score = 0;
    if (Status s = need_number(robot, "collisions", collisions); !s.ok())
      return Error{"robots[].collisions", s.error().what};
    if (Status s = need_number(robot, "score", score); !s.ok())
      return Error{"robots[].score", s.error().what};
    const JsonValue* entered = robot.find("entered_target_cycle");
    if (entered != nullptr && entered->as_number()) ++r.robots_in;
    r.collisions += static_cast<long>(collisions);
    r.score += static_cast<long>(score);
  }
  if (const JsonValue* e = result.find("end_reason"); e != nullptr && e->as_string() != nullptr)
    r.end_reason = *e->as_string();
  r.has_result = true;
  r.status = MatchStatus::Ok;
  record = std::move(r);
  return ok_status();
}

std::vector<MazeSummary> summarize(const std::vector<MatchRecord>& records, const OracleTable& oracle) {
  std::vector<std::string> order;
  for (const MatchRecord& r : records) {
    if (std::find(order.begin(), order.end(), r.maze) == order.end()) order.push_back(r.maze);
  }
  std::vector<MazeSummary> out;
  for (const std::string& maze : order) {
    MazeSummary s;
    s.maze = maze;
    std::vector<double> in;
    std::vector<double> all_in;
    std::vector<double> collisions;
    std::vector<double> scores;
    for (const MatchRecord& r : records) {
      if (r.maze != maze) continue;
      ++s.matches;
      if (!r.has_result) {
        ++s.errors;
        continue;
      }
      in.push_back(r.robots_in);
      collisions.push_back(static_cast<double>(r.collisions));
      scores.push_back(static_cast<double>(r.score));
      if (r.all_in && r.all_in_cycle) {
        ++s.successes;
        all_in.push_back(static_cast<double>(*r.all_in_cycle));
      }
    }
    s.success_rate = s.matches > 0 ? static_cast<double>(s.successes) / s.matches : 0.0;
    s.mean_robots_in = mean(in);
    s.median_all_in = median(all_in);
    s.p90_all_in = percentile(all_in, 90.0);
    s.mean_collisions = mean(collisions);
    s.mean_score = mean(scores);
    if (const auto it = oracle.find(maze); it != oracle.end()) s.oracle_cycles = it->second;
    s.ratio_median_oracle =
        ratio(s.median_all_in,
              s.oracle_cycles ? std::optional<double>(static_cast<double>(*s.oracle_cycles)) : std::nullopt);
    out.push_back(std::move(s));
  }
  return out;
}

const char* const SummaryCsvHeader =
    "maze,matches,errors,success_rate,mean_robots_in,median_all_in_cycle,p90_all_in_cycle,mean_collisions,"
    "mean_score,oracle_cycles,ratio_median_oracle";
const char* const MatchesCsvHeader =
    "maze,seed,status,robots,all_in,all_in_cycle,robots_in,collisions,score,final_cycle,end_reason,folder,"
    "wall_seconds,message";

std::string summary_csv(const std::vector<MazeSummary>& summaries) {
  std::string out = std::string(SummaryCsvHeader) + "\n";
  for (const MazeSummary& s : summaries) {
    out += csv_field(s.maze) + "," + std::to_string(s.matches) + "," + std::to_string(s.errors) + "," +
           fixed(s.success_rate, 3) + "," + opt(s.mean_robots_in, 2) + "," + opt(s.median_all_in, 1) + "," +
           opt(s.p90_all_in, 1) + "," + opt(s.mean_collisions, 2) + "," + opt(s.mean_score, 1) + "," +
           (s.oracle_cycles ? std::to_string(*s.oracle_cycles) : std::string()) + "," +
           opt(s.ratio_median_oracle, 3) + "\n";
  }
  return out;
}

std::string matches_csv(const std::vector<MatchRecord>& records) {
  std::string out = std::string(MatchesCsvHeader) + "\n";
  for (const MatchRecord& r : records) {
    out += csv_field(r.maze) + "," + std::to_string(r.seed) + "," + to_string(r.status) + "," +
           std::to_string(r.robots) + "," + (r.has_result ? (r.all_in ? "1" : "0") : "") + "," +
           (r.all_in_cycle ? std::to_string(*r.all_in_cycle) : std::string()) + "," +
           (r.has_result ? std::to_string(r.robots_in) : std::string()) + "," +
           (r.has_result ? std::to_string(r.collisions) : std::string()) + "," +
           (r.has_result ? std::to_string(r.score) : std::string()) + "," +
           (r.has_result ? std::to_string(r.final_cycle) : std::string()) + "," + csv_field(r.end_reason) +
           "," + csv_field(r.folder) + "," + fixed(r.wall_seconds, 2) + "," + csv_field(r.message) + "\n";
  }
  return out;
}

std::string summary_json(const std::vector<MazeSummary>& summaries, const std::vector<MatchRecord>& records) {
  std::string out = "{\"mazes\":[";
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const MazeSummary& s = summaries[i];
    out +=
        std::string(i > 0 ? "," : "") + "\n{\"maze\":" + json_quote(s.maze) +
        ",\"matches\":" + std::to_string(s.matches) + ",\"errors\":" + std::to_string(s.errors) +
        ",\"successes\":" + std::to_string(s.successes) + ",\"success_rate\":" + json_number(s.success_rate) +
        ",\"mean_robots_in\":" + opt_json(s.mean_robots_in) +
        ",\"median_all_in_cycle\":" + opt_json(s.median_all_in) +
        ",\"p90_all_in_cycle\":" + opt_json(s.p90_all_in) +
        ",\"mean_collisions\":" + opt_json(s.mean_collisions) + ",\"mean_score\":" + opt_json(s.mean_score) +
        ",\"oracle_cycles\":" + (s.oracle_cycles ? std::to_string(*s.oracle_cycles) : std::string("null")) +
        ",\"ratio_median_oracle\":" + opt_json(s.ratio_median_oracle) + "}";
  }
  out += "\n],\"matches\":[";
  for (std::size_t i = 0; i < records.size(); ++i) {
    const MatchRecord& r = records[i];
    out += std::string(i > 0 ? "," : "") + "\n{\"maze\":" + json_quote(r.maze) +
           ",\"seed\":" + std::to_string(r.seed) + ",\"status\":" + json_quote(to_string(r.status)) +
           ",\"robots\":" + std::to_string(r.robots) + ",\"folder\":" + json_quote(r.folder) +
           ",\"wall_seconds\":" + json_number(r.wall_seconds);
    if (r.has_result) {
      out += std::string(",\"all_in\":") + (r.all_in ? "true" : "false") +
             ",\"all_in_cycle\":" + (r.all_in_cycle ? std::to_string(*r.all_in_cycle) : std::string("null")) +
             ",\"robots_in\":" + std::to_string(r.robots_in) +
             ",\"collisions\":" + std::to_string(r.collisions) + ",\"score\":" + std::to_string(r.score) +
             ",\"final_cycle\":" + std::to_string(r.final_cycle) +
             ",\"end_reason\":" + json_quote(r.end_reason);
    }
    if (!r.message.empty()) out += ",\"message\":" + json_quote(r.message);
    out += "}";
  }
  out += "\n]}\n";
  return out;
}

std::string summary_markdown(const std::string& title, const std::vector<MazeSummary>& summaries,
                             const std::vector<MatchRecord>& records) {
  std::string out = "# " + md_escape(title) + "\n\n";
  out +=
      "Success: every robot wholly inside target 0 at the same time (the result's all_in_cycle). The all-in "
      "figures are over the successful matches; errors (timeouts, failed runs) count as failures.\n\n";
  out +=
      "| maze | matches | errors | success | mean robots in | median all-in | p90 all-in | mean collisions | "
      "mean score | oracle | median / oracle |\n";
  out += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const MazeSummary& s : summaries) {
    out += "| " + md_escape(s.maze) + " | " + std::to_string(s.matches) + " | " + std::to_string(s.errors) +
           " | " + fixed(100.0 * s.success_rate, 0) + " % | " + opt(s.mean_robots_in, 2, "-") + " | " +
           opt(s.median_all_in, 1, "-") + " | " + opt(s.p90_all_in, 1, "-") + " | " +
           opt(s.mean_collisions, 2, "-") + " | " + opt(s.mean_score, 1, "-") + " | " +
           (s.oracle_cycles ? std::to_string(*s.oracle_cycles) : std::string("-")) + " | " +
           opt(s.ratio_median_oracle, 2, "-") + " |\n";
  }
  for (const MazeSummary& s : summaries) {
    out += "\n## " + md_escape(s.maze) + "\n\n";
    out +=
        "| seed | status | all in | all-in cycle | robots in | collisions | score | end | picture | replay "
        "|\n";
    out += "|---:|---|---|---:|---:|---:|---:|---|---|---|\n";
    for (const MatchRecord& r : records) {
      if (r.maze != s.maze) continue;
      out +=
          "| " + std::to_string(r.seed) + " | " + to_string(r.status) +
          (r.message.empty() ? std::string() : " (" + md_escape(r.message) + ")") + " | " +
          (r.has_result ? (r.all_in ? "yes" : "no") : "-") + " | " +
          (r.all_in_cycle ? std::to_string(*r.all_in_cycle) : std::string("-")) + " | " +
          (r.has_result ? std::to_string(r.robots_in) + "/" + std::to_string(r.robots) : std::string("-")) +
          " | " + (r.has_result ? std::to_string(r.collisions) : std::string("-")) + " | " +
          (r.has_result ? std::to_string(r.score) : std::string("-")) + " | " + md_escape(r.end_reason) +
          " | " + (r.has_picture ? "[svg](" + r.folder + "/picture.svg)" : std::string("-")) + " | " +
          (r.has_replay ? "[html](" + r.folder + "/replay.html)" : std::string("-")) + " |\n";
    }
  }
  return out;
}

std::string match_meta_json(const MatchMeta& m) {
  return "{\"maze\":" + json_quote(m.maze) + ",\"lab\":" + json_quote(m.lab) +
         ",\"grid\":" + json_quote(m.grid) + ",\"seed\":" + std::to_string(m.seed) +
         ",\"robots\":" + std::to_string(m.robots) + ",\"status\":" + json_quote(to_string(m.status)) +
         ",\"message\":" + json_quote(m.message) + ",\"wall_seconds\":" + json_number(m.wall_seconds) + "}\n";
}

Result<MatchMeta> parse_match_meta(const JsonValue& json) {
  MatchMeta m;
  const auto str = [&](std::string_view key, std::string& out) -> Status {
    const JsonValue* v = json.find(key);
    if (v == nullptr || v->as_string() == nullptr) return Error{std::string(key), "missing or not a string"};
    out = *v->as_string();
    return ok_status();
  };
  double seed = 0;
  double robots = 0;
  std::string status;
  for (const Status& s : {str("maze", m.maze), str("lab", m.lab), str("grid", m.grid), str("status", status),
                          need_number(json, "seed", seed), need_number(json, "robots", robots)}) {
    if (!s.ok()) return s.error();
  }
  const auto st = parse_status(status);
  if (!st) return Error{"status", "unknown value '" + status + "'"};
  m.status = *st;
  m.seed = static_cast<std::uint64_t>(seed);
  m.robots = static_cast<int>(robots);
  (void)str("message", m.message);
  (void)need_number(json, "wall_seconds", m.wall_seconds);
  return m;
}

std::vector<FoundMatch> scan_run_folder(const std::string& run_dir, std::vector<std::string>& warnings) {
  std::set<fs::path> dirs;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(run_dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if ((name == "result.json" || name == "match.json") && it->is_regular_file(ec))
      dirs.insert(it->path().parent_path());
  }
  if (ec) warnings.push_back(run_dir + ": " + ec.message());
  std::vector<FoundMatch> out;
  for (const fs::path& dir : dirs) {
    FoundMatch f;
    MatchRecord& r = f.record;
    r.folder = fs::relative(dir, run_dir, ec).generic_string();
    r.maze = dir.parent_path().filename().string();
    // Without match.json and a readable result, the folder's own name is the seed (<maze>/<seed>).
    if (const std::string seed_name = dir.filename().string();
        !seed_name.empty() && seed_name.size() < 20 &&
        seed_name.find_first_not_of("0123456789") == std::string::npos) {
      r.seed = std::stoull(seed_name);
    }
    if (const auto text = read_text(dir / "match.json")) {
      const auto json = render::parse_json(*text);
      auto meta = json.ok() ? parse_match_meta(*json) : Result<MatchMeta>(json.error());
      if (meta.ok()) {
        f.meta = *meta;
        r.maze = meta->maze;
        r.seed = meta->seed;
        r.robots = meta->robots;
        r.status = meta->status;
        r.message = meta->message;
        r.wall_seconds = meta->wall_seconds;
      } else {
        warnings.push_back((dir / "match.json").string() + ": " + meta.error().message());
      }
    }
    if (const auto text = read_text(dir / "result.json")) {
      const auto json = render::parse_json(*text);
      Status s = json.ok() ? read_result(*json, r) : Status(json.error());
      if (!s.ok()) {
        warnings.push_back((dir / "result.json").string() + ": " + s.error().message());
        r.status = MatchStatus::Failed;
        r.has_result = false;
        r.message = "unreadable result.json";
      }
    } else if (!f.meta) {
      continue;
    } else if (r.status == MatchStatus::Ok) {
      r.status = MatchStatus::Failed;
      r.message = "no result.json";
    }
    r.has_picture = fs::exists(dir / "picture.svg", ec);
    r.has_replay = fs::exists(dir / "replay.html", ec);
    out.push_back(std::move(f));
  }
  std::sort(out.begin(), out.end(), [](const FoundMatch& a, const FoundMatch& b) {
    return a.record.maze != b.record.maze ? a.record.maze < b.record.maze : a.record.seed < b.record.seed;
  });
  return out;
}

}  // namespace tbots::compete
