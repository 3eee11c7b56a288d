#include "tbots/core/network_faults.hpp"

#include <string>

namespace tbots {
namespace {

// False for NaN.
bool probability(double p) {
  return p >= 0.0 && p <= 1.0;
}

}  // namespace

bool NetworkFaults::any() const {
  return measures_loss > 0.0 || measures_duplicate > 0.0 || actions_loss > 0.0 || actions_duplicate > 0.0 ||
         actions_delay > 0;
}

Status NetworkFaults::validate() const {
  if (!probability(measures_loss)) return Error{"MeasuresLoss", "must be in [0, 1]"};
  if (!probability(measures_duplicate)) return Error{"MeasuresDuplicate", "must be in [0, 1]"};
  if (!probability(actions_loss)) return Error{"ActionsLoss", "must be in [0, 1]"};
  if (!probability(actions_duplicate)) return Error{"ActionsDuplicate", "must be in [0, 1]"};
  if (actions_delay < 0 || actions_delay > MaxActionsDelay) {
    return Error{"ActionsDelay", "must be in [0, " + std::to_string(MaxActionsDelay) + "]"};
  }
  return ok_status();
}

}  // namespace tbots
