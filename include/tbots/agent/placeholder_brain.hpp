#pragma once
// PLACEHOLDER brain, only until the go-to-point and team issues land: it lets tbot register, run the
// loop and be tested end to end. It holds both motors at 0, requests IRSensor0..3 every cycle and says
// nothing. Replace it, do not grow it.
#include <memory>

#include "tbots/agent/brain.hpp"

namespace tbots::agent {

/// The placeholder brain described above.
std::unique_ptr<Brain> make_placeholder_brain();

}  // namespace tbots::agent
