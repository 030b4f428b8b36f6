#include "hycoast/waves/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/FFT>

#include "fft_length.hpp"
#include "hycoast/waves/incident_signal.hpp"
#include "hycoast/waves/linear_theory.hpp"

namespace hycoast::waves {

namespace {

void check_series(const TimeSeries& s, const char* what) {
  if (s.time.size() != s.value.size()) {
    throw std::invalid_argument(std::string(what) + ": time and value differ in length");
  }
  if (s.time.size() < 2) throw std::invalid_argument(std::string(what) + ": fewer than two samples");
}

// Extreme value of the parabola through (t[m-1], y[m-1]), (t[m], y[m]),
// (t[m+1], y[m+1]) when its vertex lies between the outer points; else y[m].
template <typename TimeAt>
double refined_extreme(const double* y, std::size_t m, std::size_t first, std::size_t last,
                       const TimeAt& time_at) {
  if (m <= first || m >= last) return y[m];
  const double h1 = time_at(m) - time_at(m - 1), h2 = time_at(m + 1) - time_at(m);
  const double d1 = y[m - 1] - y[m], d2 = y[m + 1] - y[m];
  const double a = (d1 * h2 + d2 * h1) / (h1 * h2 * (h1 + h2));
  if (a == 0.0) return y[m];
  const double b = (d2 - a * h2 * h2) / h2;
  const double vertex = -b / (2.0 * a);
  if (vertex < -h1 || vertex > h2) return y[m];
  return y[m] - b * b / (4.0 * a);
}

template <typename TimeAt>
ZeroCrossingStatistics zero_crossing_impl(const double* y, std::size_t count, const TimeAt& time_at,
                                          Window window, double noise_band) {
  ZeroCrossingStatistics stats;
  std::size_t first = 0;
  while (first < count && time_at(first) < window.begin) ++first;
  std::size_t end = first;
  while (end < count && time_at(end) <= window.end) ++end;
  if (end - first < 2) return stats;
  const std::size_t last = end - 1;

  // Setup: time-weighted (trapezoidal) mean over the window.
  double area = 0.0;
  for (std::size_t i = first; i < last; ++i) area += 0.5 * (y[i] + y[i + 1]) * (time_at(i + 1) - time_at(i));
  const double mean = area / (time_at(last) - time_at(first));
  stats.mean_level = mean;

  // Down-crossings of the mean level: y[i] >= mean > y[i+1]. With a noise band
  // eps > 0 a crossing counts only when the record rose above mean + eps since
  // the last counted one and falls below mean - eps before rising above
  // mean + eps again (hysteresis): noise near the mean makes no extra waves.
  std::vector<double> crossing_time;
  std::vector<std::size_t> crossing_index;  // index i+1 (first sample below)
  bool armed = false, pending = false;
  double pending_time = 0.0;
  std::size_t pending_index = 0;
  for (std::size_t i = first; i <= last; ++i) {
    const double e = y[i] - mean;
    if (i > first) {
      const double a = y[i - 1] - mean;
      if (armed && a >= 0.0 && e < 0.0) {
        pending = true;
        pending_time = time_at(i - 1) + a / (a - e) * (time_at(i) - time_at(i - 1));
        pending_index = i;
      }
    }
    if (e > noise_band) {
      armed = true;
      pending = false;
    } else if (pending && e < -noise_band) {
      crossing_time.push_back(pending_time);
      crossing_index.push_back(pending_index);
      armed = pending = false;
    }
  }
  if (crossing_time.size() < 2) return stats;

  struct Wave { double height, period; };
  std::vector<Wave> waves;
  for (std::size_t w = 0; w + 1 < crossing_time.size(); ++w) {
    std::size_t crest = crossing_index[w], trough = crossing_index[w];
    for (std::size_t i = crossing_index[w]; i < crossing_index[w + 1]; ++i) {
      if (y[i] > y[crest]) crest = i;
      if (y[i] < y[trough]) trough = i;
    }
    const double height = refined_extreme(y, crest, first, last, time_at) -
                          refined_extreme(y, trough, first, last, time_at);
    waves.push_back({height, crossing_time[w + 1] - crossing_time[w]});
  }
  const double n = static_cast<double>(waves.size());
  stats.wave_count = static_cast<int>(waves.size());
  double sum_h = 0.0, sum_h2 = 0.0, sum_t = 0.0;
  for (const auto& w : waves) {
    sum_h += w.height;
    sum_h2 += w.height * w.height;
    sum_t += w.period;
    stats.max_height = std::max(stats.max_height, w.height);
  }
  stats.mean_height = sum_h / n;
  stats.rms_height = std::sqrt(sum_h2 / n);
  stats.mean_period = sum_t / n;
  std::sort(waves.begin(), waves.end(), [](const Wave& a, const Wave& b) { return a.height > b.height; });
  const std::size_t third = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(n / 3.0)));
  double top_h = 0.0, top_t = 0.0;
  for (std::size_t i = 0; i < third; ++i) top_h += waves[i].height, top_t += waves[i].period;
  stats.significant_height = top_h / static_cast<double>(third);
  stats.significant_period = top_t / static_cast<double>(third);
  return stats;
}

