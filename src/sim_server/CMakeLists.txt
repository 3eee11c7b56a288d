# Placeholder until the module has sources.
tbots_module(sim_server DEPS tbots_core)
