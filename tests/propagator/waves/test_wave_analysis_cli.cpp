// The wave_analysis tool on CF timeSeries gauge files (label: propagator).
#include <gtest/gtest.h>

#include <netcdf.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <regex>
#include <string>
#include <vector>

#include "hycoast/timeseries_writer.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Gauge {
  std::string name;
  double x;
  std::function<double(double)> eta;
};

// A CF-1.10 orthogonal timeSeries file: eta(station, time), station names with
// cf_role = timeseries_id, x(station).
void write_gauges(const std::string& path, const std::vector<Gauge>& gauges, double t0, double dt, int steps,
                  const char* eta_units = "m") {
  int nc, station_dim, time_dim, strlen_dim, name_var, x_var, time_var, eta_var;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc), NC_NOERR);
  nc_def_dim(nc, "station", gauges.size(), &station_dim);
  nc_def_dim(nc, "time", steps, &time_dim);
  nc_def_dim(nc, "name_strlen", 16, &strlen_dim);
  int name_dims[2] = {station_dim, strlen_dim};
  nc_def_var(nc, "station_name", NC_CHAR, 2, name_dims, &name_var);
  nc_put_att_text(nc, name_var, "cf_role", 13, "timeseries_id");
  nc_def_var(nc, "x", NC_DOUBLE, 1, &station_dim, &x_var);
  nc_def_var(nc, "time", NC_DOUBLE, 1, &time_dim, &time_var);
  nc_put_att_text(nc, time_var, "units", 1, "s");
  int eta_dims[2] = {station_dim, time_dim};
  nc_def_var(nc, "eta", NC_DOUBLE, 2, eta_dims, &eta_var);
  nc_put_att_text(nc, eta_var, "units", std::string(eta_units).size(), eta_units);
  nc_enddef(nc);
  std::vector<char> names(gauges.size() * 16, '\0');
  std::vector<double> x, time, eta;
  for (std::size_t s = 0; s < gauges.size(); ++s) {
    gauges[s].name.copy(names.data() + 16 * s, 16);
    x.push_back(gauges[s].x);
  }
  for (int i = 0; i < steps; ++i) time.push_back(t0 + i * dt);
  for (const auto& gauge : gauges) {
    for (double t : time) eta.push_back(gauge.eta(t));
  }
  nc_put_var_text(nc, name_var, names.data());
  nc_put_var_double(nc, x_var, x.data());
  nc_put_var_double(nc, time_var, time.data());
  nc_put_var_double(nc, eta_var, eta.data());
  nc_close(nc);
}

// The same through the project's own gauge writer: eta(time, station), NC_STRING names.
void write_gauges_with_writer(const std::string& path, const std::vector<Gauge>& gauges, double t0, double dt,
                              int steps) {
  std::vector<hycoast::TimeseriesStation> stations;
  for (const auto& gauge : gauges) stations.push_back({gauge.name, gauge.x, 0.0});
  hycoast::TimeseriesWriter writer(path, stations, {{"eta", "surface elevation", "sea_surface_height_above_mean_sea_level", "m"}},
                                   {{"title", "test gauges"}});
  for (int i = 0; i < steps; ++i) {
    std::vector<double> values;
    for (const auto& gauge : gauges) values.push_back(gauge.eta(t0 + i * dt));
    writer.append(t0 + i * dt, values);
  }
  writer.close();
}

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& arguments) {
  const std::string command = std::string(HYCOAST_WAVE_ANALYSIS) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// The number after "key": in the n-th gauge object (0-based) of the JSON.
double gauge_value(const std::string& json, int gauge, const std::string& key) {
  std::size_t at = json.find("\"gauges\"");
  for (int i = 0; i <= gauge; ++i) at = json.find("{\"name\"", at + 1);
  std::smatch m;
  const std::string rest = json.substr(at);
  if (!std::regex_search(rest, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+|null)"))) return NAN;
  return m[1] == "null" ? NAN : std::stod(m[1]);
}

const std::string dir = std::string(HYCOAST_BINARY_DIR) + "/tests/";

}  // namespace

TEST(WaveAnalysisCli, MetricsPerGaugeWithFittedShift) {
  const double period = 1.5, a = 0.02, lag = 0.3;
  auto wave = [=](double amplitude, double phase) {
    return [=](double t) { return amplitude * std::sin(2 * kPi * t / period + phase) + 0.2 * amplitude * std::sin(4 * kPi * t / period); };
  };
  // Reference: 3 gauges. Model: the same waves 0.3 s late, 10% higher at G2, and a gauge paired by x only.
  write_gauges(dir + "waves_reference.nc", {{"G1", 5.0, wave(a, 0)}, {"G2", 7.0, wave(a, 1)}, {"G3", 9.0, wave(a, 2)}}, 0.0, 0.05, 800);
  auto late = [=](std::function<double(double)> f) { return [=](double t) { return f(t - lag); }; };
  write_gauges_with_writer(dir + "waves_model.nc",
                           {{"G1", 5.0, late(wave(a, 0))}, {"G2", 7.0, late(wave(1.1 * a, 1))}, {"other", 9.0, late(wave(a, 2))}},
                           0.0, 0.01, 4000);
  // Without a shift: the phase lag is the delay.
  auto r = run(dir + "waves_model.nc " + dir + "waves_reference.nc --window 5 35 --period 1.5");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NEAR(gauge_value(r.output, 0, "phase_lag"), lag, 1e-3) << r.output;
  EXPECT_NEAR(gauge_value(r.output, 0, "phase_lag_periods"), lag / period, 1e-3);
  EXPECT_NEAR(gauge_value(r.output, 1, "height_ratio"), 1.1, 2e-3);
  EXPECT_NEAR(gauge_value(r.output, 2, "x"), 9.0, 1e-12);  // "other" paired with G3 by x
  EXPECT_GT(gauge_value(r.output, 0, "armae"), 0.5);
  // With the fitted common shift the model lines up: ARMAE ~ 0 except the 10% at G2.
  r = run(dir + "waves_model.nc " + dir + "waves_reference.nc --window 5 35 --fit-shift 0.7");
  ASSERT_EQ(r.status, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("\"shift\": (-?[0-9.eE+-]+)")));
  EXPECT_NEAR(std::stod(m[1]), -lag, 2e-3);
  EXPECT_LT(gauge_value(r.output, 0, "armae"), 0.01);
  EXPECT_NEAR(gauge_value(r.output, 1, "armae"), 0.1, 0.01);
  EXPECT_NEAR(gauge_value(r.output, 0, "phase_lag"), 0.0, 2e-3);
  EXPECT_NE(r.output.find("wave_analysis: 3 gauge pairs"), std::string::npos);
}

