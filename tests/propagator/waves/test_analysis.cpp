// Wave analysis against analytic series (label: propagator).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "hycoast/waves/analysis.hpp"
#include "hycoast/waves/incident_signal.hpp"

namespace {

using namespace hycoast::waves;
constexpr double kPi = 3.14159265358979323846;
constexpr double g = 9.81;

TimeSeries sampled(const std::function<double(double)>& f, double t0, double t1, double dt) {
  TimeSeries s;
  const int n = static_cast<int>(std::floor((t1 - t0) / dt + 1e-9));
  for (int i = 0; i <= n; ++i) s.time.push_back(t0 + i * dt), s.value.push_back(f(t0 + i * dt));
  return s;
}

}  // namespace

TEST(ZeroCrossing, PureSineGivesHeightPeriodAndSetup) {
  const double a = 0.05, period = 2.0, setup = 0.004;
  // 20 samples per period, phase chosen so that no sample hits a crest.
  auto s = sampled([&](double t) { return setup + a * std::sin(2 * kPi * t / period + 0.3); }, 0.0, 40.0, 0.1);
  const auto stats = zero_crossing_statistics(s);
  EXPECT_EQ(stats.wave_count, 19);  // 20 down-crossings in 20 periods
  EXPECT_NEAR(stats.mean_height / (2 * a), 1.0, 5e-4);
  EXPECT_NEAR(stats.significant_height / (2 * a), 1.0, 5e-4);
  EXPECT_NEAR(stats.max_height / (2 * a), 1.0, 5e-4);
  EXPECT_NEAR(stats.rms_height / (2 * a), 1.0, 5e-4);
  EXPECT_NEAR(stats.mean_period, period, 1e-3);
  EXPECT_NEAR(stats.mean_level, setup, 1e-4 * a);
  // Finely sampled: exact to round-off level.
  auto fine = sampled([&](double t) { return a * std::sin(2 * kPi * t / period); }, 0.0, 20.0, 1e-3);
  const auto f = zero_crossing_statistics(fine);
  EXPECT_NEAR(f.mean_height, 2 * a, 1e-9);
  EXPECT_NEAR(f.mean_period, period, 1e-9);
}

TEST(ZeroCrossing, WindowAndUniformOverloadAgree) {
  // Two wave trains: heights 0.02 for t < 20, 0.06 after; the window picks one.
  auto f = [](double t) { return (t < 20 ? 0.01 : 0.03) * std::sin(2 * kPi * t / 1.0); };
  auto s = sampled(f, 0.0, 40.0, 0.02);
  const auto late = zero_crossing_statistics(s, {25.0, 39.0});
  EXPECT_NEAR(late.mean_height, 0.06, 1e-4);
  EXPECT_EQ(late.wave_count, 13);
  const auto uniform = zero_crossing_statistics(s.value.data(), s.value.size(), 0.0, 0.02, {25.0, 39.0});
  EXPECT_EQ(uniform.wave_count, late.wave_count);
  EXPECT_DOUBLE_EQ(uniform.mean_height, late.mean_height);
  EXPECT_DOUBLE_EQ(uniform.mean_period, late.mean_period);
  // Significant height of the whole record: the highest third are the 0.06 waves.
  const auto all = zero_crossing_statistics(s);
  EXPECT_NEAR(all.significant_height, 0.06, 1e-4);
  EXPECT_NEAR(all.mean_height, 0.04, 2e-3);
  // Down-crossing waves: heights of irregular records follow Rayleigh, H1/3 ~ 4.0 sqrt(m0) (narrow band).
  EXPECT_EQ(zero_crossing_statistics(sampled([](double) { return 0.0; }, 0, 10, 0.1)).wave_count, 0);
}

TEST(ZeroCrossing, NoiseBandIgnoresNoiseNearTheMean) {
  // 1 mm of sample-to-sample noise on 4 cm waves sampled at 100 Hz (as on SPH
  // gauges) makes spurious crossings; a 2 mm hysteresis band removes them.
  std::mt19937 engine(11);
  std::uniform_real_distribution<double> noise(-0.001, 0.001);
  const double period = 1.5, a = 0.02;
  auto s = sampled([&](double t) { return a * std::sin(2 * kPi * t / period) + noise(engine); }, 0.0, 30.0, 0.01);
  const auto classical = zero_crossing_statistics(s);
  const auto banded = zero_crossing_statistics(s, {}, 0.002);
  EXPECT_GT(classical.wave_count, 19);  // noise adds waves
  EXPECT_EQ(banded.wave_count, 19);
  EXPECT_NEAR(banded.mean_period, period, 0.01);
  EXPECT_NEAR(banded.mean_height / (2 * a), 1.0, 0.05);  // noise on crest and trough: about +-1 mm each
  EXPECT_LT(classical.mean_height, 0.9 * banded.mean_height);
}

