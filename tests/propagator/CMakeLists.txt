# Tests of the wave propagator (label: propagator; against data also: validation).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/waves/CMakeLists.txt)
  add_subdirectory(waves)
endif()
