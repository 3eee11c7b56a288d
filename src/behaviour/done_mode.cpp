// DONE: the simulator switched ReturningLed on, so every robot is inside: stop together and finish (EndLed).
// Also entered from inside the area when a teammate is taken as gone (absent_teammates.hpp).
// Mazes with a home area would reward going home too; the mission here is occupying the target area.
#include "tbots/behaviour/modes.hpp"

namespace tbots::behaviour {
namespace {

class DoneMode final : public ModeBehaviour {
 public:
  void enter(const Perception& /*p*/) override {}
  void exit(const Perception& /*p*/) override {}
  [[nodiscard]] std::optional<std::string> gave_up() const override { return std::nullopt; }
  Decision step(const Perception& /*p*/) override {
    Decision d;
    d.visiting_led = true;
    d.end_led = true;
    d.note = "the team is in: stop together";
    return d;
  }
};

}  // namespace

std::unique_ptr<ModeBehaviour> make_done_mode() { return std::make_unique<DoneMode>(); }

}  // namespace tbots::behaviour
