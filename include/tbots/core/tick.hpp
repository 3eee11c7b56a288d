#pragma once
#include <cstdint>

namespace tbots {

/// Simulation cycle count (Measures Time). The agent's clock is the simulator's.
using Tick = std::int64_t;

}  // namespace tbots
