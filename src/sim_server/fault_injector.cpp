#include "sim_server/fault_injector.hpp"

#include <cassert>

namespace tbots::sim_server::detail {

FaultInjector::FaultInjector(const NetworkFaults& faults, std::uint64_t run_seed)
    : faults_(faults), run_seed_(run_seed) {
  assert(faults_.validate().ok() && "FaultInjector: invalid NetworkFaults");
}

Rng& FaultInjector::stream(std::map<int, Rng>& streams, std::string_view purpose, int slot) {
  auto it = streams.find(slot);
  if (it == streams.end()) {
    it = streams.emplace(slot, Rng::derive(run_seed_, purpose, static_cast<std::uint64_t>(slot))).first;
  }
  return it->second;
}

int FaultInjector::measures_copies(int slot) {
  if (faults_.measures_loss <= 0.0 && faults_.measures_duplicate <= 0.0) return 1;
  Rng& rng = stream(measures_streams_, "net-measures", slot);
  if (faults_.measures_loss > 0.0 && rng.bernoulli(faults_.measures_loss)) return 0;
  if (faults_.measures_duplicate > 0.0 && rng.bernoulli(faults_.measures_duplicate)) return 2;
  return 1;
}

ActionsFate FaultInjector::actions_fate(int slot) {
  ActionsFate fate;
  fate.delay_cycles = faults_.actions_delay;
  if (faults_.actions_loss <= 0.0 && faults_.actions_duplicate <= 0.0) return fate;
  Rng& rng = stream(actions_streams_, "net-actions", slot);
  if (faults_.actions_loss > 0.0 && rng.bernoulli(faults_.actions_loss)) {
    fate.dropped = true;
    return fate;
  }
  fate.duplicated = faults_.actions_duplicate > 0.0 && rng.bernoulli(faults_.actions_duplicate);
  return fate;
}

}  // namespace tbots::sim_server::detail