TEST(SpectralHm0, SineAndBand) {
  const double a = 0.03;
  auto s = sampled([&](double t) { return 0.1 + a * std::cos(2 * kPi * 0.5 * t) + 0.5 * a * std::cos(2 * kPi * 1.5 * t); },
                   0.0, 100.0 - 0.05, 0.05);
  // m0 = a^2/2 + a^2/8; Hm0 = 4 sqrt(m0).
  EXPECT_NEAR(spectral_hm0(s), 4 * std::sqrt(a * a / 2 + a * a / 8), 1e-9);
  EXPECT_NEAR(spectral_hm0(s, {}, 0.0, 1.0), 4 * std::sqrt(a * a / 2), 1e-9);
}

TEST(Armae, DefinitionAndInterpolation) {
  auto data = sampled([](double t) { return 0.01 * std::sin(2.0 * t); }, 0.0, 30.0, 0.37);
  auto model = sampled([](double t) { return 0.011 * std::sin(2.0 * t); }, -1.0, 31.0, 0.001);
  // <|1.1 d - d|> / <|d|> = 0.1, up to the linear interpolation of the fine model.
  EXPECT_NEAR(armae(model, data), 0.1, 1e-4);
  EXPECT_NEAR(armae(data, data), 0.0, 1e-15);
  auto zero = sampled([](double) { return 0.0; }, -1.0, 31.0, 0.5);
  EXPECT_NEAR(armae(zero, data), 1.0, 1e-12);
  // Only data inside the window and the model's record count.
  auto half = sampled([](double t) { return t < 15 ? 0.0 : 0.01 * std::sin(2.0 * t); }, 0.0, 30.0, 0.37);
  EXPECT_NEAR(armae(half, data, {15.5, 30.0}), 0.0, 1e-12);
  EXPECT_THROW(armae(model, data, {100.0, 200.0}), std::invalid_argument);
}

TEST(BestCommonShift, RecoversShiftOfSeveralGauges) {
  // Irregular signals (three components) at four gauges with different phases;
  // data = model delayed by 0.4321 s, with noise. The data sampling (0.13 s) is coarser than the answer.
  std::mt19937 engine(7);
  std::normal_distribution<double> noise(0.0, 0.0005);
  const double shift = 0.4321;
  std::vector<TimeSeries> model, data;
  for (int gauge = 0; gauge < 4; ++gauge) {
    auto f = [gauge](double t) {
      return 0.02 * std::sin(2.1 * t + gauge) + 0.01 * std::sin(4.7 * t + 2 * gauge) + 0.005 * std::sin(0.9 * t);
    };
    model.push_back(sampled(f, 0.0, 60.0, 0.01));
    TimeSeries d = sampled([&](double t) { return f(t - shift); }, 5.0, 50.0, 0.13);
    for (double& v : d.value) v += noise(engine);
    data.push_back(d);
  }
  EXPECT_NEAR(best_common_shift(model, data, 1.2, 0.1), shift, 2e-3);
  // Within a window too.
  EXPECT_NEAR(best_common_shift(model, data, 1.2, 0.05, {10.0, 30.0}), shift, 3e-3);
}

TEST(PhaseLag, DelayOfPeriodicSeries) {
  const double period = 2.02;
  auto a = sampled([&](double t) { return std::sin(2 * kPi * t / period) + 0.3 * std::sin(4 * kPi * t / period + 1); }, 0.0, 40.0, 0.01);
  for (double lag : {0.0, 0.05, -0.3, 0.9, -1.0}) {
    auto b = sampled([&](double t) {
      return 0.8 * (std::sin(2 * kPi * (t - lag) / period) + 0.3 * std::sin(4 * kPi * (t - lag) / period + 1));
    }, 0.3, 39.0, 0.0173);
    EXPECT_NEAR(phase_lag(a, b, period), lag, 1e-4) << lag;
  }
  // Period from a's zero crossings; a lag of 0.6 T is reported as -0.4 T.
  auto b = sampled([&](double t) { return std::sin(2 * kPi * (t - 0.6 * period) / period); }, 0.0, 40.0, 0.01);
  EXPECT_NEAR(phase_lag(a, b) / period, -0.4, 1e-3);
}

