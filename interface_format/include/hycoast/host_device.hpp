// HYCOAST_HOST_DEVICE marks the small physics functions that both the CPU
// (OpenMP) loops and the CUDA kernels call: one formula, one place. Under nvcc
// it expands to __host__ __device__; in a plain C++ compiler it is empty.
#pragma once

#if defined(__CUDACC__)
#define HYCOAST_HOST_DEVICE __host__ __device__
#else
#define HYCOAST_HOST_DEVICE
#endif
