// Where the SPH step runs: the OpenMP loops of Solver (backend "cpu") or the
// device-resident CUDA step (backend "cuda", src/cuda_solver.cu). Chosen by
// the case key [simulation] backend or the command-line option --backend.
//
// The CUDA step keeps the whole particle state on the GPU during a run; the
// host copy in Solver is a mirror, brought up to date only when something on
// the host reads it (gauges, snapshots, energy). Both backends call the same
// HOST_DEVICE physics (interaction.hpp, symplectic.hpp, modified_dbc.hpp,
// backend_rules.hpp) in the same order, so tests/gpu checks that they agree.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace hycoast::sph {

struct Scene;
struct ParticleArrays;
struct CellGridView;

enum class ComputeBackend { kCpu, kCuda };

const char* backend_name(ComputeBackend backend);  // "cpu", "cuda"

// True when this build has the CUDA backend and a CUDA device is usable;
// `description` then names the device ("NVIDIA H100 80GB HBM3, 132 SMs"),
// otherwise it says why not ("this build has no CUDA backend", "no CUDA device").
bool cuda_device_available(std::string& description);

// Throws InputError "<where>: expected a usable CUDA device for backend
// \"cuda\" (<why not>)" when `backend` is kCuda and none is available;
// `where` names the file and field or the option that asked for it.
void require_backend(ComputeBackend backend, const std::string& where);

// What one device step reports back to the Solver (the small reductions).
struct DeviceStepReport {
  double time_step = 0;        // s
  int particle_count = 0;      // after this step's removal of lost fluid
  std::int64_t removed = 0;    // fluid particles removed at the start of this step
  double interactions = 0;     // pairs inside the support, both stages
};

// The device-resident state and step of one Solver (made by make_cuda_stepper).
class DeviceStepper {
 public:
  virtual ~DeviceStepper() = default;
  // One symplectic step as Solver::step does it on the CPU. `move_bodies(t)`
  // writes the moving bodies' positions and velocities at time t into `host`
  // (Solver::update_bodies); the stepper then uploads those ranges.
  virtual DeviceStepReport step(double time, double max_dt, std::int64_t step_index,
                                const std::function<void(double)>& move_bodies,
                                const ParticleArrays& host) = 0;
  // Copies positions, velocities, densities and pressures to `host` (already
  // sized to the report's particle_count).
  virtual void download(ParticleArrays& host) = 0;
  virtual std::string describe() const = 0;  // "cuda: NVIDIA H100 ..."
};

// Uploads the scene's particles (`particles`: the Solver's arrays at t = 0);
// `grid` is the Solver's cell grid (the device builds the same cells).
// Throws InputError when no device is available (see require_backend).
std::unique_ptr<DeviceStepper> make_cuda_stepper(const Scene& scene, const ParticleArrays& particles,
                                                 const CellGridView& grid, double smoothing_length,
                                                 double particle_mass);

}  // namespace hycoast::sph
