// HOST_DEVICE marks the SPH physics functions that both the OpenMP loops and
// the CUDA kernels call (one formula, one place): the project's
// HYCOAST_HOST_DEVICE (__host__ __device__ under nvcc, empty otherwise) under
// the short name the SPH headers use.
#pragma once

#include "hycoast/host_device.hpp"

#define HOST_DEVICE HYCOAST_HOST_DEVICE
