#include "tbots/sim_server/match_result.hpp"

#include "tbots/sim_server/json_writer.hpp"
#include "tbots/sim_server/translate.hpp"

namespace tbots::sim_server {

void MatchTracker::observe(Tick time, const std::vector<sim::RobotStatus>& robots) {
  bool all_in = !robots.empty();
  for (const sim::RobotStatus& r : robots) {
    Facts& f = facts_[r.slot];
    const bool in = inside_target(lab_, 0, r.pose.position);
    if (in && !f.entered) f.entered = time;
    if (r.state == sim::RobotState::Finished && !f.finished) f.finished = time;
    all_in = all_in && in;
  }
  if (all_in && !all_in_cycle_) all_in_cycle_ = time;
}

std::optional<Tick> MatchTracker::entered_target_cycle(int slot) const {
  const auto it = facts_.find(slot);
  return it == facts_.end() ? std::nullopt : it->second.entered;
}

std::optional<Tick> MatchTracker::finished_cycle(int slot) const {
  const auto it = facts_.find(slot);
  return it == facts_.end() ? std::nullopt : it->second.finished;
}

MatchResult MatchTracker::result(const std::vector<sim::RobotStatus>& robots, Tick final_cycle) const {
  MatchResult m;
  m.lab = lab_.name;
  m.final_cycle = final_cycle;
  m.all_in_cycle = all_in_cycle_;
  m.all_in_target = all_in_cycle_.has_value();
  for (const sim::RobotStatus& r : robots) {
    RobotOutcome o;
    o.slot = r.slot;
    o.name = r.name;
    o.state = r.state;
    o.entered_target_cycle = entered_target_cycle(r.slot);
    o.finished_cycle = finished_cycle(r.slot);
    o.collisions = r.score.collisions;
    o.score = r.score.score;
    m.robots.push_back(std::move(o));
  }
  return m;
}

std::string to_json(const MatchResult& result) {
  JsonWriter w;
  w.begin_object();
  w.key("lab").value(result.lab);
  w.key("seed").value(static_cast<unsigned long long>(result.seed));
  w.key("final_cycle").value(result.final_cycle);
  w.key("team").begin_object();
  w.key("all_in_target").value(result.all_in_target);
  w.key("all_in_cycle").value(result.all_in_cycle);
  w.end_object();
  w.key("robots").begin_array();
  for (const RobotOutcome& r : result.robots) {
    w.begin_object();
    w.key("slot").value(r.slot);
    w.key("name").value(r.name);
    w.key("state").value(sim::to_string(r.state));
    w.key("entered_target_cycle").value(r.entered_target_cycle);
    w.key("finished_cycle").value(r.finished_cycle);
    w.key("collisions").value(r.collisions);
    w.key("score").value(r.score);
    w.end_object();
  }
  w.end_array();
  w.key("end_reason").value(result.end_reason);
  w.key("rules").value(result.rules);
  w.key("sim_state").value(result.sim_state);
  w.key("server").begin_object();
  const ResultCounters& c = result.counters;
  w.key("cycles").value(c.cycles);
  w.key("malformed_actions").value(c.malformed_actions);
  w.key("foreign_datagrams").value(c.foreign_datagrams);
  w.key("dropped_says").value(c.dropped_says);
  w.key("bad_registrations").value(c.bad_registrations);
  w.key("refused_registrations").value(c.refused_registrations);
  w.key("sync_timeouts").value(c.sync_timeouts);
  w.key("dropped_measures").value(c.dropped_measures);
  w.key("duplicated_measures").value(c.duplicated_measures);
  w.key("dropped_actions").value(c.dropped_actions);
  w.key("delayed_actions").value(c.delayed_actions);
  w.key("duplicated_actions").value(c.duplicated_actions);
  w.end_object();
  w.end_object();
  return w.take() + "\n";
}

}  // namespace tbots::sim_server
