# Backends of the SPH step (label gpu): the same cases on every backend present,
# cpu against cuda; the cuda runs skip where the build or the machine has none.
if(NOT TARGET hycoast_sph)
  return()
endif()
hycoast_add_gtest(test_gpu_backend LABELS gpu
  SOURCES test_gpu_backend.cpp LIBRARIES hycoast_sph TIMEOUT 300)
add_dependencies(test_gpu_backend sph_nearshore)