// The part of `series` inside `window`, resampled at its median interval
// (the FFT-based analyses use it).
struct Uniform {
  double t0 = 0.0, dt = 0.0;
  std::vector<double> value;
};

Uniform resample_uniform(const TimeSeries& series, Window window, const char* what) {
  check_series(series, what);
  TimeSeries inside;
  for (std::size_t i = 0; i < series.time.size(); ++i) {
    if (series.time[i] >= window.begin && series.time[i] <= window.end) {
      inside.time.push_back(series.time[i]);
      inside.value.push_back(series.value[i]);
    }
  }
  if (inside.time.size() < 4) {
    throw std::invalid_argument(std::string(what) + ": fewer than four samples inside the window");
  }
  std::vector<double> steps(inside.time.size() - 1);
  for (std::size_t i = 0; i + 1 < inside.time.size(); ++i) steps[i] = inside.time[i + 1] - inside.time[i];
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  Uniform out;
  out.t0 = inside.time.front();
  out.dt = steps[steps.size() / 2];
  // Cut to a length with small prime factors (fft_length.hpp): at most a few
  // percent of the window's end.
  const auto count = fft_length_at_most(static_cast<std::size_t>(
      std::floor((inside.time.back() - out.t0) / out.dt * (1.0 + 1e-9))) + 1);
  out.value.resize(count);
  for (std::size_t i = 0; i < count; ++i) out.value[i] = interpolate(inside, out.t0 + static_cast<double>(i) * out.dt);
  return out;
}

std::vector<std::complex<double>> forward_fft(const std::vector<double>& values) {
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, values);
  return spectrum;
}

double golden_section_minimum(const std::function<double(double)>& f, double lo, double hi, double tolerance) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi;
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > tolerance) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - ratio * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + ratio * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

double interpolate(const TimeSeries& series, double t) {
  const auto& time = series.time;
  if (t <= time.front()) return series.value.front();
  if (t >= time.back()) return series.value.back();
  const auto upper = std::upper_bound(time.begin(), time.end(), t);
  const std::size_t i = static_cast<std::size_t>(upper - time.begin()) - 1;
  const double w = (t - time[i]) / (time[i + 1] - time[i]);
  return (1.0 - w) * series.value[i] + w * series.value[i + 1];
}

ZeroCrossingStatistics zero_crossing_statistics(const TimeSeries& eta, Window window, double noise_band) {
  check_series(eta, "zero_crossing_statistics");
  return zero_crossing_impl(eta.value.data(), eta.value.size(),
                            [&](std::size_t i) { return eta.time[i]; }, window, noise_band);
}

