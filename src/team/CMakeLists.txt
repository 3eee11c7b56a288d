# Placeholder until the module has sources.
tbots_module(team DEPS tbots_core)
