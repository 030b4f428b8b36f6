// Round trip of the boundary file, its CF/ACDD metadata, and the helpers the
// SPH stage uses (time interpolation, sigma mapping, exact time integral).
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cstring>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

#include "boundary_fixture.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/timeseries_writer.hpp"

using namespace hycoast;
using namespace hycoast::boundary;

namespace {

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

TEST(BoundaryFile, RoundTripOf10000RecordsIsBitIdentical) {
  test::WaveFixture wave;
  wave.stations = 3;
  wave.layers = 5;
  wave.records = 10000;
  wave.has_v = true;
  const BoundaryData written = wave.make();
  test::TempPath file("roundtrip");
  write_file(file.path, written);
  const BoundaryData read = read_file(file.path);

  EXPECT_TRUE(bit_identical(read.time, written.time));
  EXPECT_TRUE(bit_identical(read.eta, written.eta));
  EXPECT_TRUE(bit_identical(read.u, written.u));
  EXPECT_TRUE(bit_identical(read.v, written.v));
  EXPECT_TRUE(bit_identical(read.w, written.w));
  EXPECT_TRUE(bit_identical(read.z_interface, written.z_interface));
  EXPECT_TRUE(bit_identical(read.header.sigma_interfaces, written.header.sigma_interfaces));
  EXPECT_TRUE(bit_identical(read.header.bed_x, written.header.bed_x));
  EXPECT_TRUE(bit_identical(read.header.bed_z, written.header.bed_z));
  ASSERT_EQ(read.header.station_count(), 3u);
  for (std::size_t s = 0; s < 3; ++s) {
    EXPECT_EQ(read.header.stations[s].name, written.header.stations[s].name);
    EXPECT_EQ(read.header.stations[s].x, written.header.stations[s].x);
    EXPECT_EQ(read.header.stations[s].y, written.header.stations[s].y);
    EXPECT_EQ(read.header.stations[s].depth, written.header.stations[s].depth);
  }
  EXPECT_TRUE(read.header.has_v);
  const Provenance& p = read.header.provenance;
  const Provenance& q = written.header.provenance;
  EXPECT_EQ(p.case_text, q.case_text);
  EXPECT_EQ(p.case_sha256, sha256_hex(q.case_text));
  EXPECT_EQ(p.title, q.title);
  EXPECT_EQ(p.summary, q.summary);
  EXPECT_EQ(p.history, q.history);
  EXPECT_EQ(p.source, q.source);
  EXPECT_EQ(p.date_created, q.date_created);
  EXPECT_EQ(p.gravity, q.gravity);
  EXPECT_EQ(p.density, q.density);
  EXPECT_EQ(p.hybridization_x, q.hybridization_x);
  EXPECT_EQ(p.flat_extension_length, q.flat_extension_length);
  EXPECT_EQ(p.sponge_length, q.sponge_length);
  EXPECT_EQ(p.output_interval, q.output_interval);
  EXPECT_EQ(p.incident_only, q.incident_only);
}

namespace {

// stdout of a shell command, and its exit status.
std::string capture(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int s = pclose(pipe);
  if (status) *status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return out;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

}  // namespace

TEST(BoundaryFile, StreamsAcrossSeveralChunksBitIdentical) {
  // 32 stations x 31 layers: 8 KiB per record, so 4 MiB chunks hold 512
  // records and 1200 records span 2 full chunks and a partial one.
  test::WaveFixture wave;
  wave.stations = 32;
  wave.layers = 31;
  wave.records = 1200;
  const BoundaryData written = wave.make();
  test::TempPath file("chunks");
  write_file(file.path, written);
  const BoundaryData read = read_file(file.path);
  EXPECT_TRUE(bit_identical(read.time, written.time));
  EXPECT_TRUE(bit_identical(read.eta, written.eta));
  EXPECT_TRUE(bit_identical(read.u, written.u));
  EXPECT_TRUE(bit_identical(read.w, written.w));
  EXPECT_TRUE(bit_identical(read.z_interface, written.z_interface));
  EXPECT_FALSE(read.header.has_v);
  EXPECT_TRUE(read.v.empty());
  // Chunked along time, whole stations and interfaces in each chunk.
  const std::string dump = capture("ncdump -hs '" + file.path + "'");
  EXPECT_NE(dump.find("u:_ChunkSizes = 512, 32, 31 ;"), std::string::npos) << dump;
  EXPECT_NE(dump.find("z_interface:_ChunkSizes = 512, 32, 32 ;"), std::string::npos) << dump;
}

TEST(BoundaryFile, NcdumpShowsTheCfAndAcddAttributes) {
  test::WaveFixture wave;
  test::TempPath file("ncdump");
  write_file(file.path, wave.make());
  int status = -1;
  const std::string dump = capture("ncdump -h '" + file.path + "'", &status);
  ASSERT_EQ(status, 0) << dump;
  for (const char* expected : {
           ":Conventions = \"CF-1.10, ACDD-1.3\" ;", ":featureType = \"timeSeriesProfile\" ;",
           ":title = \"format test: linear wave\" ;", ":summary = ", ":history = ", ":source = ",
           ":date_created = \"2026-12-12T06:00:00Z\" ;", ":keywords = ", ":hycoast_format_version = 1 ;",
           ":hycoast_case_file = ", ":hycoast_case_file_sha256 = ", ":hycoast_gravity = 9.81 ;",
           ":hycoast_density = 1000. ;", ":hycoast_hybridization_x = 10. ;", ":hycoast_flat_extension_length = 6. ;",
           ":hycoast_sponge_length = 4. ;", ":hycoast_output_interval = 0.05 ;", ":hycoast_incident_only = 1 ;",
           ":time_coverage_duration = \"PT9.95S\" ;", "time = UNLIMITED ;", "interface = 5 ;", "layer = 4 ;",
           "time:units = \"seconds since 2000-01-01 00:00:00\" ;", "time:standard_name = \"time\" ;",
           "station_name:cf_role = \"timeseries_id\" ;", "sigma:standard_name = \"ocean_sigma_coordinate\" ;",
           "sigma:formula_terms = \"sigma: sigma eta: eta depth: depth\" ;", "sigma:bounds = \"sigma_bounds\" ;",
           "sigma_interface:formula_terms = \"sigma: sigma_interface eta: eta depth: depth\" ;",
           "depth:standard_name = \"sea_floor_depth_below_mean_sea_level\" ;", "u:units = \"m s-1\" ;",
           "w:units = \"m s-1\" ;", "eta:units = \"m\" ;", "z_interface:units = \"m\" ;", "bed_x:units = \"m\" ;",
           "bed_z:units = \"m\" ;", "sigma:units = \"1\" ;"}) {
    EXPECT_NE(dump.find(expected), std::string::npos) << "missing in ncdump -h: " << expected;
  }
}

TEST(BoundaryFile, PythonXarrayDecodesSigmaAndTime) {
  test::WaveFixture wave;
  wave.has_v = true;
  test::TempPath boundary_file("xarray_boundary"), gauge_file("xarray_gauges"), resaved("xarray_resaved"),
      classic("xarray_classic");
  const BoundaryData data = wave.make();
  write_file(boundary_file.path, data);
  TimeseriesWriter gauges(gauge_file.path, {{"WG1", 10.0, 0.0}, {"WG2", 10.5, 0.0}},
                          {{"eta", "surface elevation", "sea_surface_height_above_mean_sea_level", "m"}},
                          {{"title", "gauges"}});
  for (std::size_t t = 0; t < data.time_count(); ++t) gauges.append(data.time[t], {data.eta_at(t, 0), data.eta_at(t, 1)});
  gauges.close();
  int status = -1;
  const std::string out =
      capture(std::string(HYCOAST_PYTHON) + " '" + HYCOAST_SOURCE_DIR + "/tests/format/check_netcdf_python.py' '" +
                  boundary_file.path + "' '" + gauge_file.path + "' 0.05 '" + resaved.path + "' '" + classic.path + "' 2>&1",
              &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("check_netcdf_python: ok"), std::string::npos) << out;

  // A copy written back by xarray (its own spelling of the time units, no
  // units on the bounds, non-ASCII text as string attributes) stays readable,
  // with the same numbers; time went through datetime64[ns] and back. So
  // does its classic-format copy (station names as a char array).
  for (const std::string& path : {resaved.path, classic.path}) {
    SCOPED_TRACE(path);
    const BoundaryData copy = read_file(path);
    ASSERT_EQ(copy.time_count(), data.time_count());
    for (std::size_t t = 0; t < data.time_count(); ++t) EXPECT_NEAR(copy.time[t], data.time[t], 1e-9);
    EXPECT_TRUE(bit_identical(copy.eta, data.eta));
    EXPECT_TRUE(bit_identical(copy.u, data.u));
    EXPECT_TRUE(bit_identical(copy.v, data.v));
    EXPECT_TRUE(bit_identical(copy.w, data.w));
    EXPECT_TRUE(bit_identical(copy.z_interface, data.z_interface));
    EXPECT_EQ(copy.header.provenance.case_text, data.header.provenance.case_text);
    ASSERT_EQ(copy.header.station_count(), data.header.station_count());
    for (std::size_t s = 0; s < data.header.station_count(); ++s) {
      EXPECT_EQ(copy.header.stations[s].name, data.header.stations[s].name);
    }
  }
  int id = -1, format = -1;
  ASSERT_EQ(nc_open(classic.path.c_str(), NC_NOWRITE, &id), NC_NOERR);
  nc_inq_format(id, &format);
  nc_close(id);
  EXPECT_EQ(format, NC_FORMAT_CLASSIC);
}

// ---------------------------------------------------------------------------
// Atomic writing and the writer's own checks.
TEST(BoundaryWriter, DestroyedBeforeCloseLeavesNoFile) {
  test::WaveFixture wave;
  const BoundaryData data = wave.make();
  test::TempPath file("abandoned");
  {
    BoundaryWriter writer(file.path, data.header);
    Record r;
    r.time = 0.0;
    r.eta = {data.eta.begin(), data.eta.begin() + 3};
    r.u = {data.u.begin(), data.u.begin() + 12};
    r.w = {data.w.begin(), data.w.begin() + 15};
    r.z_interface = {data.z_interface.begin(), data.z_interface.begin() + 15};
    writer.append(r);
    EXPECT_EQ(writer.records_written(), 1u);
    EXPECT_FALSE(exists(file.path)) << "the final name must not exist before close()";
  }
  EXPECT_FALSE(exists(file.path));
  EXPECT_FALSE(exists(file.path + ".partial." + std::to_string(::getpid())));
}

TEST(BoundaryWriter, FailedWriteKeepsThePreviousFile) {
  test::WaveFixture wave;
  BoundaryData data = wave.make();
  test::TempPath file("kept");
  write_file(file.path, data);
  data.u[17] = std::nan("");
  EXPECT_THROW(write_file(file.path, data), NumericalError);
  EXPECT_NO_THROW(read_file(file.path));  // still the first, valid file
  EXPECT_FALSE(exists(file.path + ".partial." + std::to_string(::getpid())));
}

TEST(BoundaryWriter, RejectsBadRecordsAndHeaders) {
  test::WaveFixture wave;
  wave.records = 3;
  test::TempPath file("rejected");
  BoundaryData data = wave.make();
  {
    BoundaryData d = data;
    d.time[2] = d.time[1];
    EXPECT_THROW(write_file(file.path, d), std::invalid_argument);
  }
  {
    BoundaryData d = data;
    std::swap(d.z_interface[1], d.z_interface[2]);
    try {
      write_file(file.path, d);
      ADD_FAILURE() << "crossed interfaces accepted";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("interfaces out of order"), std::string::npos) << e.what();
    }
  }
  {
    BoundaryData d = data;
    d.u.pop_back();
    EXPECT_THROW(write_file(file.path, d), std::invalid_argument);
  }
  {
    BoundaryData d = data;
    d.header.stations[1].depth = 0.0;
    try {
      write_file(file.path, d);
      ADD_FAILURE() << "zero depth accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("depth[1]"), std::string::npos) << e.what();
    }
  }
  {
    BoundaryWriter writer(file.path, data.header);
    EXPECT_THROW(writer.close(), std::invalid_argument);  // no record: not a usable file
  }
  EXPECT_FALSE(exists(file.path));
}

// ---------------------------------------------------------------------------
// Helpers of the SPH stage.
TEST(BoundaryHelpers, SampleInterpolatesLinearlyInTime) {
  test::WaveFixture wave;
  const BoundaryData d = wave.make();
  const std::size_t n = 37, s = 2;
  const double t = d.time[n] + 0.3 * (d.time[n + 1] - d.time[n]);
  const StationSample at = sample(d, s, t);
  EXPECT_NEAR(at.eta, 0.7 * d.eta_at(n, s) + 0.3 * d.eta_at(n + 1, s), 1e-15);
  ASSERT_EQ(at.u.size(), wave.layers);
  ASSERT_EQ(at.w.size(), wave.layers + 1);
  for (std::size_t k = 0; k < wave.layers; ++k) {
    EXPECT_NEAR(at.u[k], 0.7 * d.u_at(n, s, k) + 0.3 * d.u_at(n + 1, s, k), 1e-15);
  }
  for (std::size_t kk = 0; kk <= wave.layers; ++kk) {
    EXPECT_NEAR(at.w[kk], 0.7 * d.w_at(n, s, kk) + 0.3 * d.w_at(n + 1, s, kk), 1e-15);
    EXPECT_NEAR(at.z_interface[kk], 0.7 * d.z_interface_at(n, s, kk) + 0.3 * d.z_interface_at(n + 1, s, kk), 1e-15);
  }
  // At a record time: that record, exactly; at both ends: the end records.
  StationSample reused;
  sample(d, 1, d.time[5], reused);
  EXPECT_EQ(reused.eta, d.eta_at(5, 1));
  sample(d, 1, d.time.back(), reused);
  EXPECT_EQ(reused.eta, d.eta_at(d.time_count() - 1, 1));
  sample(d, 1, d.time.front(), reused);
  EXPECT_EQ(reused.eta, d.eta_at(0, 1));
  EXPECT_THROW(sample(d, 0, d.time.back() + 1e-9), std::out_of_range);
  EXPECT_THROW(sample(d, 0, -1e-9), std::out_of_range);
  EXPECT_THROW(sample(d, 3, 0.0), std::out_of_range);
}

TEST(BoundaryHelpers, SigmaMappingAndLayerLookup) {
  // z = eta + sigma (d + eta): bed at -d, surface at eta, and back.
  EXPECT_DOUBLE_EQ(sigma_to_z(-1.0, 0.1, 0.5), -0.5);
  EXPECT_DOUBLE_EQ(sigma_to_z(0.0, 0.1, 0.5), 0.1);
  EXPECT_DOUBLE_EQ(sigma_to_z(-0.5, 0.1, 0.5), -0.2);
  EXPECT_DOUBLE_EQ(z_to_sigma(-0.2, 0.1, 0.5), -0.5);
  const std::vector<double> sigma{-1.0, -0.75, -0.5, -0.25, 0.0};
  EXPECT_EQ(layer_of_sigma(sigma, -1.0), 0u);
  EXPECT_EQ(layer_of_sigma(sigma, -0.8), 0u);
  EXPECT_EQ(layer_of_sigma(sigma, -0.75), 1u);  // on an interface: the layer above
  EXPECT_EQ(layer_of_sigma(sigma, -0.3), 2u);
  EXPECT_EQ(layer_of_sigma(sigma, -0.1), 3u);
  EXPECT_EQ(layer_of_sigma(sigma, 0.0), 3u);
  EXPECT_EQ(layer_of_sigma(sigma, 0.4), 3u);   // above the surface: clamped
  EXPECT_EQ(layer_of_sigma(sigma, -1.3), 0u);  // below the bed: clamped
  EXPECT_EQ(layer_of_sigma({-1.0, 0.0}, -0.5), 0u);
}

TEST(BoundaryHelpers, CumulativeIntegralIsTheExactIntegralOfTheInterpolant) {
  // A linear series: the trapezoid integral is exact, anywhere.
  std::vector<double> time;
  for (int i = 0; i <= 100; ++i) time.push_back(0.5 + 0.1 * i + 0.003 * (i % 3));  // non-uniform
  auto line = [&](std::size_t i) { return 2.0 - 0.7 * time[i]; };
  const CumulativeIntegral linear(time, line);
  for (double t : {0.5, 0.5321, 3.14159, 7.0, time.back()}) {
    const double exact = 2.0 * (t - 0.5) - 0.35 * (t * t - 0.25);
    EXPECT_NEAR(linear.at(t), exact, 1e-12) << t;
    EXPECT_NEAR(integrate_linear(time, line, t), exact, 1e-12) << t;
    EXPECT_NEAR(linear.value_at(t), 2.0 - 0.7 * t, 1e-12);
  }
  EXPECT_THROW(linear.at(time.back() + 1e-6), std::out_of_range);
  EXPECT_THROW(linear.at(0.4), std::out_of_range);

  // A sampled orbital velocity u = cos(w t): the displacement sin(w t)/w is
  // reached with the trapezoid rule's second-order error.
  const double omega = 2.0 * M_PI / 1.5, t_end = 5.3;  // not whole periods
  auto error_with = [&](double dt) {
    std::vector<double> tt;
    const int steps = static_cast<int>(std::lround(t_end / dt));
    for (int i = 0; i <= steps; ++i) tt.push_back(i * dt);
    const CumulativeIntegral c(tt, [&](std::size_t i) { return std::cos(omega * tt[i]); });
    return std::fabs(c.at(t_end) - std::sin(omega * t_end) / omega);
  };
  const double coarse = error_with(0.05), fine = error_with(0.025);
  EXPECT_LT(coarse, 1e-3);
  EXPECT_NEAR(coarse / fine, 4.0, 0.3) << "trapezoid rule must converge at second order";
}

TEST(BoundaryWriter, FillsProvenanceDefaults) {
  test::WaveFixture wave;
  wave.records = 2;
  BoundaryData data = wave.make();
  data.header.provenance = Provenance{};
  data.header.provenance.output_interval = wave.dt;
  test::TempPath file("defaults");
  write_file(file.path, data);
  const Provenance p = read_file(file.path).header.provenance;
  EXPECT_EQ(p.case_text, "");
  EXPECT_EQ(p.case_sha256, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(p.title, "hycoast boundary file");
  EXPECT_FALSE(p.summary.empty());
  EXPECT_EQ(p.source.rfind("hycoast_format ", 0), 0u) << p.source;
  EXPECT_EQ(p.date_created.size(), 20u) << p.date_created;  // 2026-12-12T06:30:00Z
  EXPECT_NE(p.history.find(p.date_created), std::string::npos) << p.history;
}
