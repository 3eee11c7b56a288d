#include "tbots/sim_server/sim_server.hpp"

#include <poll.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <deque>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim_server/fault_injector.hpp"
#include "sim_server/outputs.hpp"
#include "tbots/net/udp_socket.hpp"
#include "tbots/protocol/codec.hpp"
#include "tbots/protocol/viewer.hpp"
#include "tbots/sim_server/match_result.hpp"
#include "tbots/sim_server/translate.hpp"

namespace tbots::sim_server {

using net::Endpoint;
using Clock = std::chrono::steady_clock;

namespace {

// The official read buffers: 1024 bytes for registrations and actions, of which 1023 are usable.
constexpr std::size_t MaxRequestBytes = 1023;
// Datagrams read per system call: one cycle's worth from a robot is usually 1.
constexpr std::size_t ReceiveBatch = 8;

std::string with_nul(std::string text) {
  text.push_back('\0');
  return text;
}

std::string_view official_cut(std::string_view bytes) { return bytes.substr(0, MaxRequestBytes); }

double clamp_power(double p) { return std::clamp(sanitize_motor(p), -sim::MaxMotorPower, sim::MaxMotorPower); }

}  // namespace

const char* to_string(EndReason reason) {
  switch (reason) {
    case EndReason::SimTime: return "sim_time";
    case EndReason::AllFinished: return "all_finished";
    case EndReason::IdleTimeout: return "idle_timeout";
    case EndReason::MaxWallTime: return "max_wall_time";
  }
  return "?";
}

Status SimServerConfig::validate() const {
  if (sync_timeout.count() <= 0) return Error{"sync_timeout", "must be > 0 ms"};
  if (answer_spin.count() < 0 || answer_spin > std::chrono::milliseconds(100)) {
    return Error{"answer_spin", "must be 0..100000 us"};
  }
  if (sync_patience < 0) return Error{"sync_patience", "must be >= 0"};
  if (autostart < 0) return Error{"autostart", "must be >= 0"};
  if (linger < 0) return Error{"linger", "must be >= 0"};
  if (idle_timeout.count() < 0) return Error{"idle_timeout", "must be >= 0 ms"};
  if (max_wall_time.count() < 0) return Error{"max_wall_time", "must be >= 0 ms"};
  return ok_status();
}

struct SimServer::Impl {
  enum class Kind { Receptionist, Robot, Viewer, Panel };

  struct Packet {
    std::string bytes;
    Endpoint from;
    bool faults_decided = false;  ///< a robot's datagram whose network faults were already drawn
  };

  struct HeldPacket {
    std::uint64_t due_cycle = 0;  ///< the cycle in whose step (1) it is applied
    Packet packet;
  };

  struct Client {
    Client(Kind k, net::UdpSocket s) : kind(k), socket(std::move(s)) {}
    Kind kind;
    int slot = 0;  ///< robots only
    Endpoint peer;
    net::UdpSocket socket;
    std::deque<Packet> inbox;
    std::deque<HeldPacket> held;  ///< robots only: Actions held back by the ActionsDelay fault, oldest first
    // lock-step bookkeeping (robots only)
    bool got_measures = false;  ///< Measures were sent to it at the end of the last cycle (not lost)
    bool answered = false;      ///< a datagram from its peer arrived since those Measures
    int missed = 0;             ///< consecutive sync timeouts without an answer
    std::uint64_t measured_cycle = 0;  ///< the last cycle whose step (5) handled it
    std::uint64_t measures_order = 0;  ///< when its last Measures went out (a running count)
  };

  Impl(sim::World w, Grid g, SimServerConfig c)
      : world(std::move(w)),
        grid(std::move(g)),
        config(std::move(c)),
        tracker(world.lab()),
        faults(world.parameters().network_faults, config.seed),
        answer_spin(config.answer_spin) {
    assert(config.validate().ok() && "SimServer: invalid config");
    bind_address = net::parse_bind_address(config.bind_address);
    // No address sharing (the official socket shares): a second server on the same port must fail loudly.
    receptionist =
        std::make_unique<Client>(Kind::Receptionist, net::bind_or_throw(bind_address, config.port));

    SimParameters reply_params = world.parameters();
    reply_params.n_beacons = static_cast<int>(world.lab().beacons.size());
    protocol::Reply ok_reply{protocol::ReplyStatus::Ok, reply_params};
    const std::string ok_text = protocol::encode_reply(ok_reply);
    reply_ok = with_nul(ok_text);
    reply_refused = with_nul(protocol::encode_reply(protocol::Reply{protocol::ReplyStatus::Refused, std::nullopt}));

    if (!config.log_path.empty()) {
      log = detail::OutputFile(config.log_path);
      log.write(detail::log_header(detail::log_date_now(), ok_text, protocol::encode_lab(world.lab()),
                                   protocol::encode_grid(grid)));
    }
    if (!config.trace_path.empty()) trace = detail::OutputFile(config.trace_path);
    if (!config.result_path.empty()) result_file = detail::OutputFile(config.result_path);
  }