ZeroCrossingStatistics zero_crossing_statistics(const double* values, std::size_t count, double t0,
                                                double dt, Window window, double noise_band) {
  return zero_crossing_impl(values, count, [=](std::size_t i) { return t0 + static_cast<double>(i) * dt; },
                            window, noise_band);
}

double spectral_hm0(const TimeSeries& eta, Window window, double f_min, double f_max) {
  Uniform record = resample_uniform(eta, window, "spectral_hm0");
  const std::size_t n = record.value.size();
  double mean = 0.0;
  for (double v : record.value) mean += v;
  mean /= static_cast<double>(n);
  for (double& v : record.value) v -= mean;
  const auto spectrum = forward_fft(record.value);
  // Parseval: variance = (1/N^2) sum_j |X_j|^2; bins j and N-j are one frequency.
  double m0 = 0.0;
  for (std::size_t j = 1; j <= n / 2; ++j) {
    const double f = static_cast<double>(j) / (static_cast<double>(n) * record.dt);
    if (f < f_min || f > f_max) continue;
    const double weight = (2 * j == n) ? 1.0 : 2.0;
    m0 += weight * std::norm(spectrum[j]) / (static_cast<double>(n) * static_cast<double>(n));
  }
  return 4.0 * std::sqrt(m0);
}

double armae(const TimeSeries& model, const TimeSeries& data, Window window, double shift) {
  check_series(model, "armae: model");
  check_series(data, "armae: data");
  const double begin = std::max(window.begin, model.time.front() + shift);
  const double end = std::min(window.end, model.time.back() + shift);
  double error = 0.0, magnitude = 0.0;
  std::size_t used = 0;
  for (std::size_t i = 0; i < data.time.size(); ++i) {
    const double t = data.time[i];
    if (t < begin || t > end) continue;
    error += std::abs(interpolate(model, t - shift) - data.value[i]);
    magnitude += std::abs(data.value[i]);
    ++used;
  }
  if (used == 0) throw std::invalid_argument("armae: no data time lies inside the (shifted) model record and the window");
  if (magnitude == 0.0) throw std::invalid_argument("armae: the data are identically zero in the window");
  return error / magnitude;
}

double best_common_shift(const std::vector<TimeSeries>& model, const std::vector<TimeSeries>& data,
                         double max_shift, double resolution, Window window) {
  if (model.size() != data.size() || model.empty()) {
    throw std::invalid_argument("best_common_shift: expected as many model series as data series (at least one)");
  }
  if (!(resolution > 0.0) || !(max_shift >= 0.0)) {
    throw std::invalid_argument("best_common_shift: expected resolution > 0 and max_shift >= 0");
  }
  // A candidate shift must let every model cover all of its data inside the
  // window (else a shift that leaves only a few data points would win).
  std::vector<std::pair<double, double>> needed;
  for (const auto& d : data) {
    check_series(d, "best_common_shift: data");
    const auto first = std::lower_bound(d.time.begin(), d.time.end(), window.begin);
    const auto last = std::upper_bound(d.time.begin(), d.time.end(), window.end);
    if (first == last) throw std::invalid_argument("best_common_shift: a data series has no sample inside the window");
    needed.push_back({*first, *(last - 1)});
  }
  auto objective = [&](double shift) {
    double sum = 0.0;
    for (std::size_t g = 0; g < model.size(); ++g) {
      check_series(model[g], "best_common_shift: model");
      if (model[g].time.front() + shift > needed[g].first || model[g].time.back() + shift < needed[g].second) {
        return std::numeric_limits<double>::infinity();  // the model does not cover this gauge's data
      }
      sum += armae(model[g], data[g], window, shift);
    }
    return sum / static_cast<double>(model.size());
  };
  const long steps = static_cast<long>(std::ceil(max_shift / resolution));
  double best = 0.0, best_value = std::numeric_limits<double>::infinity();
  for (long i = -steps; i <= steps; ++i) {
    const double shift = std::clamp(static_cast<double>(i) * resolution, -max_shift, max_shift);
    const double value = objective(shift);
    if (value < best_value) best_value = value, best = shift;
  }
  if (!std::isfinite(best_value)) {
    throw std::invalid_argument("best_common_shift: no shift in the range lets every model record cover its data in the window");
  }
  const double lo = std::max(-max_shift, best - resolution), hi = std::min(max_shift, best + resolution);
  const double refined = golden_section_minimum(objective, lo, hi, 1e-4 * resolution);
  return objective(refined) <= best_value ? refined : best;
}

