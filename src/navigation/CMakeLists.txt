# Placeholder until the module has sources.
tbots_module(navigation DEPS tbots_core)