  // ---- sockets -------------------------------------------------------------------------------------------

  /// Moves everything queued on the socket into the inbox. `answers` = datagrams from the robot's peer count
  /// as answers to the last Measures (false for the drain just before Measures are sent).
  void drain(Client& c, bool answers) {
    for (;;) {
      const net::DatagramReader::Batch batch = reader.read(c.socket);
      if (batch.error) {
        // ICMP errors of earlier sends show up here; nothing was read, try the next datagram.
        ++counters.receive_errors;
        if (++receive_error_streak > 16) return;
        continue;
      }
      if (batch.count > 0) {
        receive_error_streak = 0;
        last_activity = Clock::now();
        if (c.kind != Kind::Robot) reception_activity = true;
      }
      for (std::size_t i = 0; i < batch.count; ++i) {
        const Endpoint from = reader.sender(i);
        if (c.kind == Kind::Robot && answers && from == c.peer) {
          c.answered = true;
          c.missed = 0;
        }
        c.inbox.push_back(Packet{std::string(reader.bytes(i)), from});
      }
      if (batch.count < reader.capacity()) return;  // the queue is empty
    }
  }

  /// Drains every socket in poll_clients that has data by `deadline` (one poll() for all of them); robots'
  /// datagrams from their peers are answers if `answers`.
  /// `spin_until`: look without blocking until then first (net::poll_spinning).
  void drain_ready(Clock::time_point deadline, bool answers = true,
                   std::optional<Clock::time_point> spin_until = std::nullopt) {
    poll_fds.clear();
    for (const Client* c : poll_clients) poll_fds.push_back(pollfd{c->socket.native_handle(), POLLIN, 0});
    if (poll_fds.empty()) return;
    const bool spun = spin_until && net::poll_spinning(poll_fds, std::min(*spin_until, deadline)) > 0;
    if (!spun && net::poll_until(poll_fds, deadline) <= 0) return;
    for (std::size_t i = 0; i < poll_fds.size(); ++i) {
      if ((poll_fds[i].revents & (POLLIN | POLLERR)) != 0) drain(*poll_clients[i], answers);
    }
  }

  /// Drains the robots whose sockets have data now; their peers' datagrams are answers if `answers`.
  void drain_robots(bool answers) {
    poll_clients.clear();
    for (auto& [slot, c] : robots) poll_clients.push_back(c);
    drain_ready(Clock::now(), answers);
  }

  /// Waits until a datagram arrives at any socket or `deadline` passes; drains the sockets that have some.
  void wait_for_datagrams(Clock::time_point deadline) {
    poll_clients.clear();
    poll_clients.push_back(receptionist.get());
    for (auto& c : clients) poll_clients.push_back(c.get());
    drain_ready(deadline);
  }

  /// Sync, while robots have not answered: sleeps on one of them only (the one whose Measures went out last,
  /// the likeliest to answer last) besides the receptionist and the viewers, then takes what the others sent
  /// meanwhile without waiting. Answers that come before the awaited one wake nobody: a wake-up costs the
  /// sender and the simulator several microseconds each, and with every robot's socket in the poll the
  /// simulator woke for each answer, taking a CPU from the agents still at work.
  void wait_for_answers(Clock::time_point deadline) {
    Client* awaited = nullptr;
    for (auto& [slot, c] : robots) {
      if (!waited_for(*c) || c->answered) continue;
      if (awaited == nullptr || c->measures_order > awaited->measures_order) awaited = c;
    }
    if (awaited == nullptr) {
      wait_for_datagrams(deadline);
      return;
    }
    poll_clients.clear();
    poll_clients.push_back(receptionist.get());
    for (auto& c : clients) {
      if (c->kind != Kind::Robot || c.get() == awaited) poll_clients.push_back(c.get());
    }
    const auto start = Clock::now();
    drain_ready(deadline, true,
                answer_spin.due() ? std::optional(start + answer_spin.window()) : std::nullopt);
    answer_spin.record(Clock::now() - start);
    // The others without a poll (they have usually answered, and a read that finds nothing costs no more),
    // the ones the lock-step gave up on too: an answer of theirs brings them back into it.
    for (auto& [slot, c] : robots) {
      if (c != awaited) drain(*c, true);
    }
    wait_read_all = true;
  }

  void send(const net::UdpSocket& socket, const Endpoint& to, std::string_view datagram) {
    if (socket.send_to(datagram, to)) ++counters.send_errors;
  }

