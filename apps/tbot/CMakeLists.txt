# tbot: one robot agent of the t-bots team (TeamBrain).
add_executable(tbot main.cpp)
target_link_libraries(tbot PRIVATE tbots_agent_loop tbots_net tbots_agent)
