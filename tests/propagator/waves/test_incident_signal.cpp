// Incident signals against wave theory (label: propagator).
#include <gtest/gtest.h>

#include <netcdf.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "hycoast/case_file.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/waves/analysis.hpp"
#include "hycoast/waves/incident_signal.hpp"

namespace {

using namespace hycoast::waves;
constexpr double kPi = 3.14159265358979323846;
constexpr double g = 9.81;

std::unique_ptr<IncidentSignal> signal_from(const std::string& toml, double depth,
                                            std::unique_ptr<hycoast::CaseFile>* keep = nullptr) {
  auto file = hycoast::CaseFile::from_string(toml, "test_case.toml");
  auto signal = make_incident_signal(file->root().table("wave"), depth, g);
  file->finish();
  if (keep) *keep = std::move(file);
  return signal;
}

// Complex Fourier amplitude of f at harmonic n of `period` over [t0, t0 + period].
double harmonic_amplitude(const std::function<double(double)>& f, double t0, double period, int n) {
  const int samples = 4096;
  double c = 0.0, s = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double t = t0 + period * i / samples;
    c += f(t) * std::cos(2 * kPi * n * t / period);
    s += f(t) * std::sin(2 * kPi * n * t / period);
  }
  return 2.0 * std::hypot(c, s) / samples;
}

// Integral of u over [-d, eta] by Gauss-Legendre (5 points) on 64 panels.
double depth_integral(const IncidentSignal& s, double t, double depth) {
  const double eta = s.elevation(t);
  const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
  const int panels = 64;
  const double h = (depth + eta) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = -depth + (p + 0.5) * h;
    for (int q = 0; q < 5; ++q) sum += 0.5 * h * w[q] * s.horizontal_velocity(t, mid + 0.5 * h * x[q]);
  }
  return sum;
}

}  // namespace

TEST(LinearWavenumber, ExactDispersionForAllDepths) {
  const double depth = 0.7;
  for (double kd : {1e-4, 0.01, 0.1, 0.5, 1.0, 2.0, 4.0, 10.0, 40.0, 300.0}) {
    const double k = kd / depth;
    const double omega = std::sqrt(g * k * std::tanh(kd));
    EXPECT_NEAR(linear_wavenumber(omega, depth, g) / k, 1.0, 1e-12) << "kd = " << kd;
  }
  // Limits: shallow water k = omega / sqrt(g d), deep water k = omega^2 / g.
  EXPECT_NEAR(linear_wavenumber(1e-3, 1.0, g), 1e-3 / std::sqrt(g), 1e-9);
  EXPECT_NEAR(linear_wavenumber(20.0, 10.0, g), 400.0 / g, 1e-9);
}

TEST(RegularWave, AmplitudePeriodAndZeroStart) {
  const double depth = 0.4, height = 0.02, period = 2.02;
  auto s = signal_from("[wave]\ntype = \"regular\"\nheight = 0.02\nperiod = 2.02\n", depth);
  EXPECT_EQ(s->characteristic_period(), period);
  EXPECT_EQ(s->elevation(0.0), 0.0);
  EXPECT_EQ(s->depth_averaged_velocity(0.0), 0.0);
  // Ramp: zero slope at the start (second order in t), full amplitude after 2 T.
  EXPECT_LT(std::abs(s->elevation(1e-3)), 1e-8);
  const double t0 = 3.0 * period;
  const auto eta = [&](double t) { return s->elevation(t); };
  EXPECT_NEAR(harmonic_amplitude(eta, t0, period, 1), 0.5 * height, 1e-9);
  EXPECT_NEAR(harmonic_amplitude(eta, t0, period, 2), 0.0, 1e-12);
  // eta = a sin(omega t) after the ramp.
  EXPECT_NEAR(s->elevation(t0 + 0.25 * period), 0.5 * height, 1e-12);
  // Zero-crossing analysis of the signal gives H and T.
  TimeSeries record;
  for (int i = 0; i <= 2000; ++i) {
    record.time.push_back(t0 + 0.01 * i);
    record.value.push_back(s->elevation(t0 + 0.01 * i));
  }
  const auto stats = zero_crossing_statistics(record);
  EXPECT_NEAR(stats.mean_height, height, 1e-6);
  EXPECT_NEAR(stats.mean_period, period, 1e-6);
}

