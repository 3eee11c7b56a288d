#pragma once
// The Parameters element, shared by the Reply (PROTOCOL.md 1.4) and the --param file (8.3).
#include <pugixml.hpp>
#include <string>

#include "protocol/xml_access.hpp"
#include "tbots/core/sim_parameters.hpp"

namespace tbots::protocol::detail {

enum class ParametersDialect {
  Reply,  ///< every attribute the official simulator writes is required (BeaconSensor, CompassSensor, Lab,
          ///< Grid optional); unknown attributes ignored; CollisionLatency spelled with a capital C
  File,   ///< any subset overlays the input; official parse spellings (collisionLatency, also
          ///< CollisionLatency) plus our extensions; unknown attributes are an Error
};

/// Reads the attributes of a Parameters element into p (typed: a bad value is an Error naming it).
/// Does not call validate().
Status read_parameters(pugi::xml_node node, ParametersDialect dialect, const Locator& locator,
                       SimParameters& p);

/// The official Parameters text, byte for byte: "<Parameters SimTime=...\n/>\n" (no leading tab).
std::string write_parameters(const SimParameters& p);

}  // namespace tbots::protocol::detail
