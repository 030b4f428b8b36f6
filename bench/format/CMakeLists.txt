# Boundary-file I/O: write and read 1 GB through the hycoast format against a
# raw write()/read() of the same bytes (the disk's own speed).
hycoast_add_bench(bench_boundary_io SOURCES bench_boundary_io.cpp ARGS --size-mb 1024)
