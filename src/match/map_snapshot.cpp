#include "tbots/match/map_snapshot.hpp"

#include "tbots/core/angles.hpp"

namespace tbots::match {
namespace {

render::MapCell map_cell(navigation::CellState s) {
  switch (s) {
    case navigation::CellState::Unknown:
      return render::MapCell::Unknown;
    case navigation::CellState::Free:
      return render::MapCell::Free;
    case navigation::CellState::Occupied:
      return render::MapCell::Occupied;
  }
  return render::MapCell::Unknown;
}

render::MapRobot robot_of(const sim::World& world, int slot) {
  const sim::RobotStatus s = world.status(slot);
  return {slot, s.pose.position, rad_to_deg(s.pose.heading_rad)};
}

}  // namespace

render::MapSnapshot map_snapshot(const agent::TeamBrain& brain, const sim::World& world,
                                 std::optional<std::uint64_t> seed) {
  const Vec2 offset = world.gps_offset();
  const int slot = brain.team().config().own_slot;
  render::MapSnapshot m;
  m.time = world.time();
  m.seed = seed;
  if (world.registered(slot)) m.robot = robot_of(world, slot);
  for (int other = 1; other <= world.slot_count(); ++other) {
    if (other != slot && world.registered(other)) m.teammates.push_back(robot_of(world, other));
  }
  if (brain.pose_filter().initialised()) m.estimated = brain.pose_filter().pose().position - offset;
  const navigation::OccupancyGrid& grid = brain.grid();
  if (grid.initialised()) {
    m.origin = grid.origin() - offset;
    m.cell_size = grid.resolution();
    m.width = grid.width();
    m.height = grid.height();
    m.cells.reserve(static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height));
    for (int y = 0; y < m.height; ++y) {
      for (int x = 0; x < m.width; ++x) m.cells.push_back(map_cell(grid.state({x, y})));
    }
  }
  const navigation::Plan& plan = brain.planner().last_plan();
  for (const Vec2 p : plan.points) m.plan.push_back(p - offset);
  const behaviour::Decision& d = brain.last_decision();
  if (d.motion != behaviour::Motion::Stop) m.goal = d.goal - offset;
  m.note = std::string("mode ") + behaviour::to_string(brain.mode()) + ", plan " +
           navigation::to_string(plan.status) + " made at cycle " + std::to_string(plan.tick) + ", " +
           brain.nav_reason();
  return m;
}

}  // namespace tbots::match
