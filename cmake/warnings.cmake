# Project-wide compile flags: the warning set of DESIGN.md, no FMA contraction (determinism), sanitizers.
add_library(tbots_flags INTERFACE)
target_compile_options(tbots_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wswitch-enum
  -ffp-contract=off)
if(TBOTS_WERROR)
  target_compile_options(tbots_flags INTERFACE -Werror)
endif()
# Assertions stay on in every build type: they are the bug channel (DESIGN.md).
target_compile_options(tbots_flags INTERFACE -UNDEBUG)
if(TBOTS_SANITIZE)
  target_compile_options(tbots_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                               -fno-omit-frame-pointer)
  target_link_options(tbots_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
# Fuzz build (clang): every module gets libFuzzer's coverage hooks but not its main(); the fuzz executables
# add -fsanitize=fuzzer themselves (fuzz/CMakeLists.txt). The sanitizers are on as well: a fuzz run is only
# as good as the errors it can see.
if(TBOTS_FUZZ)
  target_compile_options(tbots_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                               -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(tbots_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# tbots_module(NAME SOURCES... DEPS ...): one library per module, public headers in include/.
function(tbots_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  if(M_SOURCES)
    add_library(tbots_${name} STATIC ${M_SOURCES})
    target_include_directories(tbots_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(tbots_${name} PUBLIC tbots_flags ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  else()
    add_library(tbots_${name} INTERFACE)
    target_include_directories(tbots_${name} INTERFACE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(tbots_${name} INTERFACE tbots_flags ${M_DEPS})
  endif()
endfunction()

# tbots_test(NAME LABEL SOURCES... DEPS ...): one GoogleTest executable, registered with a CTest label.
function(tbots_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE tbots_flags ${T_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TBOTS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    TBOTS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()