double phase_lag(const TimeSeries& a, const TimeSeries& b, double period, Window window) {
  check_series(a, "phase_lag: a");
  check_series(b, "phase_lag: b");
  if (period <= 0.0) {
    period = zero_crossing_statistics(a, window).mean_period;
    if (period <= 0.0) throw std::invalid_argument("phase_lag: fewer than one complete wave in series a");
  }
  const double begin = std::max({window.begin, a.time.front(), b.time.front()});
  const double end_available = std::min({window.end, a.time.back(), b.time.back()});
  const double cycles = std::floor((end_available - begin) / period * (1.0 + 1e-12));
  if (cycles < 1.0) throw std::invalid_argument("phase_lag: the common window is shorter than one period");
  const double end = begin + cycles * period;
  const double omega = 2.0 * kPi / period;
  // Fourier coefficient at omega: trapezoidal integral over [begin, end] of the
  // piecewise-linear series times e^{-i omega t}, the series sampled on its own times.
  auto coefficient = [&](const TimeSeries& s) {
    std::vector<double> times{begin};
    for (double t : s.time) {
      if (t > begin && t < end) times.push_back(t);
    }
    times.push_back(end);
    std::complex<double> sum = 0.0;
    for (std::size_t i = 0; i + 1 < times.size(); ++i) {
      const double t0 = times[i], t1 = times[i + 1];
      sum += 0.5 * (t1 - t0) * (interpolate(s, t0) * std::polar(1.0, -omega * t0) +
                                interpolate(s, t1) * std::polar(1.0, -omega * t1));
    }
    return sum;
  };
  const std::complex<double> ca = coefficient(a), cb = coefficient(b);
  double lag = std::arg(ca * std::conj(cb)) / omega;  // b(t) = a(t - lag)
  if (lag <= -0.5 * period) lag += period;
  if (lag > 0.5 * period) lag -= period;
  return lag;
}

