// The OpenMP loop over particles calling the shared per-particle interaction.
#include "hycoast/sph/interaction_setup.hpp"
#include "hycoast/sph/solver.hpp"

namespace hycoast::sph {

void compute_interactions_cpu(const PhysicsOptions& physics, double smoothing_length,
                              double sound_speed, const ParticleView& particles,
                              const CellGridView& grid, const DerivativeView& out) {
  with_interaction(physics, smoothing_length, sound_speed, [&](const auto& interaction) {
    // Static chunks: boundary particles (cheap) and fluid (dear) are dealt out
    // in turn, and the split, hence the result, depends only on the thread count.
#pragma omp parallel for schedule(static, 128)
    for (int a = 0; a < particles.count; ++a) interaction.compute(a, particles, grid, out);
  });
}

}  // namespace hycoast::sph
