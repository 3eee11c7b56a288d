# Placeholder until the module has sources.
tbots_module(protocol DEPS tbots_core)
