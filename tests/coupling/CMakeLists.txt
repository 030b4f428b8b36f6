# Tests of the coupling (issue 5): the moving boundary on synthetic boundary
# data, then the hybrid flat flume against the propagator's full-flume run.
if(NOT TARGET hycoast_sph)
  message(STATUS "tests/coupling: waiting for the hycoast_sph library target")
  return()
endif()
hycoast_add_gtest(coupling_moving_boundary_tests
  LABELS coupling
  SOURCES test_moving_boundary.cpp
  LIBRARIES hycoast_sph
  TIMEOUT 60)
