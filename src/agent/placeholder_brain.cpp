#include "tbots/agent/placeholder_brain.hpp"

namespace tbots::agent {

namespace {

class PlaceholderBrain final : public Brain {
 public:
  void start(const SimParameters& /*parameters*/) override {}

  protocol::Actions step(const protocol::Measures& /*measures*/) override {
    protocol::Actions actions;
    actions.left_motor = 0.0;
    actions.right_motor = 0.0;
    // Four requests = the V22 per-cycle limit (NRequestsPerCycle 4).
    actions.sensor_requests = {"IRSensor0", "IRSensor1", "IRSensor2", "IRSensor3"};
    return actions;
  }

  void between_cycles() override {}
  [[nodiscard]] IrMountingDeg ir_mounting_deg() const override { return OfficialIrMountingDeg; }
};

}  // namespace

std::unique_ptr<Brain> make_placeholder_brain() {
  return std::make_unique<PlaceholderBrain>();
}

}  // namespace tbots::agent
