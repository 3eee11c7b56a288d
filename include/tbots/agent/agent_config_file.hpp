#pragma once
// The agent's config file (config/tbot.conf): "key = value" lines, '#' comments. Every key overrides one
// field of AgentConfig; unknown keys and bad values are errors naming file:line and the key.
#include <string>
#include <string_view>

#include "tbots/agent/team_brain.hpp"
#include "tbots/core/result.hpp"

namespace tbots::agent {

/// Applies the settings in `text` onto `base` (then validates). file_name is used in error messages.
Result<AgentConfig> parse_agent_config(std::string_view text, std::string_view file_name, const AgentConfig& base);

/// Reads the file and parses it; "cannot open PATH" if it cannot be read.
Result<AgentConfig> load_agent_config(const std::string& path, const AgentConfig& base);

}  // namespace tbots::agent
