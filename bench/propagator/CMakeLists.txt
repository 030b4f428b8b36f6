# The CIEM flume benchmark of issue 3 (stage one): full run, cost per
# cell-layer-step, scaling with cells and layers, hydrostatic vs non-hydrostatic.
hycoast_add_bench(bench_propagator_ciem SOURCES bench_ciem.cpp LIBRARIES hycoast_propagator)
