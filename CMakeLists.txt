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
option(TBOTS_STATIC_MATCH_EXECUTABLES "Link tbot and tbots-sim statically (ignored with TBOTS_SANITIZE)" ON)

# libFuzzer ships with clang only; fail here rather than with an obscure link error later.
if(TBOTS_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TBOTS_FUZZ=ON needs clang (libFuzzer), but the C++ compiler is "
                      "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}. Configure a fresh build folder "
                      "with CXX=clang++-14 or -DCMAKE_CXX_COMPILER=clang++-14 (as scripts/fuzz does).")
endif()

include(cmake/warnings.cmake)

find_package(Boost 1.74 REQUIRED)
find_package(pugixml REQUIRED)
# pugixml as an archive where the package has one (Debian's does), so that the match executables can be
# linked statically (apps/CMakeLists.txt).
if(TARGET pugixml::static)
  set(TBOTS_PUGIXML pugixml::static)
else()
  set(TBOTS_PUGIXML pugixml::pugixml)
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Modules, in dependency order (each src/<module>/CMakeLists.txt defines the library tbots_<module>).
set(TBOTS_MODULES core protocol net sim oracle navigation team behaviour agent agent_loop sim_server match render)

if(TBOTS_FUZZ)
  # A fuzz build is only for the fuzz targets: the tests, tools and benchmarks are the gcc build's job, and
  # compiling them instrumented would double the build time for nothing. Modules are out of "all" so that
  # only the ones a fuzz target links get built.
  foreach(module IN LISTS TBOTS_MODULES)
    add_subdirectory(src/${module} EXCLUDE_FROM_ALL)
  endforeach()
  add_subdirectory(fuzz)
else()
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)

  foreach(module IN LISTS TBOTS_MODULES)
    add_subdirectory(src/${module})
  endforeach()

  add_subdirectory(apps)
  add_subdirectory(tests)
  if(TBOTS_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
  endif()
endif()