TEST(GodaSuzuki, RegularWaveReflectionCoefficient) {
  // Incident a cos(wt - kx) plus reflected Kr a cos(wt + kx + phi) at two gauges.
  const double depth = 0.5, period = 1.6, a = 0.03;
  const double omega = 2 * kPi / period;
  const double k = linear_wavenumber(omega, depth, g);
  const double length = 2 * kPi / k;
  for (double kr : {0.0, 0.03, 0.3, 0.9}) {
    for (double spacing_over_l : {0.1, 0.25, 0.4}) {
      const double x1 = 3.0, x2 = x1 + spacing_over_l * length;
      auto eta = [&](double x) {
        return [=](double t) { return a * std::cos(omega * t - k * x) + kr * a * std::cos(omega * t + k * x + 0.7); };
      };
      // 30.3 periods: not a whole number of periods (leakage handled by the Hann window).
      const auto g1 = sampled(eta(x1), 0.0, 30.3 * period, 0.02), g2 = sampled(eta(x2), 0.0, 30.3 * period, 0.02);
      const auto r = separate_incident_reflected(g1, x1, g2, x2, depth, g);
      EXPECT_NEAR(r.reflection_coefficient, kr, 0.01 * std::max(kr, 0.3)) << kr << " " << spacing_over_l;
      EXPECT_NEAR(r.incident_amplitude / a, 1.0, 0.01) << kr << " " << spacing_over_l;
      EXPECT_NEAR(r.reflected_amplitude / a, kr, 0.01) << kr << " " << spacing_over_l;
      // A short record (10.7 periods): frequency reassignment keeps the leakage
      // of a purely incident wave from reading as reflection (< 0.5%).
      const auto s1 = sampled(eta(x1), 0.0, 10.7 * period, 0.02), s2 = sampled(eta(x2), 0.0, 10.7 * period, 0.02);
      EXPECT_NEAR(separate_incident_reflected(s1, x1, s2, x2, depth, g).reflection_coefficient, kr,
                  0.005 + 0.01 * kr) << kr << " " << spacing_over_l;
    }
  }
}

TEST(GodaSuzuki, IrregularRecordAndSpacingLimits) {
  const double depth = 0.6;
  // Incident spectrum of 40 components; reflected with Kr = 0.25 and random phases.
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> phase(0.0, 2 * kPi);
  struct C { double a, w, k, p, q; };
  std::vector<C> components;
  double m0 = 0;
  for (int i = 0; i < 40; ++i) {
    const double f = 0.5 + 0.02 * i;
    const double w = 2 * kPi * f;
    const double amp = 0.01 * std::exp(-std::pow((f - 0.8) / 0.2, 2));
    components.push_back({amp, w, linear_wavenumber(w, depth, g), phase(engine), phase(engine)});
    m0 += amp * amp / 2;
  }
  auto eta = [&](double x) {
    return [&, x](double t) {
      double sum = 0;
      for (const auto& c : components) sum += c.a * (std::cos(c.w * t - c.k * x + c.p) + 0.25 * std::cos(c.w * t + c.k * x + c.q));
      return sum;
    };
  };
  const double x1 = 0.0, x2 = 0.5;  // L from 1.6 m to 6.3 m: spacing/L within [0.08, 0.31]
  const auto g1 = sampled(eta(x1), 0.0, 300.0, 0.05), g2 = sampled(eta(x2), 0.0, 300.0, 0.05);
  const auto r = separate_incident_reflected(g1, x1, g2, x2, depth, g);
  EXPECT_NEAR(r.reflection_coefficient, 0.25, 0.0025);
  EXPECT_NEAR(r.incident_hm0 / (4 * std::sqrt(m0)), 1.0, 0.01);
  EXPECT_GT(r.energy_fraction_used, 0.99);
  // Spacing of half a wavelength for a regular wave: singular, outside the valid range.
  const double period = 1.5, omega = 2 * kPi / period, k = linear_wavenumber(omega, depth, g);
  auto regular = [&](double x) { return [=](double t) { return 0.02 * std::cos(omega * t - k * x); }; };
  const double half = kPi / k;
  EXPECT_THROW(separate_incident_reflected(sampled(regular(0.0), 0, 60, 0.02), 0.0,
                                           sampled(regular(half), 0, 60, 0.02), half, depth, g),
               std::invalid_argument);
}

TEST(GodaSuzuki, SteepStokesWaveNeedsTheBandLimit) {
  // A purely incident second-order Stokes wave (the CIEM wave, a2/a = 0.2):
  // with the gauges 0.1 L apart its bound harmonic lies in the valid band and
  // reads as ~5% "reflection"; below 1.5/T the split is clean.
  const double d = 2.5, period = 4.25, a = 0.3, w = 2 * kPi / period;
  const double k = linear_wavenumber(w, d, g), length = 2 * kPi / k, kd = k * d;
  const double a2 = 0.25 * k * a * a * std::cosh(kd) * (2 + std::cosh(2 * kd)) / std::pow(std::sinh(kd), 3);
  auto eta = [&](double x) { return [=](double t) { return a * std::cos(k * x - w * t) + a2 * std::cos(2 * (k * x - w * t)); }; };
  const double x2 = 0.1 * length;
  const auto g1 = sampled(eta(0.0), 0.0, 200.0, 0.02), g2 = sampled(eta(x2), 0.0, 200.0, 0.02);
  EXPECT_GT(separate_incident_reflected(g1, 0.0, g2, x2, d, g).reflection_coefficient, 0.03);
  EXPECT_LT(separate_incident_reflected(g1, 0.0, g2, x2, d, g, {}, 0.0, 1.5 / period).reflection_coefficient, 0.005);
}
