#pragma once
// The finite state machine of operational modes: one pure transition function (transitions.hpp), modes as
// objects with enter / step / exit, every transition recorded with its cycle and reason.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tbots/behaviour/mode.hpp"
#include "tbots/behaviour/transitions.hpp"

namespace tbots::behaviour {

struct TransitionRecord {
  Tick time = 0;
  Mode from = Mode::Quest;
  Mode to = Mode::Quest;
  std::string reason;
};

class ModeMachine {
 public:
  /// Precondition: config.validate() is ok; own_slot >= 1.
  ModeMachine(const BehaviourConfig& config, int own_slot);

  /// One cycle: evaluate the transition function (possibly several hops, at most one per mode), then step
  /// the current mode.
  Decision step(const Perception& p);

  [[nodiscard]] Mode mode() const { return mode_; }
  /// Every transition so far, oldest first.
  [[nodiscard]] const std::vector<TransitionRecord>& transitions() const { return log_; }

 private:
  /// deep: deep_inside(p), computed once per step.
  [[nodiscard]] TransitionFacts facts(const Perception& p, bool deep) const;
  /// On the ground near the estimated centre or on a ring spot: where finishing leaves room for the rest.
  [[nodiscard]] bool deep_inside(const Perception& p) const;
  ModeBehaviour& current() { return *modes_[static_cast<std::size_t>(mode_)]; }

  BehaviourConfig config_;
  std::array<std::unique_ptr<ModeBehaviour>, team::TeamModeCount> modes_;
  Mode mode_ = Mode::Quest;
  bool entered_ = false;
  Tick beacon_gave_up_at_ = -1000000;
  Tick ground_gave_up_at_ = -1000000;
  std::vector<TransitionRecord> log_;
  std::optional<Tick> shallow_since_;  ///< on the ground but not deep_inside() in every reading since
};

}  // namespace tbots::behaviour
