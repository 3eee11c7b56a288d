# Placeholder until the module has sources.
tbots_module(agent DEPS tbots_core)
