# Placeholder until the module has sources.
tbots_module(net DEPS tbots_core)