TEST(WaveAnalysisCli, BadInputExitsWithStatus2) {
  write_gauges(dir + "waves_cm.nc", {{"G1", 5.0, [](double t) { return std::sin(t); }}}, 0.0, 0.1, 100, "cm");
  auto r = run(dir + "waves_cm.nc " + dir + "waves_cm.nc");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("waves_cm.nc: eta: expected units \"m\""), std::string::npos) << r.output;
  r = run(dir + "does_not_exist.nc " + dir + "waves_cm.nc");
  EXPECT_EQ(r.status, 2) << r.output;
  r = run("--window 3 1 " + dir + "waves_cm.nc " + dir + "waves_cm.nc");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(run("--help").status, 0);
  EXPECT_EQ(run("--version").status, 0);
}

TEST(WaveAnalysisCli, TextGaugesInCentimetresPairedByX) {
  // Measured gauges as digitised text (cm, irregular times), paired with model gauges by x.
  const double period = 2.02;
  auto wave = [=](double t) { return 0.01 * std::sin(2 * kPi * t / period); };
  write_gauges_with_writer(dir + "waves_model_text.nc", {{"x10.5", 10.5, wave}, {"x12.5", 12.5, wave}}, 0.0, 0.01, 4000);
  for (const char* name : {"WG4", "WG5"}) {
    std::FILE* f = std::fopen((dir + "waves_" + name + ".txt").c_str(), "w");
    std::fprintf(f, "time [s]  eta [cm]\n");
    for (int i = 0; i < 68; ++i) {
      const double t = 33.0 + 0.09 * i + 0.02 * std::sin(i);  // irregular sampling, shifted origin
      std::fprintf(f, "%.6f %.6f\n", t, 100.0 * wave(t - 33.0 + 0.25));
    }
    std::fclose(f);
  }
  auto r = run(dir + "waves_model_text.nc --text-gauge WG4@10.5=" + dir + "waves_WG4.txt --text-gauge WG5@12.5=" + dir +
               "waves_WG5.txt --text-scale 0.01 --fit-shift 1.0 --shift-resolution 0.02");
  ASSERT_EQ(r.status, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("\"shift\": (-?[0-9.eE+-]+)")));
  // data(t) = model(t - 33 + 0.25): shift 33 - 0.25 modulo the period, within +-1 s: 32.75 - 16 T = 0.43 s.
  EXPECT_NEAR(std::stod(m[1]), 32.75 - 16 * period, 2e-3) << r.output;
  EXPECT_LT(gauge_value(r.output, 0, "armae"), 0.01) << r.output;
  EXPECT_LT(gauge_value(r.output, 1, "armae"), 0.01) << r.output;
  r = run(dir + "waves_model_text.nc --text-gauge WG4=" + dir + "missing.txt");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("missing.txt"), std::string::npos) << r.output;
}