TEST(RegularWave, VelocityProfileOfLinearTheory) {
  // Small amplitude (a/d = 1e-4): the stretched, flux-consistent profile is the
  // Airy profile a omega cosh(k(z+d))/sinh(kd) to O(a/d).
  const double depth = 1.0, period = 1.2;
  auto s = signal_from("[wave]\ntype = \"regular\"\nheight = 2e-4\nperiod = 1.2\nramp_periods = 0\n", depth);
  const double omega = 2 * kPi / period;
  const double k = linear_wavenumber(omega, depth, g);  // kd = 2.8
  const double a = 1e-4;
  const double crest = 10.25 * period;  // eta = a sin(omega t): crest at T/4
  EXPECT_NEAR(s->elevation(crest), a, 1e-15);
  for (double z : {-1.0, -0.75, -0.5, -0.25, -0.1, 0.0}) {
    const double airy = a * omega * std::cosh(k * (z + depth)) / std::sinh(k * depth);
    EXPECT_NEAR(s->horizontal_velocity(crest, z) / airy, 1.0, 2e-3) << "z = " << z;
    // A quarter period later (eta = 0) u = 0 at every depth.
    EXPECT_NEAR(s->horizontal_velocity(crest + 0.25 * period, z), 0.0, 1e-12);
  }
  // Depth-averaged velocity: the linear flux c eta spread over d + eta.
  const double c = omega / k;
  EXPECT_NEAR(s->depth_averaged_velocity(crest), c * a / (depth + a), 1e-15);
}

TEST(IncidentSignal, FluxConsistencyAndNoNetVolume) {
  // For every signal, integral of u over [-d, eta] = U (d + eta); for periodic
  // ones the mean flux over whole periods is zero (no net volume injected).
  const double depth = 0.5;
  const char* cases[] = {
      "[wave]\ntype = \"regular\"\nheight = 0.08\nperiod = 1.5\n",
      "[wave]\ntype = \"stokes2\"\nheight = 0.06\nperiod = 1.5\n",
      "[wave]\ntype = \"jonswap\"\nhm0 = 0.06\ntp = 1.5\ncomponents = 50\n",
      "[wave]\ntype = \"solitary\"\nheight = 0.1\n",
  };
  for (const char* text : cases) {
    auto s = signal_from(text, depth);
    for (double t : {3.1, 3.5, 4.2, 5.0, 6.66}) {
      const double total = depth + s->elevation(t);
      EXPECT_NEAR(depth_integral(*s, t, depth), s->depth_averaged_velocity(t) * total, 2e-6)
          << s->describe() << " t = " << t;
    }
  }
  for (int i = 0; i < 2; ++i) {
    auto s = signal_from(cases[i], depth);
    const double period = 1.5, t0 = 4 * period;
    double flux = 0.0, peak = 0.0;
    const int n = 3000;
    for (int j = 0; j < n; ++j) {
      const double t = t0 + 2 * period * j / n;
      const double q = s->depth_averaged_velocity(t) * (depth + s->elevation(t));
      flux += q / n;
      peak = std::max(peak, std::abs(q));
    }
    EXPECT_LT(std::abs(flux), 2e-3 * peak) << s->describe();  // O(a^3) for Stokes
  }
}

