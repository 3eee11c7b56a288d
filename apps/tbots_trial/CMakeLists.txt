# tbots-trial: in-process matches of the team (no sockets) over seeds, for quick checks and tuning.
add_executable(tbots-trial main.cpp)
target_link_libraries(tbots-trial PRIVATE tbots_match tbots_agent tbots_protocol tbots_oracle tbots_render)
target_compile_definitions(tbots-trial PRIVATE TBOTS_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