  /// A fresh socket on an OS-chosen port of the bind address; nullptr if the OS refuses.
  std::unique_ptr<Client> open_client(Kind kind, const Endpoint& peer) {
    std::error_code ec;
    net::UdpSocket socket(bind_address, 0, ec);
    if (ec) {
      ++counters.send_errors;
      return nullptr;
    }
    auto c = std::make_unique<Client>(kind, std::move(socket));
    c->peer = peer;
    return c;
  }

  void event(std::string kind, int slot, std::string text) {
    cycle_events.push_back(detail::ServerEvent{std::move(kind), slot, std::move(text)});
  }

  // ---- (1) actions ---------------------------------------------------------------------------------------

  /// Held-back Actions due in this cycle go into the inbox in arrival order: after the decided ones still
  /// queued (left behind a malformed datagram), before the undecided ones, which arrived later.
  void release_held(Client& c) {
    auto at = std::find_if(c.inbox.begin(), c.inbox.end(), [](const Packet& p) { return !p.faults_decided; });
    while (!c.held.empty() && c.held.front().due_cycle <= counters.cycles) {
      at = std::next(c.inbox.insert(at, std::move(c.held.front().packet)));
      c.held.pop_front();
    }
  }

  /// The network faults of one Actions datagram from the robot's peer, drawn when it would be applied.
  /// False if it is not to be applied now (lost, or held back); a duplicate is queued right behind it.
  bool pass_faults(Client& c, Packet& p) {
    if (p.faults_decided) return true;
    p.faults_decided = true;
    const detail::ActionsFate fate = faults.actions_fate(c.slot);
    if (fate.dropped) {
      ++counters.dropped_actions;
      event("ActionsDropped", c.slot, "");
      return false;
    }
    if (fate.duplicated) {
      ++counters.duplicated_actions;
      event("ActionsDuplicated", c.slot, "");
    }
    if (fate.delay_cycles > 0) {
      ++counters.delayed_actions;
      const std::uint64_t due = counters.cycles + static_cast<std::uint64_t>(fate.delay_cycles);
      if (fate.duplicated) c.held.push_back(HeldPacket{due, p});
      c.held.push_back(HeldPacket{due, std::move(p)});
      return false;
    }
    if (fate.duplicated) c.inbox.push_front(p);
    return true;
  }

  void read_actions(Client& c) {
    release_held(c);
    while (!c.inbox.empty()) {
      Packet p = std::move(c.inbox.front());
      c.inbox.pop_front();
      if (p.from != c.peer) {
        ++counters.foreign_datagrams;
        event("ForeignDatagram", c.slot, p.from.address().to_string() + ":" + std::to_string(p.from.port()));
        continue;
      }
      if (!pass_faults(c, p)) continue;
      auto decoded = protocol::decode_actions(official_cut(p.bytes));
      if (!decoded.ok()) {
        // Official: the datagram is dropped and the rest of this robot's queue waits for the next cycle.
        ++counters.malformed_actions;
        event("MalformedAction", c.slot, decoded.error().message());
        return;
      }
      protocol::Actions actions = std::move(decoded.value());
      if (actions.say) {
        const Status say_ok = protocol::validate_say(*actions.say);
        if (!say_ok.ok()) {
          ++counters.dropped_says;
          event("SayDropped", c.slot, say_ok.error().message());
          actions.say.reset();
        }
      }
      detail::ActionRecord& rec = cycle_actions[c.slot];
      if (actions.left_motor) rec.left = clamp_power(*actions.left_motor);
      if (actions.right_motor) rec.right = clamp_power(*actions.right_motor);
      if (actions.end_led) rec.end_led = actions.end_led;
      if (actions.returning_led) rec.returning_led = actions.returning_led;
      if (actions.visiting_led) rec.visiting_led = actions.visiting_led;
      world.set_command(c.slot, to_robot_command(actions));
      ++counters.actions_applied;
    }
  }

  // ---- (2) log -------------------------------------------------------------------------------------------

  [[nodiscard]] sim::Buttons buttons_now() const {
    return sim::Buttons{world.next_state() == sim::SimState::Running, world.next_state() == sim::SimState::Stopped};
  }

  void write_log_record(bool with_actions, sim::Buttons buttons) {
    if (!log.is_open()) return;
    std::vector<detail::LogRobot> entries;
    for (int slot = 1; slot <= world.slot_count(); ++slot) {
      if (!world.registered(slot)) continue;
      detail::LogRobot r;
      r.status = world.status(slot);
      r.leds = r.status.leds;
      if (with_actions) {
        const auto it = cycle_actions.find(slot);
        if (it != cycle_actions.end()) {
          r.action = it->second;
          if (it->second.end_led) r.leds.end = *it->second.end_led;
          if (it->second.returning_led) r.leds.returning = *it->second.returning_led;
          if (it->second.visiting_led) r.leds.visiting = *it->second.visiting_led;
        }
      }
      r.frame = world.frame(slot);
      entries.push_back(std::move(r));
    }
    log.write(detail::log_record(world.time(), entries, buttons));
  }

