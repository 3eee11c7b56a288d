# Placeholder until the module has sources.
tbots_module(sim DEPS tbots_core)