TEST(PlotGaugesScript, WritesFigureAndRejectsBadFile) {
  // plot_gauges.py overlays the files of the first test (Debian's python3).
  const std::string script = std::string(HYCOAST_PYTHON) + " " + HYCOAST_SOURCE_DIR + "/scripts/plot_gauges.py ";
  const std::string png = dir + "waves_gauges.png";
  std::remove(png.c_str());
  auto run_script = [](const std::string& command) {
    const int status = std::system((command + " > /dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  write_gauges_with_writer(dir + "waves_plot.nc", {{"G1", 1.0, [](double t) { return 0.01 * std::sin(t); }}}, 0.0, 0.05, 200);
  ASSERT_EQ(run_script(script + dir + "waves_plot.nc " + dir + "waves_plot.nc --shift 0 --shift 0.5 --output " + png), 0);
  std::FILE* f = std::fopen(png.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  unsigned char magic[4] = {0, 0, 0, 0};
  EXPECT_EQ(std::fread(magic, 1, 4, f), 4u);
  std::fclose(f);
  EXPECT_EQ(magic[1], 'P');
  EXPECT_EQ(magic[2], 'N');
  EXPECT_EQ(run_script(script + dir + "waves_WG4.txt.nope --output " + png), 2);
  // plot_wave_statistics.py on a table in the propagator's statistics format.
  const std::string stats = std::string(HYCOAST_PYTHON) + " " + HYCOAST_SOURCE_DIR + "/scripts/plot_wave_statistics.py ";
  const std::string table = dir + "waves_statistics.csv";
  f = std::fopen(table.c_str(), "w");
  std::fprintf(f, "# statistics\nx_m,bed_z_m,wave_count,mean_height_m,significant_height_m,rms_height_m,max_height_m,"
                  "mean_period_s,significant_period_s,setup_m\n");
  for (int i = 0; i <= 20; ++i) std::fprintf(f, "%d,-0.4,10,0.02,0.021,0.02,0.022,2.02,2.02,0.0001\n", i);
  std::fclose(f);
  std::remove(png.c_str());
  EXPECT_EQ(run_script(stats + table + " --output " + png), 0);
  f = std::fopen(png.c_str(), "rb");
  EXPECT_NE(f, nullptr);
  if (f) std::fclose(f);
  f = std::fopen(table.c_str(), "w");
  std::fprintf(f, "x_m,bed_z_m\n0,-0.4\n");
  std::fclose(f);
  EXPECT_EQ(run_script(stats + table + " --output " + png), 2);
}

TEST(WaveAnalysisCli, ReflectionOfTwoGauges) {
  // Incident 2 cm waves and 20% reflection, gauges 0.6 m apart in 0.5 m depth (T = 1.6 s, L = 3.1 m).
  const double depth = 0.5, period = 1.6, omega = 2 * kPi / period, g = 9.81;
  double k = omega * omega / g;
  for (int i = 0; i < 100; ++i) k = omega * omega / (g * std::tanh(k * depth));
  auto at = [=](double x) {
    return [=](double t) { return 0.02 * std::cos(omega * t - k * x) + 0.004 * std::cos(omega * t + k * x + 1.0); };
  };
  write_gauges_with_writer(dir + "waves_reflection.nc", {{"B", 4.6, at(4.6)}, {"A", 4.0, at(4.0)}}, 0.0, 0.02, 3000);
  auto r = run(dir + "waves_reflection.nc --reflection A B --depth 0.5 --window 5 55");
  ASSERT_EQ(r.status, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("\"reflection_coefficient\": ([0-9.eE+-]+)")));
  EXPECT_NEAR(std::stod(m[1]), 0.2, 0.002) << r.output;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("\"incident_amplitude\": ([0-9.eE+-]+)")));
  EXPECT_NEAR(std::stod(m[1]), 0.02, 2e-4) << r.output;
  EXPECT_EQ(run(dir + "waves_reflection.nc --reflection A C --depth 0.5").status, 2);
  EXPECT_EQ(run(dir + "waves_reflection.nc --reflection A B").status, 2);
}

TEST(WaveAnalysisCli, OptionsFromTomlFile) {
  auto wave = [](double t) { return 0.01 * std::sin(2 * kPi * t / 1.2); };
  write_gauges_with_writer(dir + "waves_config_model.nc", {{"G", 1.0, [=](double t) { return wave(t - 0.2); }}}, 0.0, 0.01, 3000);
  write_gauges_with_writer(dir + "waves_config_reference.nc", {{"G", 1.0, wave}}, 0.0, 0.05, 600);
  const std::string config = dir + "waves_analysis.toml";
  std::FILE* f = std::fopen(config.c_str(), "w");
  std::fprintf(f, "model = \"%swaves_config_model.nc\"\nreference = \"%swaves_config_reference.nc\"\n"
                  "fit-shift = 0.5\nwindow = [5.0, 25.0]\n", dir.c_str(), dir.c_str());
  std::fclose(f);
  auto r = run("--config " + config);
  ASSERT_EQ(r.status, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("\"shift\": (-?[0-9.eE+-]+)")));
  EXPECT_NEAR(std::stod(m[1]), -0.2, 2e-3) << r.output;
  f = std::fopen(config.c_str(), "w");
  std::fprintf(f, "model = \"%swaves_config_model.nc\"\nfit-shfit = 0.5\n", dir.c_str());
  std::fclose(f);
  r = run("--config " + config);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("fit-shfit"), std::string::npos) << r.output;
}
