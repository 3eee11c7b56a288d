# The agent's I/O loop (Link + codec + Brain) and the tbot command-line parser.
tbots_module(agent_loop
  SOURCES log.cpp tbot_options.cpp scheduling.cpp agent_loop.cpp
  DEPS tbots_core tbots_net tbots_protocol tbots_agent)