TEST(StokesSecondOrder, HarmonicAmplitudeAndCrestAsymmetry) {
  // Dean & Dalrymple (1991) eq. 11.30: eta2 = (pi H^2 / (8 L)) cosh kd (2 + cosh 2kd) / sinh^3 kd.
  const double depth = 2.5, height = 0.6, period = 4.25;  // the paper's CIEM wave
  auto s = signal_from("[wave]\ntype = \"stokes2\"\nheight = 0.6\nperiod = 4.25\n", depth);
  const double k = linear_wavenumber(2 * kPi / period, depth, g);
  const double length = 2 * kPi / k, kd = k * depth;
  const double eta2 = kPi * height * height / (8 * length) * std::cosh(kd) * (2 + std::cosh(2 * kd)) /
                      std::pow(std::sinh(kd), 3);
  const double t0 = 3 * period;
  const auto eta = [&](double t) { return s->elevation(t); };
  EXPECT_NEAR(harmonic_amplitude(eta, t0, period, 1), 0.5 * height, 1e-9);
  EXPECT_NEAR(harmonic_amplitude(eta, t0, period, 2), eta2, 1e-9);
  EXPECT_GT(eta2, 0.1 * 0.5 * height);  // a real second harmonic at this Ursell number
  // Crest above trough depth by 2 eta2: crest a + eta2, trough -a + eta2.
  double crest = -1, trough = 1;
  for (int i = 0; i < 4000; ++i) {
    crest = std::max(crest, eta(t0 + period * i / 4000.0));
    trough = std::min(trough, eta(t0 + period * i / 4000.0));
  }
  EXPECT_NEAR(crest, 0.5 * height + eta2, 1e-6);
  EXPECT_NEAR(trough, -0.5 * height + eta2, 1e-6);
  // Deep water: eta2 -> k a^2 / 2.
  auto deep = signal_from("[wave]\ntype = \"stokes2\"\nheight = 0.1\nperiod = 1.0\n", 20.0);
  const double kdeep = linear_wavenumber(2 * kPi, 20.0, g);
  const auto eta_deep = [&](double t) { return deep->elevation(t); };
  EXPECT_NEAR(harmonic_amplitude(eta_deep, 5.0, 1.0, 2) / (0.5 * kdeep * 0.05 * 0.05), 1.0, 1e-6);
  // The velocity's second harmonic at the bed: (3/4) a^2 omega k / sinh^4 kd (eq. 11.32).
  const double omega = 2 * kPi / period, a = 0.5 * height;
  const auto u_bed = [&](double t) { return s->horizontal_velocity(t, -depth); };
  EXPECT_NEAR(harmonic_amplitude(u_bed, t0, period, 2), 0.75 * a * a * omega * k / std::pow(std::sinh(kd), 4), 1e-9);
  EXPECT_NEAR(harmonic_amplitude(u_bed, t0, period, 1), a * omega / std::sinh(kd), 1e-9);
}

TEST(StokesSecondOrder, RejectsShallowWaterOutsideTheTheory) {
  try {
    signal_from("[wave]\ntype = \"stokes2\"\nheight = 0.1\nperiod = 8.0\n", 0.5);
    FAIL() << "expected an InputError";
  } catch (const hycoast::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wave.height"), std::string::npos) << e.what();
  }
}

TEST(SpectralWave, JonswapReproducibleHm0AndPeak) {
  const double depth = 0.6, hm0 = 0.08, tp = 1.6;
  const std::string text =
      "[wave]\ntype = \"jonswap\"\nhm0 = 0.08\ntp = 1.6\ngamma = 3.3\nf_min = 0.3\nf_max = 2.0\n"
      "components = 340\nseed = 42\nramp_periods = 0\n";
  auto a = signal_from(text, depth), b = signal_from(text, depth);
  auto c = signal_from("[wave]\ntype = \"jonswap\"\nhm0 = 0.08\ntp = 1.6\nf_min = 0.3\nf_max = 2.0\n"
                       "components = 340\nseed = 43\nramp_periods = 0\n", depth);
  EXPECT_EQ(a->elevation(12.345), b->elevation(12.345));
  EXPECT_EQ(a->horizontal_velocity(12.345, -0.3), b->horizontal_velocity(12.345, -0.3));
  EXPECT_NE(a->elevation(12.345), c->elevation(12.345));
  EXPECT_EQ(a->characteristic_period(), tp);
  // A long record (1000 s, about 600 Tp) that is not a whole repeat of the
  // signal (2/df = 400 s, over which the variance would be exact).
  TimeSeries record;
  const double dt = 0.1;
  for (int i = 0; i < 10000; ++i) {
    record.time.push_back(i * dt);
    record.value.push_back(a->elevation(i * dt));
  }
  EXPECT_NEAR(spectral_hm0(record) / hm0, 1.0, 0.02);
  const auto stats = zero_crossing_statistics(record);
  EXPECT_GT(stats.wave_count, 500);
  // Peak: the 0.04 Hz band of most energy is centred within 0.02 Hz of 1/Tp.
  double best = 0, peak = 0;
  for (double f = 0.32; f < 1.98; f += 0.005) {
    const double band = spectral_hm0(record, {}, f - 0.02, f + 0.02);
    if (band > best) best = band, peak = f;
  }
  EXPECT_NEAR(peak, 1.0 / tp, 0.02);
}

