#include "tbots/agent_loop/agent_loop.hpp"

#include <algorithm>
#include <string>

#include "tbots/protocol/codec.hpp"

namespace tbots::agent_loop {

namespace {

using Clock = std::chrono::steady_clock;

std::string server_text(const net::ServerAddress& server) {
  return server.host + ":" + std::to_string(server.port);
}

net::ReplyVerdict classify_reply(std::string_view datagram) {
  const auto reply = protocol::decode_reply(datagram);
  if (!reply) return net::ReplyVerdict::NotAReply;
  switch (reply->status) {
    case protocol::ReplyStatus::Ok:
      return net::ReplyVerdict::Accepted;
    case protocol::ReplyStatus::Refused:
      return net::ReplyVerdict::Refused;
  }
  return net::ReplyVerdict::NotAReply;
}

LoopOutcome finish(LoopOutcome outcome, const net::Link& link, const net::LinkCounters& before,
                   const LogSink& log) {
  const auto& now = link.counters();
  outcome.counters.datagrams_received = now.datagrams_received - before.datagrams_received;
  outcome.counters.stale_dropped = now.stale_dropped - before.stale_dropped;
  outcome.counters.foreign_ignored = now.foreign_ignored - before.foreign_ignored;
  const auto& c = outcome.counters;
  log.write(LogLevel::Info,
            "cycles " + std::to_string(c.cycles) + ", received " + std::to_string(c.datagrams_received) +
                ", malformed " + std::to_string(c.malformed) + ", stale dropped " +
                std::to_string(c.stale_dropped) + ", foreign ignored " + std::to_string(c.foreign_ignored) +
                ", say dropped " + std::to_string(c.say_dropped));
  return outcome;
}

/// The Actions text (with the NUL libRobSock sends), or nullopt; a bad Say is dropped, the motors kept.
std::optional<std::string> encode_for_wire(protocol::Actions actions, LoopCounters& counters,
                                           const LogSink& log) {
  auto text = protocol::encode_actions(actions);
  if (!text && actions.say) {
    ++counters.say_dropped;
    log.write(LogLevel::Warn, "Say dropped: " + text.error().message());
    actions.say.reset();
    text = protocol::encode_actions(actions);
  }
  if (!text) {
    ++counters.actions_not_sent;
    log.write(LogLevel::Warn, "Actions not sent: " + text.error().message());
    return std::nullopt;
  }
  std::string wire = std::move(text).value();
  wire.push_back('\0');
  return wire;
}

// The brain's IR mounting, named in the registration unless it is the simulator's default (the datagram
// then stays the plain one).
protocol::Registration with_mounting(protocol::Registration registration,
                                     const agent::IrMountingDeg& mounting) {
  registration.ir_angles.clear();
  if (mounting == agent::OfficialIrMountingDeg) return registration;
  for (std::size_t i = 0; i < mounting.size(); ++i) {
    registration.ir_angles.push_back(protocol::IrAngle{static_cast<int>(i), mounting[i]});
  }
  return registration;
}

}  // namespace

Status AgentLoopConfig::validate() const {
  if (timeout.count() <= 0) return Error{"timeout", "must be positive"};
  if (retry.count() <= 0 || retry > timeout) return Error{"retry", "must be in (0, timeout]"};
  if (ended_cycles <= 0) return Error{"ended_cycles", "must be positive"};
  if (max_cycles && *max_cycles < 0) return Error{"max_cycles", "must not be negative"};
  return ok_status();
}

int LoopOutcome::exit_code() const {
  switch (status) {
    case LoopStatus::RunEnded:
    case LoopStatus::CycleBudgetSpent:
      return 0;
    case LoopStatus::InvalidConfig:
      return 2;
    case LoopStatus::Refused:
    case LoopStatus::NoReply:
    case LoopStatus::BadReply:
    case LoopStatus::SimulatorSilent:
      return 1;
  }
  return 1;
}

bool run_has_ended(const protocol::Measures& measures, const SimParameters& /*parameters*/) {
  // Start is On iff the next state is Running, Stop iff it is Stopped: both Off only once Finished
  // (PROTOCOL.md 2.2) -- at SimTime, or earlier when tbots-sim ends a run in which every robot finished.
  return !measures.buttons.start && !measures.buttons.stop;
}

LoopOutcome run_agent(net::Link& link, agent::Brain& brain, const AgentLoopConfig& config) {
  const net::LinkCounters before = link.counters();
  const LogSink& log = config.log;
  LoopOutcome outcome;
  if (auto valid = config.validate(); !valid) {
    outcome.message = "bad loop config: " + valid.error().message();
    return outcome;
  }
  auto registration =
      protocol::encode_registration(with_mounting(config.registration, brain.ir_mounting_deg()));
  if (!registration) {
    outcome.message = "bad registration: " + registration.error().message();
    return outcome;
  }

  // ---- registration -------------------------------------------------------------------------------
  auto reply_bytes = link.register_robot(config.server, *registration,
                                         net::RegisterTimeouts{config.retry, config.timeout}, classify_reply);
  if (!reply_bytes) {
    outcome.status = LoopStatus::NoReply;
    outcome.message = "registration failed: " + reply_bytes.error().what;
    return finish(std::move(outcome), link, before, log);
  }
  auto reply = protocol::decode_reply(*reply_bytes);
  if (!reply) {
    outcome.status = LoopStatus::BadReply;
    outcome.message = "bad reply from " + server_text(config.server) + ": " + reply.error().message();
    return finish(std::move(outcome), link, before, log);
  }
  switch (reply->status) {
    case protocol::ReplyStatus::Refused:
      outcome.status = LoopStatus::Refused;
      outcome.message = "registration as '" + config.registration.name + "' (Id " +
                        std::to_string(config.registration.id) + ") refused by " + server_text(config.server);
      return finish(std::move(outcome), link, before, log);
    case protocol::ReplyStatus::Ok:
      break;
  }
  if (!reply->parameters) {
    outcome.status = LoopStatus::BadReply;
    outcome.message = "Ok reply from " + server_text(config.server) + " without Parameters";
    return finish(std::move(outcome), link, before, log);
  }
  const SimParameters parameters = *reply->parameters;
  outcome.parameters = parameters;
  log.write(LogLevel::Info, "registered as '" + config.registration.name + "' with " +
                                server_text(config.server) + " (SimTime " +
                                std::to_string(parameters.sim_time) + ", CycleTime " +
                                std::to_string(parameters.cycle_time) + " ms)");
  brain.start(parameters);

  // ---- cycles -------------------------------------------------------------------------------------
  int ended_in_a_row = 0;
  auto last_measures_at = Clock::now();
  bool overdue_look_done = false;
  for (;;) {
    if (config.max_cycles && static_cast<std::int64_t>(outcome.counters.cycles) >= *config.max_cycles) {
      outcome.status = LoopStatus::CycleBudgetSpent;
      outcome.message = "cycle budget of " + std::to_string(*config.max_cycles) + " spent";
      return finish(std::move(outcome), link, before, log);
    }
    // Silence is measured from the last good Measures, so a stream of garbage cannot keep us alive.
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(last_measures_at +
                                                                            config.timeout - Clock::now());
    // Past the deadline, one more look without waiting: Measures may be queued behind a stall of ours.
    std::optional<net::Datagram> datagram;
    if (left.count() > 0 || !overdue_look_done) {
      overdue_look_done = left.count() <= 0;
      datagram = link.receive_newest(std::max(left, std::chrono::milliseconds(0)));
    }
    if (!datagram) {
      outcome.status = LoopStatus::SimulatorSilent;
      outcome.message = "simulator silent for " + std::to_string(config.timeout.count()) + " ms";
      return finish(std::move(outcome), link, before, log);
    }
    auto measures = protocol::decode_measures(*datagram);
    if (!measures) {
      ++outcome.counters.malformed;
      log.write(LogLevel::Warn, "malformed datagram skipped: " + measures.error().message());
      continue;
    }
    last_measures_at = Clock::now();
    overdue_look_done = false;
    if (run_has_ended(*measures, parameters)) {
      if (++ended_in_a_row >= config.ended_cycles) {
        outcome.status = LoopStatus::RunEnded;
        outcome.message = "run ended at Time " + std::to_string(measures->time);
        return finish(std::move(outcome), link, before, log);
      }
    } else {
      ended_in_a_row = 0;
    }
    ++outcome.counters.cycles;
    auto wire = encode_for_wire(brain.step(*measures), outcome.counters, log);
    if (wire) {
      if (auto sent = link.send(*wire); !sent) {
        ++outcome.counters.send_errors;
        log.write(LogLevel::Warn, "send failed: " + sent.error().message());
      }
    }
    brain.between_cycles();  // after the send: a lock-step simulator is not kept waiting for it
    if (log.enabled(LogLevel::Debug)) log.write(LogLevel::Debug, "Time " + std::to_string(measures->time));
  }
}

}  // namespace tbots::agent_loop
