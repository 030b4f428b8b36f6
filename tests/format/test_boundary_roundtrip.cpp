// Round trip of the boundary file, its CF/ACDD metadata, and the helpers the
// SPH stage uses (time interpolation, sigma mapping, exact time integral).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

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
