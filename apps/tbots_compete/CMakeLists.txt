# tbots-compete: competition runs (mazes x seeds as real processes, in parallel) and their summaries.
# The logic is a library so tests/compete can test it; main.cpp only wires options, threads and output.
add_library(tbots_compete_lib STATIC
  tbots_compete/options.cpp
  tbots_compete/pairing.cpp
  tbots_compete/process.cpp
  tbots_compete/runner.cpp
  tbots_compete/stats.cpp
  tbots_compete/summary.cpp)
target_include_directories(tbots_compete_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tbots_compete_lib PUBLIC tbots_flags tbots_core tbots_render tbots_protocol)

add_executable(tbots-compete main.cpp)
target_link_libraries(tbots-compete PRIVATE tbots_compete_lib tbots_oracle Threads::Threads)
