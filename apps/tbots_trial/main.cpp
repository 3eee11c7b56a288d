// tbots-trial [--lab FILE --grid FILE] [--param FILE] [--seeds N] [--first-seed S] [--robots N]
//             [--remove SLOT@CYCLE]... [--verbose] [--track SLOT] [--track-every N] [--config FILE]
//             [--map SLOT@CYCLE]... [--map-prefix PATH] [--know-target] [--know-frame CYCLE] [--know-map]
//             [--mirror x|y|xy]
// Runs the t-bots team in-process (simulator core + five brains, lock-step, no sockets) for N seeds and
// prints one line per match and a summary, with the oracle lower bound of the maze. --map draws robot
// SLOT's occupancy map over the true maze after the step of CYCLE (PATH-s<seed>-r<slot>-t<cycle>.svg).
// --know-target (a diagnostic): every brain is handed the exact centre of target 0 before it moves, so the
// match measures the team's way there with the search taken out. --know-frame CYCLE (a diagnostic): from the
// step of CYCLE on (0: the first), every brain's arena frame is the true GPS offset, so the match measures
// what the frame's error costs (and when). --know-map (a diagnostic): every brain's map holds the true walls
// (cells whose centre lies in a wall or outside the arena) from its first cycle with a map, so the match
// measures what exploring costs. --mirror plays the maze mirrored about the arena's vertical (x) or
// horizontal (y) centre line or both: a maze nobody has tuned on, with the same oracle bound.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tbots/agent/agent_config_file.hpp"
#include "tbots/agent/team_brain.hpp"
#include "tbots/behaviour/target_estimate.hpp"
#include "tbots/core/command_line.hpp"
#include "tbots/core/geometry.hpp"
#include "tbots/core/mirror.hpp"
#include "tbots/match/in_process_match.hpp"
#include "tbots/match/map_snapshot.hpp"
#include "tbots/oracle/oracle.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace {

