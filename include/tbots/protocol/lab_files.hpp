#pragma once
// Lab, Grid and Parameters files (PROTOCOL.md 8.1-8.3), read strictly: every Error says
// "file:line: Element/Child@Attribute: why" (e.g. "labs/x.xml:12: Wall/Corner@X: not a number: 'a'").
// Where the official simulator reads a bad number as 0, drops a bad wall or ignores an unknown name, these
// loaders give an Error instead. Official defaults are kept for absent attributes: Lab Name "NO NAMED LAB",
// Width/Height 16, Beacon Height 0, Target Radius 2, Wall Height 4, Corner X/Y 0, Position Dir 0.
#include <string>
#include <string_view>

#include "tbots/core/lab.hpp"
#include "tbots/core/result.hpp"
#include "tbots/core/sim_parameters.hpp"

namespace tbots::protocol {

/// A Lab document: Beacon, Target, Wall/Corner and [CUR] Row/Pattern elements. Walls come out
/// counter-clockwise (a clockwise wall is reversed, as the official loader does); a wall with fewer than 3
/// corners or whose turns do not add up to +-2 pi is an Error (the official loader drops it with a console
/// message). file_name is only used in messages.
Result<Lab> parse_lab(std::string_view text, std::string_view file_name);
/// parse_lab of a file; "cannot open FILE" if it cannot be read.
Result<Lab> load_lab(const std::string& path);

/// A Grid document: one Position X Y [Dir] per robot slot, at least one.
Result<Grid> parse_grid(std::string_view text, std::string_view file_name);
/// parse_grid of a file.
Result<Grid> load_grid(const std::string& path);

/// A Parameters document: any subset of the attributes overlays base, with the official reader's spellings
/// (NRequestsPerCycle, collisionLatency; CollisionLatency also accepted), On/Off booleans (exactly; other
/// values are an Error), plus our extensions Rules="Cooperative|Competitive", BeaconRange, MessageLoss,
/// MessageLatency, MessageBytesPerCycle. Lab/Grid set the paths only (nothing is loaded). ShowActions
/// (True/False) and NBeacons, which the official reader ignores, are accepted and stored. An unknown attribute
/// is an Error (RequestsPerCycle gets a hint: the official reader silently ignores it). The result is
/// validate()d; its errors name the attribute ("p.xml:1: Parameters@MessageLoss: must be in [0, 1]").
Result<SimParameters> parse_parameters(std::string_view text, std::string_view file_name,
                                       const SimParameters& base);
/// parse_parameters of a file.
Result<SimParameters> load_parameters(const std::string& path, const SimParameters& base);

}  // namespace tbots::protocol