TEST(SpectralWave, PiersonMoskowitzHm0AndBroaderPeak) {
  auto pm = signal_from("[wave]\ntype = \"pierson_moskowitz\"\nhm0 = 0.1\ntp = 2.0\ncomponents = 200\nramp_periods = 0\n", 1.0);
  TimeSeries record;
  // The record repeats after 2/df = 2 * 200 / 1.25 = 320 s: over one repeat the variance is exact.
  for (int i = 0; i < 6400; ++i) record.time.push_back(i * 0.05), record.value.push_back(pm->elevation(i * 0.05));
  EXPECT_NEAR(spectral_hm0(record) / 0.1, 1.0, 0.01);
  // PM is broader than JONSWAP (gamma 3.3): less energy within +-10% of fp.
  auto js = signal_from("[wave]\ntype = \"jonswap\"\nhm0 = 0.1\ntp = 2.0\ncomponents = 200\nramp_periods = 0\n", 1.0);
  TimeSeries jrecord;
  for (int i = 0; i < 6400; ++i) jrecord.time.push_back(i * 0.05), jrecord.value.push_back(js->elevation(i * 0.05));
  const double pm_core = spectral_hm0(record, {}, 0.45, 0.55), js_core = spectral_hm0(jrecord, {}, 0.45, 0.55);
  EXPECT_GT(js_core, 1.2 * pm_core);
}

TEST(SpectralWave, BadRangesNameTheKey) {
  try {
    signal_from("[wave]\ntype = \"jonswap\"\nhm0 = 0.1\ntp = 2.0\nf_min = 0.6\nf_max = 0.4\n", 1.0);
    FAIL();
  } catch (const hycoast::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test_case.toml: wave.f_max"), std::string::npos) << e.what();
  }
  try {
    signal_from("[wave]\ntype = \"jonswap\"\nhm0 = 0.1\ntp = 2.0\ngama = 3\n", 1.0);
    FAIL();
  } catch (const hycoast::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wave.gama"), std::string::npos) << e.what();
  }
  try {
    signal_from("[wave]\nhm0 = 0.1\ntp = 2.0\n", 1.0);
    FAIL();
  } catch (const hycoast::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wave.type: missing"), std::string::npos) << e.what();
  }
  try {
    signal_from("[wave]\ntype = \"cnoidal\"\n", 1.0);
    FAIL();
  } catch (const hycoast::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wave.type"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("solitary"), std::string::npos) << e.what();
  }
}

TEST(FileSignal, CsvRecordReproducedWithLinearVelocities) {
  // A regular wave written to CSV (whole periods) is read back: the elevation
  // through the samples, the velocity equal to the regular signal's.
  const double depth = 0.4, period = 1.25;
  auto regular = signal_from("[wave]\ntype = \"regular\"\nheight = 0.01\nperiod = 1.25\nramp_periods = 0\n", depth);
  const std::string path = std::string(HYCOAST_BINARY_DIR) + "/tests/waves_signal.csv";
  {
    std::ofstream out(path);
    out << "t [s], eta [m]\n# written by the test\n";
    out.precision(17);
    for (int i = 0; i < 20 * 50; ++i) out << i * 0.025 << ", " << regular->elevation(i * 0.025) << "\n";
  }
  auto file = signal_from("[wave]\ntype = \"file\"\npath = \"" + path + "\"\nramp_periods = 0\n", depth);
  EXPECT_NEAR(file->characteristic_period(), period, 1e-9);
  for (int i = 0; i < 1000; i += 37) EXPECT_NEAR(file->elevation(i * 0.025), regular->elevation(i * 0.025), 1e-12);
  for (double t : {3.0101, 7.777, 11.1}) {
    EXPECT_NEAR(file->elevation(t), regular->elevation(t), 2e-3 * 0.005);  // between samples: cubic
    for (double z : {-0.4, -0.2, -0.05, 0.0}) {
      EXPECT_NEAR(file->horizontal_velocity(t, z), regular->horizontal_velocity(t, z), 5e-3 * 0.03) << t << " " << z;
    }
    EXPECT_NEAR(file->depth_averaged_velocity(t), regular->depth_averaged_velocity(t), 2e-3 * 0.03);
  }
  EXPECT_EQ(file->elevation(-1.0), 0.0);   // before the record
  EXPECT_EQ(file->elevation(100.0), 0.0);  // after it
  std::remove(path.c_str());
}

