# Benchmarks: each prints a table on stdout and writes its results (CSV/Markdown)
# into the build tree's bench/ folder; bench/RESULTS.md records them with the
# card, commit and command. Built by default, run by `make bench`, never part
# of `make test`.
#
# hycoast_add_bench(NAME SOURCES s1 [s2...] [LIBRARIES ...] [ARGS ...])
add_custom_target(bench)
function(hycoast_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE hycoast_format ${ARG_LIBRARIES})
  add_custom_target(run_${name}
    COMMAND $<TARGET_FILE:${name}> ${ARG_ARGS}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/bench
    DEPENDS ${name} USES_TERMINAL)
  add_dependencies(bench run_${name})
endfunction()

foreach(area format propagator sph)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
