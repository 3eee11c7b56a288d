# Placeholder until the module has sources.
tbots_module(agent_loop DEPS tbots_core)