TEST(FileSignal, NetcdfRecord) {
  const std::string path = std::string(HYCOAST_BINARY_DIR) + "/tests/waves_signal.nc";
  int nc, dim, tv, ev;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc), NC_NOERR);
  nc_def_dim(nc, "time", NC_UNLIMITED, &dim);
  nc_def_var(nc, "time", NC_DOUBLE, 1, &dim, &tv);
  nc_def_var(nc, "eta", NC_DOUBLE, 1, &dim, &ev);
  nc_put_att_text(nc, tv, "units", 1, "s");
  nc_put_att_text(nc, ev, "units", 1, "m");
  nc_enddef(nc);
  std::vector<double> t(400), e(400);
  for (int i = 0; i < 400; ++i) t[i] = 10.0 + 0.05 * i, e[i] = 0.02 * std::sin(2 * kPi * 0.05 * i / 2.0) + 0.003;
  size_t start = 0, count = 400;
  nc_put_vara_double(nc, tv, &start, &count, t.data());
  nc_put_vara_double(nc, ev, &start, &count, e.data());
  nc_close(nc);
  auto s = signal_from("[wave]\ntype = \"file\"\npath = \"" + path + "\"\nramp_periods = 0\n", 0.5);
  EXPECT_NEAR(s->characteristic_period(), 2.0, 1e-9);
  // The mean (3 mm) is removed: the record is what drives waves, not a level change.
  EXPECT_NEAR(s->elevation(10.0 + 0.05 * 17), e[17] - 0.003, 1e-12);
  std::remove(path.c_str());
}

TEST(FileSignal, ErrorsNameFileLineAndColumn) {
  const std::string path = std::string(HYCOAST_BINARY_DIR) + "/tests/waves_bad.csv";
  {
    std::ofstream out(path);
    out << "t,eta\n0,0\n0.1,0.01\n0.2,abc\n";
  }
  try {
    signal_from("[wave]\ntype = \"file\"\npath = \"" + path + "\"\n", 0.5);
    FAIL();
  } catch (const hycoast::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("line 4 column 2 (eta)"), std::string::npos) << m;
  }
  {
    std::ofstream out(path);
    out << "0,0\n0.1,0.01\n0.1,0.02\n";
  }
  try {
    signal_from("[wave]\ntype = \"file\"\npath = \"" + path + "\"\n", 0.5);
    FAIL();
  } catch (const hycoast::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3 column 1 (t): expected strictly increasing"), std::string::npos) << e.what();
  }
  try {
    signal_from("[wave]\ntype = \"file\"\npath = \"/nonexistent/record.csv\"\n", 0.5);
    FAIL();
  } catch (const hycoast::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/record.csv"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(SolitaryWave, PeakWidthAndCelerity) {
  const double depth = 0.3, height = 0.03;  // A/d = 0.1
  auto s = signal_from("[wave]\ntype = \"solitary\"\nheight = 0.03\nt0 = 5.0\n", depth);
  const double c = std::sqrt(g * (depth + height));
  EXPECT_NEAR(s->elevation(5.0), height, 1e-15);
  EXPECT_NEAR(s->depth_averaged_velocity(5.0), c * height / (depth + height), 1e-15);
  EXPECT_NEAR(s->horizontal_velocity(5.0, -0.2), c * height / (depth + height), 1e-15);
  // Half height at |t - t0| = acosh(sqrt 2) / (K c), K = sqrt(3 H / (4 d^3)).
  const double half = std::acosh(std::sqrt(2.0)) / (std::sqrt(3 * height / (4 * depth * depth * depth)) * c);
  EXPECT_NEAR(s->elevation(5.0 + half), 0.5 * height, 1e-12);
  EXPECT_NEAR(s->elevation(5.0 - half), 0.5 * height, 1e-12);
  // Duration: eta > 1% H for characteristic_period().
  EXPECT_NEAR(s->elevation(5.0 + 0.5 * s->characteristic_period()), 0.01 * height, 1e-12);
  // x0 = -2 m: the crest reaches x = 0 after 2 / c.
  auto x0 = signal_from("[wave]\ntype = \"solitary\"\nheight = 0.03\nx0 = -2.0\n", depth);
  EXPECT_NEAR(x0->elevation(2.0 / c), height, 1e-12);
  // Default: a still start, eta(0) = 1e-4 H.
  auto d = signal_from("[wave]\ntype = \"solitary\"\nheight = 0.03\n", depth);
  EXPECT_NEAR(d->elevation(0.0), 1e-4 * height, 1e-10 * height);
}