  void close_log() {
    if (!log.is_open()) return;
    log.write("</Log>\n");
    log.close();
  }

  // ---- (3) registrations and viewer commands -------------------------------------------------------------

  void refuse(std::unique_ptr<Client> socket_owner, const Endpoint& to) {
    send(socket_owner->socket, to, reply_refused);
    ++counters.refused_registrations;
    // socket_owner goes out of scope: the refusal's short-lived socket is closed.
  }

  void register_robot(const protocol::Registration& reg, const Endpoint& from) {
    auto client = open_client(Kind::Robot, from);
    if (!client) return;
    if (reg.kind == protocol::ClientKind::RobotBeacon) {
      event("Refused", reg.id, reg.name + ": RobotBeacon is not supported");
      refuse(std::move(client), from);
      return;
    }
    std::array<double, sim::NumIrSensors> angles = sim::DefaultIrAnglesDeg;
    for (const protocol::IrAngle& a : reg.ir_angles) {
      if (a.id >= 0 && a.id < sim::NumIrSensors) angles[static_cast<std::size_t>(a.id)] = a.angle_deg;
    }
    const Result<int> slot = world.register_robot(reg.name, reg.id, angles);
    if (!slot.ok()) {
      event("Refused", reg.id, reg.name + ": " + slot.error().message());
      refuse(std::move(client), from);
      return;
    }
    client->slot = *slot;
    send(client->socket, from, reply_ok);
    ++counters.robots_registered;
    event("Registered", *slot, reg.name);
    robots[*slot] = client.get();
    clients.push_back(std::move(client));
  }

  void register_viewer(const Endpoint& from, Kind kind) {
    auto client = open_client(kind, from);
    if (!client) return;
    if (kind == Kind::Viewer) world.register_viewer();
    send(client->socket, from, reply_ok);
    ++counters.viewers_registered;
    event(kind == Kind::Viewer ? "ViewerRegistered" : "PanelRegistered", 0, "");
    if (kind == Kind::Viewer) viewers.push_back(client.get());
    clients.push_back(std::move(client));
  }

  /// `read_socket` false: the wait that just ended polled the receptionist and took what it held.
  void read_registrations(bool read_socket = true) {
    if (read_socket) drain(*receptionist, false);
    auto& inbox = receptionist->inbox;
    while (!inbox.empty()) {
      Packet p = std::move(inbox.front());
      inbox.pop_front();
      auto reg = protocol::decode_registration(official_cut(p.bytes));
      if (!reg.ok()) {
        // Official: no reply, and the datagrams behind it wait for the next cycle.
        ++counters.bad_registrations;
        event("BadRegistration", 0, reg.error().message());
        return;
      }
      switch (reg->kind) {
        case protocol::ClientKind::Robot:
        case protocol::ClientKind::RobotBeacon: register_robot(*reg, p.from); break;
        case protocol::ClientKind::View: register_viewer(p.from, Kind::Viewer); break;
        case protocol::ClientKind::Panel: register_viewer(p.from, Kind::Panel); break;
      }
    }
  }

  void read_viewer_commands(Client& v, bool read_socket) {
    if (read_socket) drain(v, false);
    while (!v.inbox.empty()) {
      Packet p = std::move(v.inbox.front());
      v.inbox.pop_front();
      if (p.from != v.peer) {
        ++counters.foreign_datagrams;
        event("ForeignDatagram", 0, p.from.address().to_string() + ":" + std::to_string(p.from.port()));
        continue;
      }
      auto command = protocol::decode_viewer_command(p.bytes);
      if (!command.ok()) {
        ++counters.bad_viewer_commands;
        event("BadViewerCommand", 0, command.error().message());
        return;  // the rest of this viewer's queue waits a cycle (official)
      }
      switch (command->kind) {
        case protocol::ViewerCommandKind::Start:
          world.start();
          event("ViewerCommand", 0, "Start");
          break;
        case protocol::ViewerCommandKind::Stop:
          world.stop();
          event("ViewerCommand", 0, "Stop");
          break;
        case protocol::ViewerCommandKind::LabRequest:
          send(v.socket, v.peer, with_nul(protocol::encode_lab(world.lab())));
          event("ViewerCommand", 0, "LabReq");
          break;
        case protocol::ViewerCommandKind::GridRequest:
          send(v.socket, v.peer, with_nul(protocol::encode_grid(grid)));
          event("ViewerCommand", 0, "GridReq");
          break;
        case protocol::ViewerCommandKind::RemoveRobot:
          world.remove(command->robot_id);
          event("ViewerCommand", command->robot_id, "Remove");
          break;
      }
    }
  }

