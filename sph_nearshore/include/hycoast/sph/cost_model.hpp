// Calibration of the --estimate cost model (run.hpp), from bench/sph on the
// 2-core CI machine; bench/RESULTS.md records the measurement.
#pragma once

namespace hycoast::sph {

inline constexpr double kCalibratedNanosecondsPerParticleStep = 1000.0;
inline constexpr double kCalibratedParallelEfficiency = 0.9;

}  // namespace hycoast::sph