int usage(const std::string& why) {
  std::cerr
      << "tbots-trial: " << why << "\n"
      << "usage: tbots-trial [--lab FILE --grid FILE] [--param FILE] [--seeds N] [--first-seed S]\n"
      << "                   [--robots N] [--remove SLOT@CYCLE]... [--verbose] [--track SLOT]\n"
      << "                   [--track-every N] [--config FILE] [--map SLOT@CYCLE]... [--map-prefix PATH]\n"
      << "                   [--know-target] [--know-frame CYCLE] [--know-map] [--mirror x|y|xy]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tbots;
  std::string lab_path = std::string(TBOTS_SOURCE_CONFIG_DIR) + "/labs/tbots-default-lab.xml";
  std::string grid_path = std::string(TBOTS_SOURCE_CONFIG_DIR) + "/labs/tbots-default-grid.xml";
  int seeds = 5;
  long first_seed = 1;
  int robots = 5;
  bool verbose = false;
  bool know_target = false;
  bool know_map = false;
  std::optional<Tick> know_frame;
  int track = 0;
  int track_every = 25;
  std::string config_path;
  std::string param_path;
  std::vector<match::InProcessOptions::Removal> removals;
  std::vector<match::InProcessOptions::Removal> maps;  // SLOT@CYCLE like a removal
  std::string map_prefix = "map";
  std::optional<MirrorAxes> mirror;
  std::string mirror_text;
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view option = args[i];
    if (option == "--verbose") {
      verbose = true;
      continue;
    }
    if (option == "--know-target") {
      know_target = true;
      continue;
    }
    if (option == "--know-map") {
      know_map = true;
      continue;
    }
    if (i + 1 >= args.size()) return usage("missing value after " + std::string(option));
    const std::string value(args[++i]);
    const auto number = [&](long long lo, long long hi) { return parse_int(value, lo, hi); };
    std::optional<long long> n;
    if (option == "--lab") lab_path = value;
    else if (option == "--grid") grid_path = value;
    else if (option == "--param") param_path = value;
    else if (option == "--config") config_path = value;
    else if (option == "--seeds" && (n = number(1, 1000000))) seeds = static_cast<int>(*n);
    else if (option == "--first-seed" && (n = number(0, 1LL << 62))) first_seed = static_cast<long>(*n);
    else if (option == "--robots" && (n = number(1, 9))) robots = static_cast<int>(*n);
    else if (option == "--track" && (n = number(0, 9))) track = static_cast<int>(*n);
    else if (option == "--track-every" && (n = number(1, 1000000))) track_every = static_cast<int>(*n);
    else if (option == "--know-frame" && (n = number(0, 1000000))) know_frame = static_cast<Tick>(*n);
    else if (option == "--map-prefix") map_prefix = value;
    else if (option == "--mirror") {
      if (!(mirror = parse_mirror_axes(value))) return usage("--mirror wants x, y or xy, got '" + value + "'");
      mirror_text = " (mirrored " + value + ")";
    }
    else if (option == "--remove" || option == "--map") {
      const std::size_t at = value.find('@');
      const auto slot = at == std::string::npos ? std::nullopt : parse_int(value.substr(0, at), 1, 9);
      const auto cycle = at == std::string::npos ? std::nullopt : parse_int(value.substr(at + 1), 1, 1000000);
      if (!slot || !cycle) return usage(std::string(option) + " wants SLOT@CYCLE, got '" + value + "'");
      (option == "--map" ? maps : removals).push_back({static_cast<int>(*slot), static_cast<Tick>(*cycle)});
    } else if (option == "--seeds" || option == "--first-seed" || option == "--robots" || option == "--track" ||
               option == "--track-every" || option == "--know-frame") {
      return usage("bad number for " + std::string(option) + ": '" + value + "'");
    } else {
      return usage("unknown option " + std::string(option));
    }
  }
  const auto lab_file = protocol::load_lab(lab_path);
  const auto grid_file = protocol::load_grid(grid_path);
  if (!lab_file.ok() || !grid_file.ok()) {
    std::cerr << "tbots-trial: "
              << (!lab_file.ok() ? lab_file.error().message() : grid_file.error().message()) << "\n";
    return 2;
  }
  const Lab maze = mirror ? mirrored(*lab_file, *mirror) : *lab_file;
  const Grid start = mirror ? mirrored(*grid_file, *lab_file, *mirror) : *grid_file;
  const Lab* const lab = &maze;
  const Grid* const grid = &start;
  if (lab->targets.empty()) {
    // The cooperative rules (and the oracle) need target 0.
    std::cerr << "tbots-trial: " << lab_path << ": the lab has no Target\n";
    return 2;
  }
  SimParameters parameters;
  if (!param_path.empty()) {
    auto loaded = protocol::load_parameters(param_path, parameters);
    if (!loaded.ok()) {
      std::cerr << "tbots-trial: " << loaded.error().message() << "\n";
      return 2;
    }
    parameters = *loaded;
  }
  agent::AgentConfig base;
  if (!config_path.empty()) {
    auto loaded = agent::load_agent_config(config_path, base);
    if (!loaded.ok()) {
      std::cerr << "tbots-trial: " << loaded.error().message() << "\n";
      return 2;
    }
    base = *loaded;
  }
  robots = std::min<int>(robots, static_cast<int>(grid->positions.size()));
  for (const auto& m : maps) {
    if (m.slot > robots) return usage("--map " + std::to_string(m.slot) + "@" + std::to_string(m.at) + ": only " +
                                      std::to_string(robots) + " robots");
  }
  const auto bound = oracle::team_lower_bound(*lab, *grid, robots);
  std::cout << "maze " << lab->name << mirror_text << ": oracle team bound "
            << (bound.team_cycles ? std::to_string(*bound.team_cycles) : std::string("unreachable"))
            << " cycles\n";
  std::vector<long> last_arrivals;
  int successes = 0;
  long robots_in = 0;
  long collisions = 0;
  for (int k = 0; k < seeds; ++k) {
    const auto seed = static_cast<std::uint64_t>(first_seed + k);
    std::vector<agent::TeamBrain*> team;
    const auto factory = [&](int slot) {
      agent::AgentConfig config = base;
      config.own_slot = slot;
      config.team_size = robots;
      auto brain = std::make_unique<agent::TeamBrain>(config);
      team.push_back(brain.get());
      return std::unique_ptr<agent::Brain>(std::move(brain));
    };
    match::InProcessOptions options;
    options.robots = robots;
    options.seed = seed;
    options.removals = removals;
    bool map_failed = false;
    std::size_t maps_drawn = 0;
    const auto draw_maps = [&](const sim::World& world) {
      for (const auto& m : maps) {
        if (m.at != world.time()) continue;
        ++maps_drawn;
        const auto snapshot = match::map_snapshot(*team[static_cast<std::size_t>(m.slot - 1)], world, seed);
        const std::string path = map_prefix + "-s" + std::to_string(seed) + "-r" + std::to_string(m.slot) + "-t" +
                                 std::to_string(m.at) + ".svg";
        std::ofstream out(path, std::ios::binary);
        out << render::render_map_svg(*lab, snapshot);
        out.close();
        if (!out) {
          std::cerr << "tbots-trial: cannot write " << path << "\n";
          map_failed = true;
        }
      }
    };
    if (!maps.empty()) options.on_step = draw_maps;
    if (track > 0) {
      options.on_step = [&](const sim::World& world) {
        draw_maps(world);
        if (world.time() % track_every != 0 || !world.registered(track)) return;
        const auto st = world.status(track);
        const auto* brain = team.size() >= static_cast<std::size_t>(track) ? team[static_cast<std::size_t>(track - 1)] : nullptr;
        std::cout << "  t=" << world.time() << " robot " << track << " lab (" << st.pose.position.x << ", "
                  << st.pose.position.y << ", " << rad_to_deg(st.pose.heading_rad) << ") " << sim::to_string(st.state);
        double nearest = 1e9;  // the nearest teammate, centre to centre (true poses)
        for (int other = 1; other <= robots; ++other) {
          if (other != track && world.registered(other)) {
            nearest = std::min(nearest, norm(world.status(other).pose.position - st.pose.position));
          }
        }
        if (nearest < 1e9) std::cout << " mate at " << nearest;
        if (brain != nullptr) {
          // The robot's own pose estimate, made from the Measures it last answered: it describes the pose one
          // step before the true one printed first (with --track-every 1, the previous line's).
          if (brain->pose_filter().initialised()) {
            const auto est = brain->pose_filter().pose();
            std::cout << " est (" << est.position.x - world.gps_offset().x << ", "
                      << est.position.y - world.gps_offset().y << ", " << rad_to_deg(est.heading_rad) << ")";
          }
          std::cout << " mode " << behaviour::to_string(brain->mode()) << " bug " << navigation::to_string(brain->last_bug().mode)
                    << " " << navigation::to_string(brain->last_bug().status) << " goal lab ("
                    << brain->last_decision().goal.x - world.gps_offset().x << ", "
                    << brain->last_decision().goal.y - world.gps_offset().y << ") " << brain->last_decision().note << " | "
                    << brain->nav_reason();
          const auto& plan = brain->planner().last_plan();
          std::cout << " | plan " << navigation::to_string(plan.status) << " t=" << plan.tick << " len " << plan.length;
          if (!plan.points.empty()) {
            std::cout << " via";
            for (std::size_t i = 0; i < plan.points.size(); i += std::max<std::size_t>(1, plan.points.size() / 6)) {
              std::cout << " (" << plan.points[i].x - world.gps_offset().x << "," << plan.points[i].y - world.gps_offset().y << ")";
            }
          }
          // The frame's error: its offset estimate against the true GPS offset, and its own uncertainty.
          const Vec2 frame_error = brain->arena().offset_estimate() - world.gps_offset();
          const Vec2 frame_spread = brain->arena().offset_uncertainty();
          std::cout << " | frame error (" << frame_error.x << ", " << frame_error.y << ") uncertainty ("
                    << frame_spread.x << ", " << frame_spread.y << ")";
          const auto beacon = brain->team().beacon_estimate();
          if (beacon.ok()) {
            std::cout << " | beacon est lab (" << beacon->position.x - world.gps_offset().x << ", "
                      << beacon->position.y - world.gps_offset().y << ") spread " << beacon->spread << " rms "
                      << beacon->rms_residual << " lines " << beacon->lines;
          } else {
            std::cout << " | beacon est: " << beacon.error().what;
          }
        }
        std::cout << "\n";
      };
    }
    if (know_target) {
      // Told after every step, before the brains read its Measures: known before any robot moves.
      const auto inner = options.on_step;
      options.on_step = [&team, &lab, inner](const sim::World& world) {
        const Vec2 target = lab->targets[0].position + world.gps_offset();
        for (auto* brain : team) brain->give_target(target, world.time());
        if (inner) inner(world);
      };
    }
    if (know_frame) {
      // After the step, before the brains read its Measures (like the target above).
      const auto inner = options.on_step;
      const Tick from = *know_frame;
      options.on_step = [&team, from, inner](const sim::World& world) {
        if (world.time() >= from) {
          for (auto* brain : team) brain->give_frame(world.gps_offset());
        }
        if (inner) inner(world);
      };
    }
    if (know_map) {
      // Each brain once, on the first step after which its map is placed (it then reads the Measures).
      const auto inner = options.on_step;
      auto given = std::make_shared<std::vector<bool>>();  // per brain (the team is made in the match)
      options.on_step = [&team, &lab, given, inner](const sim::World& world) {
        const Vec2 offset = world.gps_offset();
        const auto is_wall = [&](Vec2 gps) {
          const Vec2 p = gps - offset;
          if (p.x < 0.0 || p.y < 0.0 || p.x > lab->width || p.y > lab->height) return true;
          return std::any_of(lab->walls.begin(), lab->walls.end(),
                             [&](const auto& w) { return point_in_polygon(p, w.corners); });
        };
        given->resize(team.size(), false);
        for (std::size_t i = 0; i < team.size(); ++i) {
          if (!(*given)[i]) (*given)[i] = team[i]->give_walls(is_wall);
        }
        if (inner) inner(world);
      };
    }
    const auto outcome = match::run_in_process_match(*lab, *grid, parameters, factory, options);
    if (map_failed) return 1;
    if (maps_drawn < maps.size()) {
      std::cerr << "tbots-trial: seed " << seed << ": " << maps.size() - maps_drawn
                << " map(s) not drawn: the match ended at cycle " << outcome.result.final_cycle << "\n";
    }
    const auto& r = outcome.result;
    int in = 0;
    long coll = 0;
    for (const auto& robot : r.robots) {
      in += robot.entered_target_cycle ? 1 : 0;
      coll += robot.collisions;
    }
    robots_in += in;
    collisions += coll;
    if (r.all_in_cycle) {
      ++successes;
      last_arrivals.push_back(*r.all_in_cycle);
    }
    std::cout << "seed " << seed << ": all in " << (r.all_in_cycle ? std::to_string(*r.all_in_cycle) : "-")
              << ", robots in " << in << "/" << robots << ", collisions " << coll << ", end " << r.end_reason
              << " at " << r.final_cycle << "\n";
    if (verbose) {
      for (auto* brain : team) {
        for (const auto& note : brain->take_notes()) {
          std::cout << "  robot " << brain->team().config().own_slot << " t=" << note.time << " " << note.text << "\n";
        }
        const int slot = brain->team().config().own_slot;
        const auto& truth = outcome.final_status[static_cast<std::size_t>(slot - 1)];
        const auto& filter = brain->pose_filter();
        std::cout << "  robot " << slot << " final mode " << behaviour::to_string(brain->mode()) << " state "
                  << sim::to_string(truth.state) << " at lab (" << truth.pose.position.x << ", "
                  << truth.pose.position.y << ")";
        if (filter.initialised()) {
          const Vec2 est = filter.pose().position - outcome.gps_offset;
          std::cout << " est (" << est.x << ", " << est.y << ")";
        }
        const auto target = behaviour::estimate_target(brain->team(), behaviour::BehaviourConfig{});
        if (target) {
          const Vec2 t = target->centre - outcome.gps_offset;
          std::cout << " target est (" << t.x << ", " << t.y << ")" << (target->from_beacon ? " beacon" : " fixes");
        }
        std::cout << "\n";
      }
    }
  }
  std::sort(last_arrivals.begin(), last_arrivals.end());
  std::cout << "summary: " << successes << "/" << seeds << " all in; mean robots in "
            << static_cast<double>(robots_in) / seeds << "; collisions per match "
            << static_cast<double>(collisions) / seeds;
  if (!last_arrivals.empty()) {
    const long median = last_arrivals[last_arrivals.size() / 2];
    std::cout << "; median last arrival " << median;
    if (bound.team_cycles) std::cout << " (" << static_cast<double>(median) / *bound.team_cycles << " x oracle)";
  }
  std::cout << "\n";
  return 0;
}