  void discard_panel_commands(Client& p, bool read_socket) {
    if (read_socket) drain(p, false);
    p.inbox.clear();  // the official simulator ignores every panel command
  }

  [[nodiscard]] int registered_count() const {
    int n = 0;
    for (int slot = 1; slot <= world.slot_count(); ++slot) n += world.registered(slot) ? 1 : 0;
    return n;
  }

  /// Sync + autostart, before the first cycle: no cycle runs (no World::step, no Measures) until `autostart`
  /// robots are registered, so every robot sees the same pre-start cycles whatever the time its registration
  /// arrived (a deliberate difference from the official simulator, docs/simulator.md "Pacing").
  [[nodiscard]] bool gathering() const {
    return config.pacing == Pacing::Sync && config.autostart > 0 && counters.cycles == 0 &&
           registered_count() < config.autostart;
  }

  /// Gathering: answers every registration received so far (one that does not parse has no cycle to wait
  /// for). Their events go into the first cycle's trace line in slot order, as if they had come together.
  void gather_registrations() {
    do {
      read_registrations();
    } while (!receptionist->inbox.empty());
    std::stable_sort(
        cycle_events.begin(), cycle_events.end(),
        [](const detail::ServerEvent& a, const detail::ServerEvent& b) { return a.slot < b.slot; });
  }

  void maybe_autostart() {
    if (config.autostart <= 0 || autostarted) return;
    if (registered_count() < config.autostart || world.state() != sim::SimState::Stopped) return;
    world.start();
    autostarted = true;
    event("Autostart", 0, std::to_string(registered_count()) + " robots");
  }

  // ---- (5) measures, (6) viewers -------------------------------------------------------------------------

  /// (5) for one robot, as soon as its frame is ready (nullptr: it has none this cycle).
  void send_measures(Client& c, const sim::SensorFrame* frame) {
    const auto start = Clock::now();
    c.measured_cycle = counters.cycles;
    c.got_measures = false;
    c.answered = false;
    if (frame != nullptr) {
      ++measures.frames;
      const int copies = faults.measures_copies(c.slot);
      if (copies == 0) {
        // A robot whose Measures was lost has nothing to answer: the lock-step does not wait for it.
        ++counters.dropped_measures;
        event("MeasuresDropped", c.slot, "");
      } else {
        c.got_measures = true;
        c.measures_order = ++measures_sent_order;
        ++measures.sent;
        const std::string datagram = with_nul(protocol::encode_measures(to_measures(*frame)));
        for (int k = 0; k < copies; ++k) {
          send(c.socket, c.peer, datagram);
          ++counters.measures_sent;
        }
        if (copies > 1) {
          ++counters.duplicated_measures;
          event("MeasuresDuplicated", c.slot, "");
        }
      }
    }
    measures.time += Clock::now() - start;
  }

  /// (4) and (5): the step, with each robot's Measures sent as soon as the step has built its frame (while
  /// the run is shown frozen, the frozen frames without a step).
  void step_and_send_measures() {
    measures = MeasuresRound{};
    // What is queued at the robots' sockets was sent before this cycle's Measures and is no answer to them
    // (one poll for all; a datagram arriving between it and its robot's Measures, a few microseconds later,
    // counts as an answer).
    drain_robots(false);
    if (frozen) {
      for (auto& [slot, c] : robots) {
        const auto it = frozen_frames.find(slot);
        send_measures(*c, it == frozen_frames.end() ? nullptr : &it->second);
      }
    } else {
      world.step([this](int slot, const sim::SensorFrame& frame) {
        const auto it = robots.find(slot);
        if (it != robots.end()) send_measures(*it->second, &frame);
      });
    }
    for (auto& [slot, c] : robots) {
      if (c->measured_cycle != counters.cycles) send_measures(*c, nullptr);
    }
    all_measures_lost = measures.frames > 0 && measures.sent == 0;
  }

  void send_viewer_status() {
    if (viewers.empty()) return;
    std::map<int, sim::RobotState> before;  // the official line shows the state before the state update
    if (!frozen) {
      for (const sim::Event& e : world.events()) {
        if (e.kind == sim::EventKind::StateChanged && before.find(e.slot) == before.end()) before[e.slot] = e.from;
      }
    }
    std::vector<std::string> lines;
    for (int slot = 1; slot <= world.slot_count(); ++slot) {
      if (!world.registered(slot)) continue;
      const sim::RobotStatus s = world.status(slot);
      const auto it = before.find(slot);
      const sim::RobotState shown = it == before.end() ? s.state : it->second;
      lines.push_back(with_nul(protocol::encode_robot_status(to_viewer_status(s, world.time(), shown))));
    }
    for (Client* v : viewers) {
      for (const std::string& line : lines) {
        send(v->socket, v->peer, line);
        ++counters.viewer_datagrams_sent;
      }
    }
  }