ReflectionAnalysis separate_incident_reflected(const TimeSeries& gauge1, double x1,
                                               const TimeSeries& gauge2, double x2, double depth,
                                               double gravity, Window window, double f_min,
                                               double f_max) {
  const double spacing = x2 - x1;
  if (!(spacing > 0.0)) throw std::invalid_argument("separate_incident_reflected: expected x2 > x1");
  check_series(gauge2, "separate_incident_reflected: gauge 2");
  // Both records on gauge 1's uniform times, over their common span.
  Window common{std::max(window.begin, gauge2.time.front()), std::min(window.end, gauge2.time.back())};
  Uniform one = resample_uniform(gauge1, common, "separate_incident_reflected: gauge 1");
  const std::size_t n = one.value.size();
  std::vector<double> two(n);
  for (std::size_t i = 0; i < n; ++i) two[i] = interpolate(gauge2, one.t0 + static_cast<double>(i) * one.dt);
  // Hann window h against leakage; the same records times dh/dt give each
  // bin's reassigned frequency (Auger & Flandrin 1995): for a tone at omega0,
  // X_dh / X_h = i (omega_j - omega0), so omega0 = omega_j - Im(X_dh / X_h).
  // Each bin is split with the wavenumber of that frequency, so the leakage of
  // a regular wave into neighbouring bins is not mistaken for reflection.
  const double record_length = static_cast<double>(n) * one.dt;
  auto windowed = [&](const std::vector<double>& v, bool derivative) {
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(n);
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double phase = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(n);
      const double h = derivative ? kPi / record_length * std::sin(phase) : 0.5 * (1.0 - std::cos(phase));
      out[i] = (v[i] - mean) * h;
    }
    return forward_fft(out);
  };
  const auto s1 = windowed(one.value, false), s2 = windowed(two, false);
  const auto d1 = windowed(one.value, true);
  const double window_power = 3.0 / 8.0;  // mean of the squared Hann window

  ReflectionAnalysis result;
  // Valid band from the spacing: 0.05 <= spacing / L <= 0.45.
  auto frequency_of_length = [&](double length) {
    const double k = 2.0 * kPi / length;
    return std::sqrt(gravity * k * std::tanh(k * depth)) / (2.0 * kPi);
  };
  result.valid_f_min = std::max(f_min, frequency_of_length(spacing / 0.05));
  result.valid_f_max = std::min(f_max, frequency_of_length(spacing / 0.45));

  double m0_total = 0.0, m0_used = 0.0, m0_incident = 0.0, m0_reflected = 0.0;
  const double scale = 1.0 / (static_cast<double>(n) * static_cast<double>(n) * window_power);
  for (std::size_t j = 1; j <= n / 2; ++j) {
    const double weight = (2 * j == n) ? 1.0 : 2.0;  // one-sided energy of bin j
    const double energy1 = weight * std::norm(s1[j]) * scale;
    m0_total += energy1;
    const double bin_omega = 2.0 * kPi * static_cast<double>(j) / record_length;
    const double bin_step = 2.0 * kPi / record_length;
    // Reassigned frequency, kept within two bins of the bin's own.
    double omega = bin_omega;
    if (std::norm(s1[j]) > 0.0) {
      omega = std::clamp(bin_omega - std::imag(d1[j] / s1[j]), bin_omega - 2.0 * bin_step, bin_omega + 2.0 * bin_step);
    }
    const double f = omega / (2.0 * kPi);
    if (!(f > 0.0) || f < result.valid_f_min || f > result.valid_f_max) continue;
    const double k = linear_wavenumber(omega, depth, gravity);
    // eta_g = Re[(I e^{-ikx} + R e^{ikx}) e^{i omega t}], gauge 1 at x = 0, gauge 2 at x = spacing.
    const std::complex<double> ahead = std::polar(1.0, k * spacing);
    const std::complex<double> denominator(0.0, 2.0 * std::sin(k * spacing));
    const std::complex<double> incident = (s1[j] * ahead - s2[j]) / denominator;
    const std::complex<double> reflected = (s2[j] - s1[j] / ahead) / denominator;
    m0_used += energy1;
    m0_incident += weight * std::norm(incident) * scale;
    m0_reflected += weight * std::norm(reflected) * scale;
  }
  result.energy_fraction_used = m0_total > 0.0 ? m0_used / m0_total : 0.0;
  if (m0_total <= 0.0 || result.energy_fraction_used < 0.05) {
    throw std::invalid_argument(
        "separate_incident_reflected: gauge spacing " + std::to_string(spacing) +
        " m resolves only the band [" + std::to_string(result.valid_f_min) + ", " +
        std::to_string(result.valid_f_max) +
        "] Hz (0.05 <= spacing/L <= 0.45), which holds less than 5% of the wave energy; choose another spacing");
  }
  result.incident_amplitude = std::sqrt(2.0 * m0_incident);
  result.reflected_amplitude = std::sqrt(2.0 * m0_reflected);
  result.incident_hm0 = 4.0 * std::sqrt(m0_incident);
  result.reflected_hm0 = 4.0 * std::sqrt(m0_reflected);
  result.reflection_coefficient = m0_incident > 0.0 ? std::sqrt(m0_reflected / m0_incident) : 0.0;
  return result;
}

}  // namespace hycoast::waves
