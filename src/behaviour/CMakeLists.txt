# Placeholder until the module has sources.
tbots_module(behaviour DEPS tbots_core)
