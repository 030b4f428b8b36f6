// Incident wave signals: theory in incident_signal.hpp; file reading in
// signal_file.cpp.
#include "hycoast/waves/incident_signal.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <random>
#include <sstream>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "fft_length.hpp"
#include "hycoast/case_file.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/waves/linear_theory.hpp"
#include "signal_file.hpp"

namespace hycoast::waves {

namespace {

// Six digits are enough for the one-line signal descriptions.
std::string format(double v) { return format_number(v, 6); }

// One linear component: eta = amplitude cos(omega t + phase).
struct Component {
  double amplitude, omega, phase, wavenumber;
};

void check_sigma_interfaces(const std::vector<double>& sigma) {
  bool valid = sigma.size() >= 2 && sigma.front() == -1.0 && sigma.back() == 0.0;
  for (std::size_t k = 1; valid && k < sigma.size(); ++k) valid = sigma[k] > sigma[k - 1];
  if (!valid) {
    throw std::invalid_argument(
        "layer_velocities: expected layer interfaces increasing from sigma = -1 (bed) to 0 (surface)");
  }
}

// The default layer means: 3-point Gauss-Legendre per layer over the column
// [-d, eta_in(t)] of the signal's horizontal_velocity.
class GaussLayerVelocities : public LayerVelocities {
 public:
  GaussLayerVelocities(const IncidentSignal& signal, std::vector<double> sigma)
      : LayerVelocities(sigma.size() - 1), signal_(signal), sigma_(std::move(sigma)) {}
  void evaluate(double t, double* layer_mean_u) const override {
    static constexpr double kNode[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
    static constexpr double kWeight[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    const double depth = signal_.still_water_depth();
    const double column = depth + signal_.elevation(t);
    for (std::size_t k = 0; k + 1 < sigma_.size(); ++k) {
      double sum = 0.0;
      for (int q = 0; q < 3; ++q) {
        const double sigma = 0.5 * (sigma_[k] + sigma_[k + 1]) + 0.5 * (sigma_[k + 1] - sigma_[k]) * kNode[q];
        sum += 0.5 * kWeight[q] * signal_.horizontal_velocity(t, -depth + (sigma + 1.0) * column);
      }
      layer_mean_u[k] = column > 0.0 ? sum : 0.0;
    }
  }

 private:
  const IncidentSignal& signal_;
  std::vector<double> sigma_;
};

// Elevation and flux-consistent velocity of a sum of linear components
// (incident_signal.hpp: Wheeler stretching scaled by d/(d + eta)).
class LinearSuperposition : public IncidentSignal {
 public:
  LinearSuperposition(std::vector<Component> components, double depth, double ramp_duration,
                      double period, std::string description)
      : components_(std::move(components)),
        depth_(depth),
        ramp_duration_(ramp_duration),
        period_(period),
        description_(std::move(description)) {}

  double elevation(double t) const override {
    double sum = 0.0;
    for (const auto& c : components_) sum += c.amplitude * std::cos(c.omega * t + c.phase);
    return half_cosine_ramp(t, ramp_duration_) * sum;
  }

  double horizontal_velocity(double t, double z) const override {
    const double eta = elevation(t);
    const double total = depth_ + eta;
    if (total <= 0.0) return 0.0;
    const double zs = wheeler_stretched(std::clamp(z, -depth_, eta), eta, depth_);
    double sum = 0.0;
    for (const auto& c : components_) {
      sum += c.amplitude * c.omega * velocity_profile(c.wavenumber, depth_, zs) *
             std::cos(c.omega * t + c.phase);
    }
    return half_cosine_ramp(t, ramp_duration_) * sum * depth_ / total;
  }

  double depth_averaged_velocity(double t) const override {
    const double eta = elevation(t);
    const double total = depth_ + eta;
    if (total <= 0.0) return 0.0;
    // Linear flux q = sum a c cos(.), c = omega / k (integral of the profile over [-d, 0] is 1/k).
    double flux = 0.0;
    for (const auto& c : components_) {
      flux += c.amplitude * c.omega / c.wavenumber * std::cos(c.omega * t + c.phase);
    }
    return half_cosine_ramp(t, ramp_duration_) * flux / total;
  }

  double characteristic_period() const override { return period_; }
  std::string describe() const override { return description_; }
  double still_water_depth() const override { return depth_; }
  std::unique_ptr<LayerVelocities> layer_velocities(const std::vector<double>& sigma) const override;

 private:
  friend class LinearLayerVelocities;
  std::vector<Component> components_;
  double depth_, ramp_duration_, period_;
  std::string description_;
};

// Exact layer means of LinearSuperposition: a sigma layer [s_k, s_k+1] of the
// column [-d, eta] stretches to the fixed [-d + (s_k + 1) d, -d + (s_k+1 + 1) d],
// so its integral of u is sum_i a_i omega_i cos(.) W_ki with the constant
// W_ki = P_i(z'_k+1) - P_i(z'_k) (P = velocity_profile_integral); dividing by
// the thickness (s_k+1 - s_k)(d + eta) gives the mean.
class LinearLayerVelocities : public LayerVelocities {
 public:
  LinearLayerVelocities(const LinearSuperposition& signal, const std::vector<double>& sigma)
      : LayerVelocities(sigma.size() - 1), signal_(signal) {
    const auto& components = signal.components_;
    const double depth = signal.depth_;
    weight_.resize(layer_count() * components.size());
    inverse_fraction_.resize(layer_count());
    for (std::size_t k = 0; k < layer_count(); ++k) {
      inverse_fraction_[k] = 1.0 / (sigma[k + 1] - sigma[k]);
      const double bottom = sigma[k] * depth, top = sigma[k + 1] * depth;  // stretched z'
      for (std::size_t i = 0; i < components.size(); ++i) {
        const auto& c = components[i];
        weight_[k * components.size() + i] =
            c.amplitude * c.omega *
            (velocity_profile_integral(c.wavenumber, depth, top) - velocity_profile_integral(c.wavenumber, depth, bottom));
      }
    }
  }

  void evaluate(double t, double* layer_mean_u) const override {
    const auto& components = signal_.components_;
    const std::size_t n = components.size();
    const double ramp = half_cosine_ramp(t, signal_.ramp_duration_);
    // One cosine per component: eta and every layer share it. Up to 64
    // components on the stack; more in chunks.
    double eta = 0.0;
    for (std::size_t k = 0; k < layer_count(); ++k) layer_mean_u[k] = 0.0;
    double phase[64];
    for (std::size_t start = 0; start < n; start += 64) {
      const std::size_t count = std::min<std::size_t>(64, n - start);
      for (std::size_t i = 0; i < count; ++i) {
        const auto& c = components[start + i];
        phase[i] = std::cos(c.omega * t + c.phase);
        eta += c.amplitude * phase[i];
      }
      for (std::size_t k = 0; k < layer_count(); ++k) {
        const double* w = &weight_[k * n + start];
        double sum = 0.0;
        for (std::size_t i = 0; i < count; ++i) sum += w[i] * phase[i];
        layer_mean_u[k] += sum;
      }
    }
    const double column = signal_.depth_ + ramp * eta;
    for (std::size_t k = 0; k < layer_count(); ++k) {
      layer_mean_u[k] = column > 0.0 ? ramp * layer_mean_u[k] * inverse_fraction_[k] / column : 0.0;
    }
  }

 private:
  const LinearSuperposition& signal_;
  std::vector<double> weight_;  // [layer][component]
  std::vector<double> inverse_fraction_;
};

std::unique_ptr<LayerVelocities> LinearSuperposition::layer_velocities(const std::vector<double>& sigma) const {
  check_sigma_interfaces(sigma);
  return std::make_unique<LinearLayerVelocities>(*this, sigma);
}

// Second-order Stokes wave with zero mean mass flux (Dean & Dalrymple 1991,
// eqs. 11.28-11.33; return current -M/d, M = a^2 omega / (2 tanh kd)).
// First-order terms scale with the ramp r, second-order ones with r^2.
class StokesSecondOrder : public IncidentSignal {
 public:
  StokesSecondOrder(double height, double period, double phase, double depth, double gravity,
                    double ramp_duration, std::string description)
      : amplitude_(0.5 * height),
        omega_(2.0 * kPi / period),
        phase_(phase - 0.5 * kPi),
        depth_(depth),
        period_(period),
        ramp_duration_(ramp_duration),
        description_(std::move(description)) {
    k_ = linear_wavenumber(omega_, depth, gravity);
    const double kd = k_ * depth;
    const double s = std::sinh(kd);
    // Second harmonic of eta: (k a^2 / 4) cosh kd (2 + cosh 2kd) / sinh^3 kd.
    second_amplitude_ = 0.25 * k_ * amplitude_ * amplitude_ * std::cosh(kd) *
                        (2.0 + std::cosh(2.0 * kd)) / (s * s * s);
    // Second harmonic of u: (3/4) a^2 omega k cosh(2k(z+d)) / sinh^4 kd.
    second_velocity_ = 0.75 * amplitude_ * amplitude_ * omega_ * k_ / (s * s * s * s);
    return_current_ = amplitude_ * amplitude_ * omega_ / (2.0 * std::tanh(kd)) / depth;
  }

  double second_harmonic_ratio() const { return second_amplitude_ / amplitude_; }

  double elevation(double t) const override {
    const double r = half_cosine_ramp(t, ramp_duration_);
    const double theta = omega_ * t + phase_;
    return r * amplitude_ * std::cos(theta) + r * r * second_amplitude_ * std::cos(2.0 * theta);
  }

  double horizontal_velocity(double t, double z) const override {
    const double r = half_cosine_ramp(t, ramp_duration_);
    const double theta = omega_ * t + phase_;
    const double eta = elevation(t);
    const double zc = std::clamp(z, -depth_, eta);  // the theory holds up to the surface
    const double kd = k_ * depth_;
    const double first = amplitude_ * omega_ * std::cosh(k_ * (zc + depth_)) / std::sinh(kd);
    const double second = second_velocity_ * std::cosh(2.0 * k_ * (zc + depth_));
    return r * first * std::cos(theta) + r * r * (second * std::cos(2.0 * theta) - return_current_);
  }

  double depth_averaged_velocity(double t) const override {
    const double r = half_cosine_ramp(t, ramp_duration_);
    const double theta = omega_ * t + phase_;
    const double total = depth_ + elevation(t);
    if (total <= 0.0) return 0.0;
    const double kd = k_ * depth_;
    // Exact integrals of the profiles over [-d, eta].
    const double first = amplitude_ * omega_ / k_ * std::sinh(k_ * total) / std::sinh(kd);
    const double second = second_velocity_ * std::sinh(2.0 * k_ * total) / (2.0 * k_);
    const double flux = r * first * std::cos(theta) +
                        r * r * (second * std::cos(2.0 * theta) - return_current_ * total);
    return flux / total;
  }

  double characteristic_period() const override { return period_; }
  std::string describe() const override { return description_; }
  double still_water_depth() const override { return depth_; }

 private:
  double amplitude_, omega_, phase_, depth_, period_, ramp_duration_;
  double k_ = 0.0, second_amplitude_ = 0.0, second_velocity_ = 0.0, return_current_ = 0.0;
  std::string description_;
};

// Solitary wave, Boussinesq form (Goring 1978): eta = H sech^2(K c (t - t0)),
// K = sqrt(3 H / (4 d^3)), c = sqrt(g (d + H)); depth-uniform u = c eta / (d + eta).
class SolitaryWave : public IncidentSignal {
 public:
  SolitaryWave(double height, double depth, double gravity, double crest_time, double ramp_periods)
      : height_(height), depth_(depth), crest_time_(crest_time) {
    celerity_ = std::sqrt(gravity * (depth + height));
    rate_ = std::sqrt(3.0 * height / (4.0 * depth * depth * depth)) * celerity_;
    duration_ = 2.0 * std::acosh(10.0) / rate_;  // eta > 0.01 H
    ramp_duration_ = ramp_periods * duration_;
    description_ = "solitary H=" + format(height) + " m in d=" + format(depth) +
                   " m, c=" + format(celerity_) + " m/s, crest at t0=" + format(crest_time) + " s";
    if (ramp_periods > 0) description_ += ", ramp " + format(ramp_periods) + " durations";
  }

  double elevation(double t) const override {
    const double s = 1.0 / std::cosh(rate_ * (t - crest_time_));
    return half_cosine_ramp(t, ramp_duration_) * height_ * s * s;
  }
  double horizontal_velocity(double t, double) const override { return depth_averaged_velocity(t); }
  double depth_averaged_velocity(double t) const override {
    const double eta = elevation(t);
    return celerity_ * eta / (depth_ + eta);
  }
  double characteristic_period() const override { return duration_; }
  std::string describe() const override { return description_; }
  double still_water_depth() const override { return depth_; }

 private:
  double height_, depth_, crest_time_;
  double celerity_ = 0.0, rate_ = 0.0, duration_ = 0.0, ramp_duration_ = 0.0;
  std::string description_;
};

// Measured record: the mean-removed elevation reproduced through the samples
// (cubic Hermite with Catmull-Rom slopes) and the velocities obtained by
// linear transfer of every Fourier component of the record, tabulated once at
// the sample times on `kLevels` stretched levels (inverse FFT) and interpolated
// like the elevation, then linearly between levels.
class RecordedSignal : public IncidentSignal {
 public:
  static constexpr int kLevels = 33;

  RecordedSignal(const UniformRecord& record, double depth, double gravity, double ramp_periods,
                 const std::string& path)
      : t0_(record.t0), dt_(record.dt), depth_(depth) {
    const std::size_t samples = record.eta.size();
    double mean = 0.0;
    for (double v : record.eta) mean += v;
    mean /= static_cast<double>(samples);
    // Zero-padded to an FFT-friendly length (fft_length.hpp): the signal is 0
    // after the record anyway.
    const std::size_t n = fft_length_at_least(samples);
    std::vector<double> centred(n, 0.0);
    for (std::size_t i = 0; i < samples; ++i) centred[i] = record.eta[i] - mean;
    eta_.assign(centred.begin(), centred.begin() + static_cast<long>(samples));

    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> spectrum;
    fft.fwd(spectrum, centred);  // spectrum[j] = sum_n eta_n e^{-2 pi i j n / N}
    const double record_length = static_cast<double>(n) * dt_;
    std::vector<double> omega(n / 2 + 1, 0.0), wavenumber(n / 2 + 1, 0.0);
    for (std::size_t j = 1; j <= n / 2; ++j) {
      omega[j] = 2.0 * kPi * static_cast<double>(j) / record_length;
      wavenumber[j] = linear_wavenumber(omega[j], depth, gravity);
    }
    // Tp: the largest bin within the peak of the periodogram smoothed over 2m+1 bins.
    const std::size_t m = std::max<std::size_t>(1, n / 400);
    const auto bins = [&](std::size_t j) { return std::make_pair(j > m ? j - m : 1, std::min(n / 2, j + m)); };
    double best = -1.0;
    std::size_t smoothed_peak = 1;
    for (std::size_t j = 1; j <= n / 2; ++j) {
      double energy = 0.0;
      for (std::size_t i = bins(j).first; i <= bins(j).second; ++i) energy += std::norm(spectrum[i]);
      if (energy > best) best = energy, smoothed_peak = j;
    }
    std::size_t peak = smoothed_peak;
    for (std::size_t i = bins(smoothed_peak).first; i <= bins(smoothed_peak).second; ++i) {
      if (std::norm(spectrum[i]) > std::norm(spectrum[peak])) peak = i;
    }
    period_ = 2.0 * kPi / omega[peak];
    ramp_duration_ = ramp_periods * period_;

    // Inverse transform of spectrum[j] * transfer(j) (Hermitian), real part.
    auto transfer_series = [&](auto&& transfer) {
      std::vector<std::complex<double>> shaped(n);
      shaped[0] = 0.0;
      for (std::size_t j = 1; j <= n / 2; ++j) {
        shaped[j] = spectrum[j] * transfer(j);
        if (j != n - j) shaped[n - j] = std::conj(shaped[j]);
      }
      std::vector<std::complex<double>> out;
      fft.inv(out, shaped);  // Eigen's inverse includes the 1/N
      std::vector<double> real(samples);
      for (std::size_t i = 0; i < samples; ++i) real[i] = out[i].real();
      return real;
    };
    flux_ = transfer_series([&](std::size_t j) { return omega[j] / wavenumber[j]; });
    velocity_.resize(kLevels);
    for (int level = 0; level < kLevels; ++level) {
      const double zs = -depth * (1.0 - static_cast<double>(level) / (kLevels - 1));
      velocity_[level] = transfer_series(
          [&](std::size_t j) { return omega[j] * velocity_profile(wavenumber[j], depth, zs); });
    }
    description_ = "file " + path + ": " + std::to_string(samples) + " samples, dt=" + format(dt_) +
                   " s from t=" + format(t0_) + " s, Tp=" + format(period_) + " s, mean " +
                   format(mean) + " m removed, ramp " + format(ramp_periods) + " Tp";
  }

  double elevation(double t) const override { return ramp(t) * sample(eta_, t); }

  double horizontal_velocity(double t, double z) const override {
    const double eta = elevation(t);
    const double total = depth_ + eta;
    if (total <= 0.0) return 0.0;
    const double zs = wheeler_stretched(std::clamp(z, -depth_, eta), eta, depth_);
    const double position = (zs / depth_ + 1.0) * (kLevels - 1);
    const int below = std::clamp(static_cast<int>(position), 0, kLevels - 2);
    const double w = position - below;
    const double u = (1.0 - w) * sample(velocity_[below], t) + w * sample(velocity_[below + 1], t);
    return ramp(t) * u * depth_ / total;
  }

  double depth_averaged_velocity(double t) const override {
    const double total = depth_ + elevation(t);
    if (total <= 0.0) return 0.0;
    return ramp(t) * sample(flux_, t) / total;
  }

  double characteristic_period() const override { return period_; }
  std::string describe() const override { return description_; }
  double still_water_depth() const override { return depth_; }

 private:
  double ramp(double t) const { return half_cosine_ramp(t - t0_, ramp_duration_); }

  // Cubic Hermite (Catmull-Rom) through the samples; 0 outside the record.
  double sample(const std::vector<double>& values, double t) const {
    const double position = (t - t0_) / dt_;
    const long last = static_cast<long>(values.size()) - 1;
    if (position < 0.0 || position > static_cast<double>(last)) return 0.0;
    const long i = std::min(static_cast<long>(position), last - 1);
    const double s = position - static_cast<double>(i);
    const double p0 = values[i], p1 = values[i + 1];
    const double m0 = 0.5 * (p1 - values[std::max(i - 1, 0L)]) * (i > 0 ? 1.0 : 2.0);
    const double m1 = 0.5 * (values[std::min(i + 2, last)] - p0) * (i + 2 <= last ? 1.0 : 2.0);
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 +
           (s3 - s2) * m1;
  }

  double t0_, dt_, depth_;
  double period_ = 0.0, ramp_duration_ = 0.0;
  std::vector<double> eta_, flux_;
  std::vector<std::vector<double>> velocity_;
  std::string description_;
};

// Uniform deviate in [0, 1) from the top 53 bits: the same on every platform
// (std::uniform_real_distribution is not).
double unit_uniform(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
}

// JONSWAP variance density (Hasselmann et al. 1973) up to a constant factor;
// gamma = 1 gives the Pierson-Moskowitz shape.
double jonswap_shape(double f, double fp, double gamma) {
  const double sigma = f <= fp ? 0.07 : 0.09;
  const double r = std::exp(-(f - fp) * (f - fp) / (2.0 * sigma * sigma * fp * fp));
  const double x = fp / f;
  return std::pow(f, -5.0) * std::exp(-1.25 * x * x * x * x) * std::pow(gamma, r);
}

std::unique_ptr<IncidentSignal> make_spectral(const CaseTable& wave, const std::string& type,
                                              double depth, double gravity) {
  const double hm0 = wave.required_number("hm0", Range::positive());
  if (hm0 >= 0.8 * depth) wave.fail("hm0", "expected a wave height below 0.8 depth (" + format(0.8 * depth) + " m), got " + format(hm0));
  const double tp = wave.required_number("tp", Range::positive());
  const double gamma = type == "jonswap" ? wave.number("gamma", 3.3, Range::closed(1.0, 20.0)) : 1.0;
  const double fp = 1.0 / tp;
  const double f_min = wave.number("f_min", 0.5 * fp, Range::positive());
  const double f_max = wave.number("f_max", 3.0 * fp, Range::positive());
  if (f_max <= f_min) wave.fail("f_max", "expected f_max > f_min = " + format(f_min) + " Hz, got " + format(f_max));
  if (fp < f_min || fp > f_max) wave.fail("tp", "expected the peak frequency 1/tp = " + format(fp) + " Hz inside [f_min, f_max] = [" + format(f_min) + ", " + format(f_max) + "] Hz");
  const long count = wave.integer("components", 400, 2, 100000);
  const long seed = wave.integer("seed", 1, 0, std::numeric_limits<long>::max());
  const double ramp_periods = wave.number("ramp_periods", 2.0, Range::non_negative());

  // Discretisation: `count` bins of equal width df over [f_min, f_max], one
  // component at each bin centre with the deterministic amplitude
  // sqrt(2 S(f) df) and a random phase; the amplitudes are scaled so that
  // 4 sqrt(sum a^2 / 2) = Hm0 exactly. The record repeats after 2/df.
  const double df = (f_max - f_min) / static_cast<double>(count);
  std::mt19937_64 engine(static_cast<std::uint64_t>(seed));
  std::vector<Component> components(count);
  double variance = 0.0;
  for (long i = 0; i < count; ++i) {
    const double f = f_min + (static_cast<double>(i) + 0.5) * df;
    auto& c = components[i];
    c.omega = 2.0 * kPi * f;
    c.amplitude = std::sqrt(2.0 * jonswap_shape(f, fp, gamma) * df);
    c.phase = 2.0 * kPi * unit_uniform(engine);
    c.wavenumber = linear_wavenumber(c.omega, depth, gravity);
    variance += 0.5 * c.amplitude * c.amplitude;
  }
  const double scale = 0.25 * hm0 / std::sqrt(variance);
  for (auto& c : components) c.amplitude *= scale;
  std::string description = type + " Hm0=" + format(hm0) + " m Tp=" + format(tp) + " s";
  if (type == "jonswap") description += " gamma=" + format(gamma);
  description += ", " + std::to_string(count) + " components in [" + format(f_min) + ", " +
                 format(f_max) + "] Hz, seed " + std::to_string(seed) + ", repeats after " +
                 format(2.0 / df) + " s, ramp " + format(ramp_periods) + " Tp";
  return std::make_unique<LinearSuperposition>(std::move(components), depth, ramp_periods * tp, tp,
                                               description);
}

}  // namespace

IncidentSignal::~IncidentSignal() = default;
LayerVelocities::~LayerVelocities() = default;

std::unique_ptr<LayerVelocities> IncidentSignal::layer_velocities(const std::vector<double>& sigma) const {
  check_sigma_interfaces(sigma);
  return std::make_unique<GaussLayerVelocities>(*this, sigma);
}

double half_cosine_ramp(double t, double duration) {
  if (duration <= 0.0) return t < 0.0 ? 0.0 : 1.0;
  if (t <= 0.0) return 0.0;
  if (t >= duration) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * t / duration));
}

std::unique_ptr<IncidentSignal> make_incident_signal(const CaseTable& wave, double depth,
                                                     double gravity) {
  const std::vector<std::string> types{"regular", "stokes2", "jonswap", "pierson_moskowitz", "file", "solitary"};
  if (!wave.has("type")) {
    std::string list;
    for (const auto& t : types) list += (list.empty() ? "\"" : ", \"") + t + "\"";
    wave.fail("type", "missing: expected one of " + list);
  }
  const std::string type = wave.choice("type", "", types);
  if (type == "regular" || type == "stokes2") {
    const double height = wave.required_number("height", Range::positive());
    if (height >= 0.8 * depth) wave.fail("height", "expected a wave height below 0.8 depth (" + format(0.8 * depth) + " m), got " + format(height));
    const double period = wave.required_number("period", Range::positive());
    const double phase = wave.number("phase", 0.0, Range::closed(-2.0 * kPi, 2.0 * kPi));
    const double ramp_periods = wave.number("ramp_periods", 2.0, Range::non_negative());
    const double omega = 2.0 * kPi / period;
    const double k = linear_wavenumber(omega, depth, gravity);
    const double steepness = height * k / (2.0 * kPi);  // H / L
    const double limit = 0.142 * std::tanh(k * depth);   // Miche (1944) breaking limit
    if (steepness >= limit) {
      wave.fail("height", "expected a wave below the Miche breaking limit H/L < 0.142 tanh(kd) = " +
                              format(limit) + " at this depth and period, got H/L = " + format(steepness));
    }
    std::string description = type + " H=" + format(height) + " m T=" + format(period) +
                              " s in d=" + format(depth) + " m (L=" + format(2.0 * kPi / k) +
                              " m, kd=" + format(k * depth) + "), ramp " + format(ramp_periods) + " T";
    if (type == "regular") {
      // eta = a sin(omega t + phase) = a cos(omega t + phase - pi/2).
      std::vector<Component> one{{0.5 * height, omega, phase - 0.5 * kPi, k}};
      return std::make_unique<LinearSuperposition>(std::move(one), depth, ramp_periods * period,
                                                   period, description);
    }
    auto stokes = std::make_unique<StokesSecondOrder>(height, period, phase, depth, gravity,
                                                      ramp_periods * period, description);
    // Beyond a2/a = 1/4 the second harmonic makes a secondary crest in the
    // trough: the Stokes expansion no longer applies (Ursell number too large).
    if (stokes->second_harmonic_ratio() > 0.25) {
      wave.fail("height", "second-order Stokes theory is not valid here: second harmonic / first = " +
                              format(stokes->second_harmonic_ratio()) +
                              " > 0.25 (shallow water; use a lower height, a shorter period or type \"regular\")");
    }
    return stokes;
  }
  if (type == "jonswap" || type == "pierson_moskowitz") return make_spectral(wave, type, depth, gravity);
  if (type == "solitary") {
    const double height = wave.required_number("height", Range::positive());
    if (height > 0.78 * depth) wave.fail("height", "expected a solitary wave height at most 0.78 depth (McCowan's limit, " + format(0.78 * depth) + " m), got " + format(height));
    const double ramp_periods = wave.number("ramp_periods", 0.0, Range::non_negative());
    const auto t0 = wave.optional_number("t0", Range::non_negative());
    const auto x0 = wave.optional_number("x0", Range{-std::numeric_limits<double>::infinity(), 0.0});
    if (t0 && x0) wave.fail("x0", "expected either t0 or x0, not both");
    const double celerity = std::sqrt(gravity * (depth + height));
    const double rate = std::sqrt(3.0 * height / (4.0 * depth * depth * depth)) * celerity;
    // Default: the crest enters when eta(0) = 1e-4 H (sech^2 = 1e-4: cosh = 100).
    const double crest_time = t0 ? *t0 : x0 ? -*x0 / celerity : std::acosh(100.0) / rate;
    return std::make_unique<SolitaryWave>(height, depth, gravity, crest_time, ramp_periods);
  }
  // type == "file"
  const std::string path = wave.required_string("path");
  const std::string resolved = resolve_signal_path(wave, path);
  const double ramp_periods = wave.number("ramp_periods", 2.0, Range::non_negative());
  const UniformRecord record = read_signal_file(resolved);
  return std::make_unique<RecordedSignal>(record, depth, gravity, ramp_periods, resolved);
}

}  // namespace hycoast::waves
