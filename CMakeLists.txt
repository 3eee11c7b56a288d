cmake_minimum_required(VERSION 3.25)
project(tbots VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TBOTS_WERROR "Treat warnings as errors (on in CI)" OFF)
option(TBOTS_SANITIZE "Build with address + undefined sanitizers" OFF)
option(TBOTS_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TBOTS_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(cmake/warnings.cmake)

find_package(Boost 1.74 REQUIRED)
find_package(pugixml REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

# Modules, in dependency order (each src/<module>/CMakeLists.txt defines the library tbots_<module>).
set(TBOTS_MODULES core protocol net sim oracle navigation team behaviour agent agent_loop sim_server match render)
foreach(module IN LISTS TBOTS_MODULES)
  add_subdirectory(src/${module})
endforeach()

add_subdirectory(apps)
add_subdirectory(tests)
if(TBOTS_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
