// Wave analysis shared by every stage, the CLI `wave_analysis` and the case
// comparisons: zero-crossing statistics, spectral Hm0, the ARMAE skill score,
// time alignment, phase lag and incident/reflected separation. One
// implementation of each metric; Python scripts call the CLI, never re-implement.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace hycoast::waves {

// A sampled series: strictly increasing times (s) and values (m for elevation).
struct TimeSeries {
  std::vector<double> time;
  std::vector<double> value;
};

// A closed time window [begin, end] (s); the default is the whole record.
struct Window {
  double begin = -std::numeric_limits<double>::infinity();
  double end = std::numeric_limits<double>::infinity();
};

// Linear interpolation of `series` at time t (t inside its time range).
double interpolate(const TimeSeries& series, double t);

// Zero down-crossing statistics (coastal engineering practice, IAHR 1989): the
// record inside `window` is measured about its mean level (the setup); a wave
// runs from one down-crossing of that level to the next (crossing times by
// linear interpolation); its height is crest - trough, the extremes refined by a
// parabola through the three samples around each. `noise_band` (m, default 0:
// the classical definition) adds hysteresis for noisy records such as SPH
// gauges: a down-crossing counts only once the record has risen above
// mean + noise_band since the previous one and then falls below
// mean - noise_band, so noise around the mean level makes no spurious waves.
struct ZeroCrossingStatistics {
  int wave_count = 0;              // complete waves in the window
  double mean_height = 0.0;        // H_mean, m
  double significant_height = 0.0; // H_1/3: mean of the highest third, m
  double rms_height = 0.0;         // H_rms, m
  double max_height = 0.0;         // H_max, m
  double mean_period = 0.0;        // T_m (zero-crossing mean period), s
  double significant_period = 0.0; // T_1/3: mean period of the highest third, s
  double mean_level = 0.0;         // setup: mean of eta over the window, m
};
// With fewer than one complete wave the heights and periods are 0 (wave_count 0).
ZeroCrossingStatistics zero_crossing_statistics(const TimeSeries& eta, Window window = {},
                                                double noise_band = 0.0);

// The same, for a series sampled at a uniform interval (a row of the propagator's
// statistics table): values[i] at time t0 + i dt.
ZeroCrossingStatistics zero_crossing_statistics(const double* values, std::size_t count, double t0,
                                                double dt, Window window = {}, double noise_band = 0.0);

// Spectral significant wave height Hm0 = 4 sqrt(m0), m0 the variance of the
// (mean-removed) record in the window, restricted to [f_min, f_max] (Hz) by FFT
// of the record resampled uniformly at its median interval.
double spectral_hm0(const TimeSeries& eta, Window window = {}, double f_min = 0.0,
                    double f_max = std::numeric_limits<double>::infinity());

// ARMAE = <|model - data|> / <|data|> (Sutherland, Peet & Soulsby 2004, with
// observation error 0; the seed paper's eq. 9), the model linearly interpolated
// to the data times that lie inside the window and inside the model's record.
// `shift` moves the model later in time: data(t) is compared with model(t - shift).
// Throws std::invalid_argument when no data time overlaps the model.
double armae(const TimeSeries& model, const TimeSeries& data, Window window = {}, double shift = 0.0);

// The one time shift s (s) for several gauges at once that minimises the mean
// ARMAE over the gauges, data(t) against model_g(t - s), searched over
// [-max_shift, max_shift]: a scan at step `resolution`, then a golden-section
// refinement to 1e-4 * resolution around the best scan point. (ARMAE, not the
// cross-correlation, so that the shift optimises the reported score.) Only
// shifts for which every shifted model record covers all of its data inside the
// window are candidates. `model` and `data` are paired by index. Throws
// std::invalid_argument when no shift in the range is a candidate.
double best_common_shift(const std::vector<TimeSeries>& model, const std::vector<TimeSeries>& data,
                         double max_shift, double resolution, Window window = {});

// Phase lag (s) of b behind a at the period `period`: b(t) ~ a(t - lag), from
// the phases of their Fourier coefficients at 1/period over the window (cut to a
// whole number of periods). In (-period/2, period/2]. period <= 0: the zero-crossing
// mean period of a.
double phase_lag(const TimeSeries& a, const TimeSeries& b, double period = 0.0, Window window = {});

// Incident/reflected separation from two gauges (Goda & Suzuki 1976). Gauge 1 at
// x1, gauge 2 at x2 > x1, incident waves travelling towards +x, depth `depth`.
// Both records are resampled on gauge 1's times inside the window; each Fourier
// component with 0.05 <= (x2 - x1)/L <= 0.45 (L its linear wavelength; Goda &
// Suzuki's validity range away from the singular spacings n L / 2) and inside
// [f_min, f_max] is split into incident and reflected parts. Components outside
// the valid range are left out and their energy reported. Each bin uses the
// wavenumber of its reassigned frequency (Auger & Flandrin 1995) under a Hann
// window, so the leakage of a regular wave is not read as reflection (< 0.5%
// for a record of 10 periods). Bound harmonics of steep waves travel with the
// primary wave, not with their own free-wave celerity that the method assumes:
// for steep regular waves set f_max below the second harmonic (e.g. 1.5 / T).
struct ReflectionAnalysis {
  double incident_amplitude = 0.0;  // sqrt(2 m0_incident), m (the amplitude for a regular wave)
  double reflected_amplitude = 0.0; // sqrt(2 m0_reflected), m
  double incident_hm0 = 0.0;        // 4 sqrt(m0_incident), m
  double reflected_hm0 = 0.0;       // 4 sqrt(m0_reflected), m
  double reflection_coefficient = 0.0;  // Kr = sqrt(m0_reflected / m0_incident)
  double valid_f_min = 0.0, valid_f_max = 0.0;  // band of the valid spacing, Hz
  double energy_fraction_used = 0.0;  // m0 of the components used / m0 of gauge 1
};
// Throws std::invalid_argument when no component of significant energy lies in
// the valid spacing range (message names the spacing and the valid band).
ReflectionAnalysis separate_incident_reflected(const TimeSeries& gauge1, double x1,
                                               const TimeSeries& gauge2, double x2, double depth,
                                               double gravity, Window window = {},
                                               double f_min = 0.0,
                                               double f_max = std::numeric_limits<double>::infinity());

}  // namespace hycoast::waves
