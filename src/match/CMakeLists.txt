tbots_module(match SOURCES in_process_match.cpp map_snapshot.cpp
  DEPS tbots_core tbots_sim tbots_sim_server tbots_agent tbots_protocol tbots_render)
