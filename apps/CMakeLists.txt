# One folder per executable; each holds main.cpp and its CMakeLists.txt.
file(GLOB app_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS app_dirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# tbot and tbots-sim are the six processes of a match, each running a few microseconds per cycle: linked
# statically (no dynamic loader at start, no PLT/GOT indirections) a lock-step match takes ~9 % less wall
# time (docs/simulator.md, Performance). The sanitizers need the dynamic runtime. glibc warns that a static
# getaddrinfo needs the shared NSS libraries of the same glibc at run time: the executables run where they
# were built.
if(TBOTS_STATIC_MATCH_EXECUTABLES AND NOT TBOTS_SANITIZE AND TBOTS_PUGIXML STREQUAL "pugixml::static")
  foreach(exe IN ITEMS tbot tbots-sim)
    target_link_options(${exe} PRIVATE -static)
  endforeach()
endif()
