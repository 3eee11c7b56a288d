# libFuzzer targets (TBOTS_FUZZ=ON, clang only): one executable per decoder family. scripts/fuzz builds and
# runs them on a copy of tests/fuzz/corpus/<target>/ with the dictionary <target>.dict beside the source.
function(tbots_fuzz_target name)
  cmake_parse_arguments(F "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE tbots_flags ${F_DEPS})
  # The modules carry fuzzer-no-link (cmake/warnings.cmake); the executables get libFuzzer's main().
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
endfunction()

tbots_fuzz_target(measures_fuzz DEPS tbots_protocol)
tbots_fuzz_target(actions_fuzz DEPS tbots_protocol)
tbots_fuzz_target(team_message_fuzz DEPS tbots_team tbots_protocol)
tbots_fuzz_target(lab_files_fuzz DEPS tbots_protocol)
