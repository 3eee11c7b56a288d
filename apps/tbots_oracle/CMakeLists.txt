# tbots-oracle: the oracle lower bound of a maze (per robot and for the team).
add_executable(tbots-oracle main.cpp)
target_link_libraries(tbots-oracle PRIVATE tbots_oracle tbots_protocol)
