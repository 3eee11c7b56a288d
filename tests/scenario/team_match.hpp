#pragma once
// What the scenario tests share: the shipped config/tbot.conf, a team of TeamBrains made from one
// AgentConfig, and the paths of the official mazes under ../shared/labs (a test that needs one skips when it
// is missing).
#include <string>

#include "tbots/agent/agent_config_file.hpp"
#include "tbots/agent/team_brain.hpp"
#include "tbots/match/in_process_match.hpp"

namespace tbots::scenario {

/// config/tbot.conf over the built-in defaults.
inline Result<agent::AgentConfig> shipped_config() {
  return agent::load_agent_config(std::string(TBOTS_CONFIG_DIR) + "/tbot.conf", agent::AgentConfig{});
}

/// Every robot a TeamBrain with `config` and its own slot.
inline match::BrainFactory team_of(const agent::AgentConfig& config) {
  return [config](int slot) {
    agent::AgentConfig c = config;
    c.own_slot = slot;
    return agent::make_team_brain(c);
  };
}

/// A file under ../shared/labs, e.g. "CiberRato2013/Ciber2013-m1-lab.xml".
inline std::string shared_lab(const std::string& relative) {
  return std::string(TBOTS_SHARED_DIR) + "/labs/" + relative;
}

/// A file under config/labs (the project's own mazes), e.g. "tbots-default-lab.xml".
inline std::string project_lab(const std::string& relative) {
  return std::string(TBOTS_CONFIG_DIR) + "/labs/" + relative;
}

}  // namespace tbots::scenario