  // ---- per-cycle outputs and the end ---------------------------------------------------------------------

  [[nodiscard]] std::vector<sim::RobotStatus> statuses() const {
    std::vector<sim::RobotStatus> out;
    for (int slot = 1; slot <= world.slot_count(); ++slot) {
      if (world.registered(slot)) out.push_back(world.status(slot));
    }
    return out;
  }

  void write_trace_line(const std::vector<sim::RobotStatus>& now) {
    if (!trace.is_open()) return;
    std::map<int, std::string> said;
    for (const sim::Event& e : world.events()) {
      if (e.kind == sim::EventKind::Said) said[e.slot] = e.text;
    }
    std::vector<detail::TraceRobot> robots_now;
    robots_now.reserve(now.size());
    for (const sim::RobotStatus& s : now) {
      detail::TraceRobot r;
      r.status = s;
      const auto it = said.find(s.slot);
      if (it != said.end()) r.said = it->second;
      r.ground = true_ground(world.lab(), s.pose.position);
      robots_now.push_back(std::move(r));
    }
    trace.write(detail::trace_line(counters.cycles, world.time(), world.state(), robots_now, world.events(),
                                   cycle_events));
  }

  void begin_end(EndReason reason) {
    ended = true;
    end_reason = reason;
    linger_left = config.linger;
    if (reason == EndReason::AllFinished) {
      // The world keeps running (its clock would go on), so the end is shown from the last frames: time frozen,
      // both buttons Off, nothing heard.
      frozen = true;
      for (const auto& [slot, c] : robots) {
        const sim::SensorFrame* f = world.frame(slot);
        if (f == nullptr) continue;
        sim::SensorFrame copy = *f;
        copy.buttons = sim::Buttons{false, false};
        copy.messages.clear();
        frozen_frames[slot] = std::move(copy);
      }
    }
    // The official simulator writes one more record when the run ends, then closes the log.
    write_log_record(false, sim::Buttons{false, false});
    close_log();
  }

  [[nodiscard]] bool all_robots_done() const {
    bool any = false;
    for (int slot = 1; slot <= world.slot_count(); ++slot) {
      if (!world.registered(slot)) continue;
      any = true;
      const sim::RobotState s = world.status(slot).state;
      if (s != sim::RobotState::Finished && s != sim::RobotState::Removed) return false;
    }
    return any;
  }

  void run_cycle() {
    ++counters.cycles;
    cycle_actions.clear();
    auto t0 = Clock::now();

    // (1) actions, robot by robot, in arrival order (what came since the wait, unless it has just read them).
    if (!wait_read_all) drain_robots(true);
    for (auto& [slot, c] : robots) {
      if (ended) {
        // After the end actions change nothing that matters; dropping them keeps the lingering world
        // independent of when the agents' last answers arrived (determinism of World::trace_hash()).
        c->inbox.clear();
        c->held.clear();
      } else {
        read_actions(*c);
      }
    }
    auto t1 = Clock::now();
    phases.actions += t1 - t0;

    // (2) log, while running.
    if (!ended && world.state() == sim::SimState::Running) write_log_record(true, buttons_now());
    auto t2 = Clock::now();
    phases.log += t2 - t1;

    // (3) registrations, then viewer commands (not while lingering: the match is over).
    if (!ended) {
      // After gathering, the first cycle's registrations are those already answered: one sent after their
      // Replies is read in the next cycle, as it would be after a Reply sent in this step.
      // A system call saved where the wait has just read these sockets (a datagram that came since is read
      // in the next cycle, as one that came a little later would be).
      const bool read_sockets = !wait_read_all;
      if (!gathered) read_registrations(read_sockets);
      gathered = false;
      for (auto& c : clients) {
        if (c->kind == Kind::Viewer) read_viewer_commands(*c, read_sockets);
        if (c->kind == Kind::Panel) discard_panel_commands(*c, read_sockets);
      }
      maybe_autostart();
    }
    reception_activity = false;
    wait_read_all = false;
    auto t3 = Clock::now();
    phases.registrations += t3 - t2;

    // (4) the step (the world also does the state update, 7) and (5) the Measures, robot by robot.
    const Tick time_before = world.time();
    step_and_send_measures();
    auto t5 = Clock::now();
    phases.measures += measures.time;
    phases.step += (t5 - t3) - measures.time;

    // (6) viewer status lines.
    send_viewer_status();
    auto t6 = Clock::now();
    phases.viewers += t6 - t5;

    if (!ended) {
      const std::vector<sim::RobotStatus> now = statuses();
      if (world.time() > time_before) tracker.observe(world.time(), now);
      write_trace_line(now);
      if (world.state() == sim::SimState::Finished) {
        begin_end(EndReason::SimTime);
      } else if (all_robots_done()) {
        begin_end(EndReason::AllFinished);
      }
    } else if (linger_left > 0) {
      --linger_left;
    }
    cycle_events.clear();  // the next line gets those from here on (while gathering: the registrations)
    phases.outputs += Clock::now() - t6;
  }