TEST(FileSignal, PrimeLengthRecordIsFast) {
  // 100003 samples (a prime): padded to an FFT length with small factors, so
  // building the signal takes well under a second instead of minutes.
  const std::string path = std::string(HYCOAST_BINARY_DIR) + "/tests/waves_prime.csv";
  double mean = 0.0;
  {
    std::ofstream out(path);
    out.precision(12);
    for (int i = 0; i < 100003; ++i) {
      out << i * 0.01 << " " << 0.01 * std::sin(2 * kPi * i * 0.01 / 1.7) << "\n";
      mean += 0.01 * std::sin(2 * kPi * i * 0.01 / 1.7) / 100003;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  auto s = signal_from("[wave]\ntype = \"file\"\npath = \"" + path + "\"\nramp_periods = 0\n", 0.5);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 10.0);  // O(N^2) would take minutes
  EXPECT_NEAR(s->characteristic_period(), 1.7, 0.01);
  EXPECT_NEAR(s->elevation(0.01 * 5000), 0.01 * std::sin(2 * kPi * 50.0 / 1.7) - mean, 1e-9);
  std::remove(path.c_str());
}

TEST(LayerVelocities, LayerMeansIntegrateToTheFlux) {
  // Unequal layers; for every signal the thickness-weighted layer means equal
  // the depth-averaged velocity, and the exact layer means of the linear
  // signals equal the quadrature of their profile (the base-class default).
  const double depth = 0.5;
  const std::vector<double> sigma{-1.0, -0.7, -0.4, -0.15, 0.0};
  const char* cases[] = {
      "[wave]\ntype = \"regular\"\nheight = 0.08\nperiod = 1.5\n",
      "[wave]\ntype = \"jonswap\"\nhm0 = 0.06\ntp = 1.5\ncomponents = 150\n",
      "[wave]\ntype = \"stokes2\"\nheight = 0.06\nperiod = 1.5\n",
      "[wave]\ntype = \"solitary\"\nheight = 0.1\n",
  };
  for (const char* text : cases) {
    auto s = signal_from(text, depth);
    EXPECT_EQ(s->still_water_depth(), depth);
    const auto layers = s->layer_velocities(sigma);
    const auto quadrature = s->IncidentSignal::layer_velocities(sigma);
    ASSERT_EQ(layers->layer_count(), 4u);
    for (double t : {0.0, 1.3, 3.1, 4.2, 5.0, 6.66}) {
      std::vector<double> u(4), uq(4);
      layers->evaluate(t, u.data());
      quadrature->evaluate(t, uq.data());
      double mean = 0.0, scale = 1e-12;
      for (int k = 0; k < 4; ++k) {
        mean += (sigma[k + 1] - sigma[k]) * u[k];
        scale = std::max(scale, std::abs(u[k]));
      }
      EXPECT_NEAR(mean, s->depth_averaged_velocity(t), 1e-5 * scale) << s->describe() << " t = " << t;
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(u[k], uq[k], 1e-4 * scale) << s->describe() << " t = " << t << " k " << k;
    }
  }
  auto s = signal_from(cases[0], depth);
  EXPECT_THROW(s->layer_velocities({-1.0, -0.5}), std::invalid_argument);
  EXPECT_THROW(s->layer_velocities({-1.0, 0.2, 0.0}), std::invalid_argument);
}
