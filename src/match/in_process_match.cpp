#include "tbots/match/in_process_match.hpp"

#include <cassert>

#include "tbots/protocol/codec.hpp"
#include "tbots/sim/world.hpp"
#include "tbots/sim_server/translate.hpp"

namespace tbots::match {

InProcessOutcome run_in_process_match(const Lab& lab, const Grid& grid, const SimParameters& parameters,
                                      const BrainFactory& make_brain, const InProcessOptions& options) {
  assert(static_cast<std::size_t>(options.robots) <= grid.positions.size() && "grid too small");
  sim::WorldOptions world_options;
  world_options.gps_offset = options.gps_offset;
  sim::World world(lab, grid, parameters, options.seed, world_options);
  std::vector<std::unique_ptr<agent::Brain>> brains;
  for (int slot = 1; slot <= options.robots; ++slot) {
    brains.push_back(make_brain(slot));
    // Registered with the brain's IR mounting, as the agent registers over the wire.
    const auto registered =
        world.register_robot("tbot" + std::to_string(slot), slot, brains.back()->ir_mounting_deg());
    assert(registered.ok() && "registration refused");
    brains.back()->start(parameters);
  }
  // Like --autostart: the registration step leaves Ready, then Start takes effect at the end of a step.
  world.step();
  world.start();
  sim_server::MatchTracker tracker(lab);
  InProcessOutcome outcome;
  const Tick limit = options.max_cycles > 0 ? options.max_cycles : parameters.sim_time;
  const auto statuses = [&] {
    std::vector<sim::RobotStatus> all;
    for (int slot = 1; slot <= options.robots; ++slot) all.push_back(world.status(slot));
    return all;
  };
  Tick last_time = -1;
  std::string end_reason = "sim_time";
  // Brains answer the frames of the last step, then the next step runs; bounded by the time limit.
  const Tick guard_limit = limit > 0 ? limit + 10 : 1000000;
  for (Tick guard = 0; guard < guard_limit; ++guard) {
    bool all_finished = true;
    for (int slot = 1; slot <= options.robots; ++slot) {
      const sim::RobotState s = world.status(slot).state;
      all_finished = all_finished && (s == sim::RobotState::Finished || s == sim::RobotState::Removed);
      const sim::SensorFrame* frame = world.frame(slot);
      if (frame == nullptr) continue;
      protocol::Actions actions = brains[static_cast<std::size_t>(slot - 1)]->step(sim_server::to_measures(*frame));
      if (actions.say && !protocol::validate_say(*actions.say).ok()) {
        actions.say.reset();
        ++outcome.dropped_says;
      }
      world.set_command(slot, sim_server::to_robot_command(actions));
      brains[static_cast<std::size_t>(slot - 1)]->between_cycles();  // as the agent loop does, after the send
    }
    if (all_finished) {
      end_reason = "all_finished";
      break;
    }
    for (const auto& removal : options.removals) {
      if (removal.at == world.time() + 1) world.remove(removal.slot);
    }
    world.step();
    if (options.on_step) options.on_step(world);
    if (world.time() != last_time) {
      last_time = world.time();
      tracker.observe(world.time(), statuses());
    }
    if (world.state() == sim::SimState::Finished) break;
    if (limit > 0 && world.time() >= limit) {
      end_reason = "max_cycles";
      break;
    }
    if (options.stop_when_all_in && tracker.all_in_cycle()) {
      end_reason = "all_in";
      break;
    }
  }
  outcome.result = tracker.result(statuses(), world.time());
  outcome.result.seed = options.seed;
  outcome.result.end_reason = end_reason;
  outcome.trace_hash = world.trace_hash();
  outcome.brains = std::move(brains);
  outcome.gps_offset = world.gps_offset();
  outcome.final_status = statuses();
  return outcome;
}

}  // namespace tbots::match