  // ---- pacing --------------------------------------------------------------------------------------------

  /// Sync: datagrams from the receptionist or a viewer wait to be read by a cycle.
  [[nodiscard]] bool reception_pending() const {
    if (reception_activity || !receptionist->inbox.empty()) return true;
    return std::any_of(viewers.begin(), viewers.end(), [](const Client* v) { return !v->inbox.empty(); });
  }

  /// Sync: when the next cycle is due now that the waited-for robots have answered. While the world is not
  /// running nothing moves, and answered cycles back to back would only take the CPUs from the agents still
  /// starting: the next one comes CycleTime after the last (at once for a registration, a viewer command or
  /// a due autostart).
  [[nodiscard]] Clock::time_point answered_cycle_due() const {
    if (world.state() == sim::SimState::Running || reception_pending()) return Clock::time_point::min();
    if (config.autostart > 0 && !autostarted && registered_count() >= config.autostart) {
      return Clock::time_point::min();
    }
    return last_measures_sent + cycle_period();
  }

  /// Sync: the lock-step waits for this robot's answer (it got Measures and has not run out of patience).
  [[nodiscard]] bool waited_for(const Client& c) const {
    return c.got_measures && !(config.sync_patience > 0 && c.missed >= config.sync_patience);
  }

  /// Sync: when the next cycle may start; time_point::max() while it waits for answers or datagrams.
  [[nodiscard]] Clock::time_point sync_due() const {
    bool any_waited = false;
    for (const auto& [slot, c] : robots) {
      if (!waited_for(*c)) continue;
      any_waited = true;
      if (!c->answered) return Clock::time_point::max();
    }
    if (any_waited) return answered_cycle_due();
    // Every Measures of the last cycle was lost (MeasuresLoss): nobody can answer, the next cycle is due now.
    if (all_measures_lost) return Clock::time_point::min();
    // Nobody to wait for: a cycle runs for new registration / viewer datagrams, or for those left queued
    // behind a bad one in the last cycle.
    return reception_pending() ? Clock::time_point::min() : Clock::time_point::max();
  }

  [[nodiscard]] bool any_measured() const {
    return std::any_of(robots.begin(), robots.end(), [](const auto& kv) { return kv.second->got_measures; });
  }

  [[nodiscard]] std::chrono::milliseconds cycle_period() const {
    return std::chrono::milliseconds(std::max(1, world.parameters().cycle_time));
  }

  /// Waits until the next cycle is due; returns an end reason if a guard fired instead.
  std::optional<EndReason> wait_for_cycle() {
    const auto wait_start = Clock::now();
    for (;;) {
      const auto now = Clock::now();
      bool awaiting_answers = false;  // sync: Measures out, answers missing
      if (config.max_wall_time.count() > 0 && now - run_start >= config.max_wall_time) return EndReason::MaxWallTime;
      if (config.idle_timeout.count() > 0 && now - last_activity >= config.idle_timeout) return EndReason::IdleTimeout;

      Clock::time_point due = Clock::time_point::max();
      if (config.pacing == Pacing::Realtime) {
        due = next_due;
        if (now >= due) {
          next_due += cycle_period();
          if (next_due < now) next_due = now + cycle_period();  // far behind: do not try to catch up
          phases.waiting += now - wait_start;
          return std::nullopt;
        }
      } else if (gathering()) {
        gather_registrations();
        if (!gathering()) {
          gathered = true;
          phases.waiting += now - wait_start;
          return std::nullopt;  // the first cycle, at once
        }
      } else {
        // After the end nobody needs to be waited for: agents usually exit once they saw the end, and the
        // linger Measures are queued in their sockets anyway.
        due = ended ? Clock::time_point::min() : sync_due();
        if (now >= due) {
          phases.waiting += now - wait_start;
          return std::nullopt;
        }
        if (due == Clock::time_point::max() && any_measured()) {
          awaiting_answers = true;
          due = last_measures_sent + config.sync_timeout;
          if (now >= due) {
            ++counters.sync_timeouts;
            for (auto& [slot, c] : robots) {
              if (c->got_measures && !c->answered) ++c->missed;
            }
            phases.waiting += now - wait_start;
            return std::nullopt;
          }
        }
      }
      Clock::time_point deadline = due;
      if (config.max_wall_time.count() > 0) deadline = std::min(deadline, run_start + config.max_wall_time);
      if (config.idle_timeout.count() > 0) deadline = std::min(deadline, last_activity + config.idle_timeout);
      if (awaiting_answers) {
        wait_for_answers(deadline);
      } else {
        wait_for_datagrams(deadline);
      }
    }
  }

