# tbot: one robot agent (placeholder brain until the go-to-point and team issues land).
add_executable(tbot main.cpp)
target_link_libraries(tbot PRIVATE tbots_agent_loop tbots_net tbots_agent)
