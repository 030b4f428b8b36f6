# Benchmarks of the SPH solver (bench/RESULTS.md records them).
if(NOT TARGET hycoast_sph)
  return()
endif()
# The step on every backend present (cpu OpenMP, cuda), 1e4..4e6 particles.
hycoast_add_bench(bench_sph_backends SOURCES bench_sph_backends.cpp LIBRARIES hycoast_sph
  ARGS --sizes 1e4 3e4 1e5 --backends cpu cuda)
# The CPU step: interactions/s, ns per particle-step and OpenMP efficiency, 1e4..1e6.
hycoast_add_bench(bench_sph_cpu SOURCES bench_sph_cpu.cpp LIBRARIES hycoast_sph ARGS --sizes 1e4 1e5 1e6)
