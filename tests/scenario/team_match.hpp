#pragma once
// What the scenario tests share: the shipped config/tbot.conf, a team of TeamBrains made from one
// AgentConfig, and the paths of the official mazes under ../shared/labs (a test that needs one skips when it
// is missing).
#include <memory>
#include <string>
#include <vector>

#include "tbots/agent/agent_config_file.hpp"
#include "tbots/agent/team_brain.hpp"
#include "tbots/match/in_process_match.hpp"

namespace tbots::scenario {

/// config/tbot.conf over the built-in defaults.
inline Result<agent::AgentConfig> shipped_config() {
  return agent::load_agent_config(std::string(TBOTS_CONFIG_DIR) + "/tbot.conf", agent::AgentConfig{});
}

/// Every robot a TeamBrain with `config` and its own slot; each one made is appended to `made` if given (the
/// match owns them: valid while its outcome's brains live).
inline match::BrainFactory team_of(const agent::AgentConfig& config,
                                   std::vector<agent::TeamBrain*>* made = nullptr) {
  return [config, made](int slot) -> std::unique_ptr<agent::Brain> {
    agent::AgentConfig c = config;
    c.own_slot = slot;
    auto brain = std::make_unique<agent::TeamBrain>(c);
    if (made != nullptr) made->push_back(brain.get());
    return brain;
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
