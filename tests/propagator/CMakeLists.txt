# Tests of the wave propagator (label: propagator; against data also: validation).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/waves/CMakeLists.txt)
  add_subdirectory(waves)
endif()

hycoast_add_gtest(test_propagator_theory LABELS propagator
  SOURCES test_dispersion.cpp test_conservation.cpp
  LIBRARIES hycoast_propagator TIMEOUT 120)

hycoast_add_gtest(test_propagator_validation LABELS propagator validation
  SOURCES test_validation.cpp
  LIBRARIES hycoast_propagator TIMEOUT 180)

hycoast_add_gtest(test_propagator_breaking_runup LABELS propagator robustness validation
  SOURCES test_breaking_runup.cpp
  LIBRARIES hycoast_propagator TIMEOUT 120)

hycoast_add_gtest(test_propagator_flume LABELS propagator
  SOURCES test_flume_runs.cpp
  LIBRARIES hycoast_propagator TIMEOUT 180)

hycoast_add_gtest(test_propagator_cli LABELS propagator robustness
  SOURCES test_cli.cpp TIMEOUT 120)
add_dependencies(test_propagator_cli wave_propagator)