  RunSummary run() {
    world.prepare_scoring();  // registrations queue meanwhile; the cycles then run without the one-off search
    run_start = Clock::now();
    last_activity = run_start;
    next_due = run_start + cycle_period();
    last_measures_sent = run_start;
    EndReason reason = EndReason::SimTime;
    for (;;) {
      if (ended && linger_left == 0) {
        reason = end_reason;
        break;
      }
      const std::optional<EndReason> guard = wait_for_cycle();
      if (guard) {
        reason = *guard;
        if (!ended) {
          if (world.time() > 0) write_log_record(false, sim::Buttons{false, false});
          close_log();
        }
        break;
      }
      run_cycle();
      last_measures_sent = Clock::now();
    }
    return finish(ended ? end_reason : reason);
  }

  RunSummary finish(EndReason reason) {
    close_log();
    trace.close();
    if (result_file.is_open()) {
      MatchResult r = tracker.result(statuses(), world.time());
      r.seed = config.seed;
      r.end_reason = to_string(reason);
      r.rules = world.parameters().rules == Rules::Cooperative ? "cooperative" : "competitive";
      r.sim_state = sim::to_string(world.state());
      r.counters = ResultCounters{counters.cycles,
                                  counters.malformed_actions,
                                  counters.foreign_datagrams,
                                  counters.dropped_says,
                                  counters.bad_registrations,
                                  counters.refused_registrations,
                                  counters.sync_timeouts,
                                  counters.dropped_measures,
                                  counters.duplicated_measures,
                                  counters.dropped_actions,
                                  counters.delayed_actions,
                                  counters.duplicated_actions};
      result_file.write(to_json(r));
      result_file.close();
    }
    RunSummary s;
    s.reason = reason;
    s.final_cycle = world.time();
    s.all_in_cycle = tracker.all_in_cycle();
    s.cycles = counters.cycles;
    return s;
  }

  sim::World world;
  Grid grid;
  SimServerConfig config;
  MatchTracker tracker;
  detail::FaultInjector faults;
  boost::asio::ip::address_v4 bind_address;
  std::unique_ptr<Client> receptionist;
  std::vector<std::unique_ptr<Client>> clients;  ///< robots, viewers and panels, in registration order
  std::map<int, Client*> robots;                  ///< by slot
  std::vector<Client*> viewers;
  std::string reply_ok;
  std::string reply_refused;
  detail::OutputFile log;
  detail::OutputFile trace;
  detail::OutputFile result_file;
  net::DatagramReader reader{ReceiveBatch};
  int receive_error_streak = 0;
  std::vector<pollfd> poll_fds;
  std::vector<Client*> poll_clients;
  net::SpinWindow answer_spin;  ///< Sync: the wait for the answers

  ServerCounters counters;
  PhaseTimes phases;
  std::vector<detail::ServerEvent> cycle_events;  ///< the server's events for the next trace line
  std::map<int, detail::ActionRecord> cycle_actions;

  bool reception_activity = false;
  /// The wait that just ended read every robot's socket and polled the receptionist's and the viewers'
  /// (reading those that were ready): steps (1) and (3) of the cycle need not read them again.
  bool wait_read_all = false;
  std::uint64_t measures_sent_order = 0;  ///< Measures sent so far (Client::measures_order)
  bool all_measures_lost = false;  ///< robots had frames in the last cycle, but every Measures was lost
  struct MeasuresRound {
    int frames = 0;                    ///< robots with a frame
    int sent = 0;                      ///< of which got their Measures (not lost)
    std::chrono::nanoseconds time{0};  ///< spent in send_measures (for PhaseTimes::measures)
  } measures;                          ///< step (5) of the current cycle
  bool autostarted = false;
  bool gathered = false;  ///< gathering has just read the registrations of the first cycle
  bool ended = false;
  bool frozen = false;
  EndReason end_reason = EndReason::SimTime;
  int linger_left = 0;
  std::map<int, sim::SensorFrame> frozen_frames;

  Clock::time_point run_start;
  Clock::time_point last_activity;
  Clock::time_point next_due;
  Clock::time_point last_measures_sent;
};

SimServer::SimServer(sim::World world, Grid grid, SimServerConfig config)
    : impl_(std::make_unique<Impl>(std::move(world), std::move(grid), std::move(config))) {}

SimServer::~SimServer() = default;

std::uint16_t SimServer::port() const { return impl_->receptionist->socket.local_endpoint().port(); }

RunSummary SimServer::run() { return impl_->run(); }

const ServerCounters& SimServer::counters() const { return impl_->counters; }

const PhaseTimes& SimServer::phase_times() const { return impl_->phases; }

const sim::World& SimServer::world() const { return impl_->world; }

}  // namespace tbots::sim_server
