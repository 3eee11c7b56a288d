# tbots-sim: the headless CiberMouse simulator server (target and file name tbots-sim; "tbots_sim" is the
# simulator core library).
add_executable(tbots-sim main.cpp)
target_link_libraries(tbots-sim PRIVATE tbots_sim_server)
# Fallback location of config/ when it is not found next to the executable (TBOTS_CONFIG_DIR overrides both).
target_compile_definitions(tbots-sim PRIVATE TBOTS_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
