// The in-process match registers each robot with its brain's IR mounting (Brain::ir_mounting_deg), as the
// agent does over the wire: a sensor mounted at +90 degrees reads a wall straight to the robot's left.
#include <gtest/gtest.h>

#include <optional>

#include "tbots/agent/brain.hpp"
#include "tbots/match/in_process_match.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace tbots {
namespace {

/// Stands still, asks for IR sensor 1 every cycle and keeps its last value.
class LeftSensorBrain final : public agent::Brain {
 public:
  explicit LeftSensorBrain(agent::IrMountingDeg mounting) : mounting_(mounting) {}
  void start(const SimParameters& /*parameters*/) override {}
  protocol::Actions step(const protocol::Measures& m) override {
    if (m.ir[1]) left = m.ir[1];
    protocol::Actions actions;
    actions.left_motor = 0.0;
    actions.right_motor = 0.0;
    actions.sensor_requests = {"IRSensor1"};
    return actions;
  }
  void between_cycles() override {}
  [[nodiscard]] agent::IrMountingDeg ir_mounting_deg() const override { return mounting_; }
  std::optional<double> left;

 private:
  agent::IrMountingDeg mounting_;
};

std::optional<double> left_reading(agent::IrMountingDeg mounting) {
  // A 1 x 0.5 wall whose face is 1 unit north of the robot's centre, the robot facing east.
  const auto lab = protocol::parse_lab(
      "<Lab Name=\"m\" Width=\"10\" Height=\"10\"><Beacon X=\"9\" Y=\"9\" Height=\"2\"/>"
      "<Target X=\"9\" Y=\"9\" Radius=\"1\"/><Wall Height=\"1\"><Corner X=\"4.5\" Y=\"6\"/>"
      "<Corner X=\"5.5\" Y=\"6\"/><Corner X=\"5.5\" Y=\"6.5\"/><Corner X=\"4.5\" Y=\"6.5\"/></Wall></Lab>",
      "m.xml");
  const auto grid = protocol::parse_grid("<Grid><Position X=\"5\" Y=\"5\" Dir=\"0\"/></Grid>", "g.xml");
  EXPECT_TRUE(lab.ok() && grid.ok());
  if (!lab.ok() || !grid.ok()) return std::nullopt;
  SimParameters parameters;
  parameters.obstacle_noise = 0.0;
  match::InProcessOptions options;
  options.robots = 1;
  options.max_cycles = 5;
  auto outcome = match::run_in_process_match(
      *lab, *grid, parameters, [&](int) { return std::make_unique<LeftSensorBrain>(mounting); }, options);
  return dynamic_cast<LeftSensorBrain&>(*outcome.brains.front()).left;
}

TEST(IrMounting, TheInProcessMatchRegistersTheBrainsMounting) {
  // Mounted at +90: the sensor sits 0.5 left of the centre, the wall face 0.5 beyond it (1 / 0.5).
  EXPECT_EQ(left_reading({0.0, 90.0, -90.0, 180.0}), std::optional<double>(2.0));
  // The official +60: the sensor at (0.25, 0.43) from the centre, its cone's 90-degree ray 0.57 from the face
  // (1 / 0.567 = 1.76, rounded to 0.1).
  EXPECT_EQ(left_reading(agent::OfficialIrMountingDeg), std::optional<double>(1.8));
}

}  // namespace
}  // namespace tbots
