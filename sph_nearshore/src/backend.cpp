// Backend names and checks; without CUDA in the build, the CUDA entry points
// say so (src/cuda_solver.cu defines them otherwise).
#include "hycoast/sph/backend.hpp"

#include "hycoast/input_error.hpp"

namespace hycoast::sph {

const char* backend_name(ComputeBackend backend) {
  return backend == ComputeBackend::kCuda ? "cuda" : "cpu";
}

void require_backend(ComputeBackend backend, const std::string& where) {
  if (backend != ComputeBackend::kCuda) return;
  std::string why;
  if (!cuda_device_available(why))
    throw InputError(where + ": expected a usable CUDA device for backend \"cuda\" (" + why +
                     "); use backend \"cpu\"");
}

#if !defined(HYCOAST_HAVE_CUDA)
bool cuda_device_available(std::string& description) {
  description = "this build has no CUDA backend (configured without nvcc or with HYCOAST_CPU_ONLY)";
  return false;
}

std::unique_ptr<DeviceStepper> make_cuda_stepper(const Scene&, const ParticleArrays&, const CellGridView&,
                                                 double, double) {
  std::string why;
  cuda_device_available(why);
  throw InputError(input_message("backend", "cuda", "a build with the CUDA backend (" + why + ")"));
}
#endif

}  // namespace hycoast::sph
