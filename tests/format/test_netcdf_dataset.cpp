// The shared NetCDF helper (interface_format/include/hycoast/netcdf_dataset.hpp):
// what OutputFile writes InputFile reads back bit for bit; every reader
// failure is InputError "PATH: FIELD: EXPECTED" naming the file, the field as
// `ncdump -h` shows it and the expectation; checked reads stop at NaN,
// infinities and fill values; writer failures are std::runtime_error naming
// the path. Files are small and live in a per-test temporary directory.
// Foreign files (float, char and NC_STRING attributes, classic formats) are
// made with the netCDF-C API directly, as other tools would.
#include <gtest/gtest.h>
#include <netcdf.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hycoast/input_error.hpp"
#include "hycoast/netcdf_dataset.hpp"

using namespace hycoast;
using netcdf::InputFile;
using netcdf::OutputFile;
using netcdf::Stored;

namespace {

void nc(int status) { ASSERT_EQ(status, NC_NOERR) << nc_strerror(status); }

std::uint64_t bits(double value) {
  std::uint64_t out = 0;
  std::memcpy(&out, &value, sizeof out);
  return out;
}

// Element-wise bit comparison (keeps -0.0, denormals and NaN payloads apart).
void expect_bit_identical(const std::vector<double>& got, const std::vector<double>& expected) {
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(bits(got[i]), bits(expected[i])) << "element " << i << ": " << got[i] << " vs " << expected[i];
  }
}

// The message of the InputError that `body` throws; any other outcome is a
// recognisable text that no expected message matches.
std::string input_error(const std::function<void()>& body) {
  try {
    body();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<not an InputError: ") + e.what() + ">";
  }
  return "<no exception>";
}

// The message of the std::runtime_error (and not InputError) that `body` throws.
std::string runtime_error(const std::function<void()>& body) {
  try {
    body();
  } catch (const InputError& e) {
    return std::string("<an InputError: ") + e.what() + ">";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<no exception>";
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

class NetcdfDataset : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / "hycoast_netcdf_dataset.XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A raw netCDF-C file of `format` flags, defined by `define` (define mode)
  // then filled by `fill` (data mode).
  std::string raw_file(const std::string& name, int format, const std::function<void(int)>& define,
                       const std::function<void(int)>& fill = {}) const {
    const std::string file = path(name);
    int id = -1;
    EXPECT_EQ(nc_create(file.c_str(), NC_CLOBBER | format, &id), NC_NOERR);
    define(id);
    EXPECT_EQ(nc_enddef(id), NC_NOERR);
    if (fill) fill(id);
    EXPECT_EQ(nc_close(id), NC_NOERR);
    return file;
  }

  std::filesystem::path dir_;
};

const std::vector<double> kTrickyDoubles{0.1, -0.0, 1.0 / 3.0, 5e-324, std::numeric_limits<double>::max(),
                                          -2.2250738585072014e-308, 6.02214076e23};

}  // namespace

// ===========================================================================
// Round trip
TEST_F(NetcdfDataset, RoundTripAttributesDimensionsVariablesBitForBit) {
  const std::string file = path("roundtrip.nc");
  const long long steps = (1LL << 62) + 1;  // not representable as a double: read exactly or not at all
  const std::vector<std::string> names{"WG1", "P 2", "caf\xc3\xa9"};
  const std::size_t stations = names.size(), records = 5;
  std::vector<double> u(records * stations);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::sin(0.7 * double(i)) / 3.0;
  u[4] = -0.0;
  u[7] = 5e-324;
  const std::vector<double> time{0.0, 0.05, 0.1, 0.15000000000000002, 0.2};
  std::vector<double> tricky_values = kTrickyDoubles;
  tricky_values.push_back(-std::numeric_limits<double>::quiet_NaN());  // sign and payload kept as stored
  {
    OutputFile out;
    out.create(file);
    EXPECT_EQ(out.path(), file);
    out.put_text(NC_GLOBAL, "title", "round trip \"quoted\" \xc3\xa9");
    out.put_double(NC_GLOBAL, "gravity", 9.80665);
    out.put_double(NC_GLOBAL, "tiny", 5e-324);
    out.put_int(NC_GLOBAL, "layers", 4);
    out.put_int64(NC_GLOBAL, "steps", steps);
    const int time_dim = out.def_dim("time", 0);
    const int station_dim = out.def_dim("station", stations);
    const int spare_dim = out.def_dim("spare", 0);  // a second unlimited dimension, never written
    const int x = out.def_double("x", {station_dim}, "m", "along-flume position", "projection_x_coordinate");
    const int var_u = out.def_double("u", {time_dim, station_dim}, "m s-1", "depth-averaged velocity");
    const int var_time = out.def_time(time_dim, "seconds since 2026-01-01 00:00:00");
    const int var_names = out.def_station_name(station_dim);
    const int gravity = out.def_double("g", {}, "m s-2", "gravitational acceleration");
    out.def_double("empty", {spare_dim}, "1", "never written");
    out.def_double("empty_rows", {station_dim, spare_dim}, "1", "rows of no values");
    const int tricky = out.def_double("tricky", {out.def_dim("value", tricky_values.size())}, "1", "hard doubles");
    out.put_text(var_u, "comment", "");
    out.def_record_chunks(var_u, 2);
    out.bypass_chunk_cache(var_u);
    out.end_define();
    out.put_all(x, {10.0, 10.1, 10.2});
    out.put_all(tricky, tricky_values);
    out.put_all(gravity, {9.80665});
    // Records in two blocks, plus an empty block that must write nothing.
    out.put_block(var_u, {0, 0}, {2, stations}, u.data());
    out.put_block(var_u, {2, 0}, {0, stations}, nullptr);
    out.put_block(var_u, {2, 0}, {records - 2, stations}, u.data() + 2 * stations);
    out.put_block(var_time, {0}, {records}, time.data());
    out.put_strings(var_names, names);
    out.close();
    out.close();  // a second close is a no-op
  }

  InputFile in(file, "expected a round-trip test file");
  EXPECT_EQ(in.path(), file);
  EXPECT_EQ(in.text(NC_GLOBAL, "title"), "round trip \"quoted\" \xc3\xa9");
  EXPECT_EQ(bits(in.number(NC_GLOBAL, "gravity")), bits(9.80665));
  EXPECT_EQ(bits(in.number(NC_GLOBAL, "tiny")), bits(5e-324));
  EXPECT_EQ(in.integer(NC_GLOBAL, "layers"), 4);
  EXPECT_EQ(in.integer(NC_GLOBAL, "steps"), steps);
  EXPECT_TRUE(in.has_attribute(NC_GLOBAL, "steps"));
  EXPECT_FALSE(in.has_attribute(NC_GLOBAL, "summary"));
  EXPECT_EQ(in.optional_text(NC_GLOBAL, "summary"), std::nullopt);
  EXPECT_NO_THROW(in.expect_text(NC_GLOBAL, "title", "round trip \"quoted\" \xc3\xa9"));

  EXPECT_EQ(in.dimension("time"), records);
  EXPECT_EQ(in.dimension("station"), stations);
  EXPECT_EQ(in.dimension("spare"), 0u);
  EXPECT_EQ(in.dimension_or_zero("layer"), 0u);
  EXPECT_EQ(in.dimension_or_zero("station"), stations);

  EXPECT_EQ(in.variable_count(), 8);
  EXPECT_TRUE(in.has_variable("u"));
  EXPECT_FALSE(in.has_variable("v"));

  const int x = in.variable("x", {"station"}, Stored::kDouble);
  EXPECT_EQ(in.variable_name(x), "x");
  EXPECT_EQ(in.type(x), NC_DOUBLE);
  EXPECT_EQ(in.text(x, "units"), "m");
  EXPECT_EQ(in.text(x, "long_name"), "along-flume position");
  EXPECT_EQ(in.text(x, "standard_name"), "projection_x_coordinate");
  expect_bit_identical(in.values(x), {10.0, 10.1, 10.2});
  expect_bit_identical(in.values_as_stored(in.variable("tricky", {"value"}, Stored::kDouble)), tricky_values);

  const int var_u = in.variable("u", {"time", "station"}, Stored::kDouble);
  EXPECT_EQ(in.variable("u"), var_u);
  EXPECT_EQ(in.text(var_u, "units"), "m s-1");
  EXPECT_EQ(in.text(var_u, "long_name"), "depth-averaged velocity");
  EXPECT_FALSE(in.has_attribute(var_u, "standard_name"));  // not written when empty
  EXPECT_EQ(in.text(var_u, "comment"), "");
  ASSERT_EQ(in.dimension_ids(var_u).size(), 2u);
  EXPECT_EQ(in.dimension_length(in.dimension_ids(var_u)[0]), records);
  EXPECT_EQ(in.dimension_length(in.dimension_ids(var_u)[1]), stations);
  expect_bit_identical(in.values(var_u), u);
  expect_bit_identical(in.values_as_stored(var_u), u);

  const int var_time = in.variable("time", {"time"}, Stored::kFloatingPoint);
  EXPECT_EQ(in.text(var_time, "units"), "seconds since 2026-01-01 00:00:00");
  EXPECT_EQ(in.text(var_time, "standard_name"), "time");
  EXPECT_EQ(in.text(var_time, "calendar"), "standard");
  EXPECT_EQ(in.text(var_time, "axis"), "T");
  expect_bit_identical(in.values(var_time), time);

  const int var_names = in.variable("station_name", {"station"}, Stored::kString);
  EXPECT_EQ(in.strings(var_names), names);
  EXPECT_EQ(in.text(var_names, "cf_role"), "timeseries_id");

  const int gravity = in.variable("g", {}, Stored::kDouble);
  expect_bit_identical(in.values(gravity), {9.80665});
  EXPECT_TRUE(in.values(in.variable("empty", {"spare"}, Stored::kDouble)).empty());
  EXPECT_TRUE(in.values(in.variable("empty_rows", {"station", "spare"}, Stored::kDouble)).empty());

  // The layout OutputFile promised: time and spare unlimited, station fixed,
  // u in chunks of 2 records, whole along station.
  int id = -1;
  nc(nc_open(file.c_str(), NC_NOWRITE, &id));
  int format = 0;
  nc(nc_inq_format(id, &format));
  EXPECT_EQ(format, NC_FORMAT_NETCDF4);
  int unlimited_count = 0;
  int unlimited[NC_MAX_DIMS];
  nc(nc_inq_unlimdims(id, &unlimited_count, unlimited));
  std::vector<std::string> unlimited_names;
  for (int d = 0; d < unlimited_count; ++d) {
    char name[NC_MAX_NAME + 1] = {0};
    nc(nc_inq_dimname(id, unlimited[d], name));
    unlimited_names.push_back(name);
  }
  EXPECT_EQ(unlimited_names, (std::vector<std::string>{"time", "spare"}));
  int storage = -1;
  std::size_t chunks[2] = {0, 0};
  nc(nc_inq_var_chunking(id, var_u, &storage, chunks));
  EXPECT_EQ(storage, NC_CHUNKED);
  EXPECT_EQ(chunks[0], 2u);
  EXPECT_EQ(chunks[1], stations);
  nc_type type = NC_NAT;
  nc(nc_inq_atttype(id, NC_GLOBAL, "steps", &type));
  EXPECT_EQ(type, NC_INT64);
  nc(nc_inq_atttype(id, NC_GLOBAL, "layers", &type));
  EXPECT_EQ(type, NC_INT);
  nc(nc_close(id));
}

// Reads in blocks of whole chunks along the first dimension (4 MiB at a
// time): a variable of several blocks comes back whole and in order, and a
// bad element in a later block is named by its index in the whole variable.
TEST_F(NetcdfDataset, MultiBlockReadIsWholeAndNamesTheElementAcrossBlocks) {
  const std::string file = path("blocks.nc");
  const std::size_t stations = 100, records = 6000, chunk_records = 10;  // 4.8 MB: two read blocks
  std::vector<double> u(records * stations);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = 1e-3 * double(i) - 7.0;
  {
    OutputFile out;
    out.create(file);
    const int time_dim = out.def_dim("time", 0);
    const int station_dim = out.def_dim("station", stations);
    const int good = out.def_double("good", {time_dim, station_dim}, "m", "all written");
    const int bad = out.def_double("bad", {time_dim, station_dim}, "m", "one NaN late in the record");
    out.def_record_chunks(good, chunk_records);
    out.def_record_chunks(bad, chunk_records);
    out.end_define();
    out.put_block(good, {0, 0}, {records, stations}, u.data());
    std::vector<double> with_nan = u;
    with_nan[5550 * stations + 7] = std::nan("");
    out.put_block(bad, {0, 0}, {records, stations}, with_nan.data());
    out.close();
  }
  InputFile in(file, "expected a block test file");
  expect_bit_identical(in.values(in.variable("good", {"time", "station"}, Stored::kDouble)), u);
  const int bad = in.variable("bad");
  const auto where = [&](std::size_t i) {
    return "[time " + std::to_string(i / stations) + ", station " + std::to_string(i % stations) + "]";
  };
  EXPECT_EQ(input_error([&] { in.values(bad, where); }),
            file + ": bad[time 5550, station 7]: NaN in the data: expected a finite value");
  const std::vector<double> stored = in.values_as_stored(bad);
  ASSERT_EQ(stored.size(), u.size());
  EXPECT_TRUE(std::isnan(stored[5550 * stations + 7]));
  EXPECT_EQ(bits(stored[5550 * stations + 8]), bits(u[5550 * stations + 8]));
}

// ===========================================================================
// Reader errors: InputError "PATH: FIELD: EXPECTED"
TEST_F(NetcdfDataset, ReaderErrorsNameFileFieldAndExpectation) {
  const std::string file = raw_file(
      "errors.nc", NC_NETCDF4,
      [](int id) {
        int time_dim = -1, station_dim = -1, strlen_dim = -1, var = -1;
        nc(nc_def_dim(id, "time", 4, &time_dim));
        nc(nc_def_dim(id, "station", 2, &station_dim));
        nc(nc_def_dim(id, "name_strlen", 6, &strlen_dim));
        const int dims[2] = {time_dim, station_dim};
        nc(nc_def_var(id, "u", NC_DOUBLE, 2, dims, &var));
        nc(nc_def_var(id, "f", NC_FLOAT, 1, &time_dim, &var));
        nc(nc_def_var(id, "count", NC_INT, 1, &time_dim, &var));
        const int name_dims[2] = {station_dim, strlen_dim};
        nc(nc_def_var(id, "label", NC_CHAR, 2, name_dims, &var));
        const char* title = "errors";
        nc(nc_put_att_text(id, NC_GLOBAL, "title", std::strlen(title), title));
        nc(nc_put_att_text(id, NC_GLOBAL, "featureType", 10, "trajectory"));
        const double g = 9.81, pair[2] = {1.0, 2.0}, half = 4.5, four = 4.0;
        nc(nc_put_att_double(id, NC_GLOBAL, "gravity", NC_DOUBLE, 1, &g));
        nc(nc_put_att_double(id, NC_GLOBAL, "pair", NC_DOUBLE, 2, pair));
        nc(nc_put_att_double(id, NC_GLOBAL, "half", NC_DOUBLE, 1, &half));
        nc(nc_put_att_double(id, NC_GLOBAL, "four", NC_DOUBLE, 1, &four));
        const char* names[2] = {"one", "two"};
        nc(nc_put_att_string(id, NC_GLOBAL, "two_strings", 2, names));
        int u = -1;
        nc(nc_inq_varid(id, "u", &u));
        nc(nc_put_att_text(id, u, "units", 5, "m s-1"));
      },
      [](int id) {
        int var = -1;
        const double u[8] = {1, 2, 3, 4, 5, 6, 7, 8};
        nc(nc_inq_varid(id, "u", &var));
        nc(nc_put_var_double(id, var, u));
        const float f[4] = {1, 2, 3, 4};
        nc(nc_inq_varid(id, "f", &var));
        nc(nc_put_var_float(id, var, f));
        const int count[4] = {1, 2, 3, 4};
        nc(nc_inq_varid(id, "count", &var));
        nc(nc_put_var_int(id, var, count));
        nc(nc_inq_varid(id, "label", &var));
        nc(nc_put_var_text(id, var, "WG1\0\0\0P2    "));
      });
  InputFile in(file, "expected an error test file");
  const int u = in.variable("u");
  const std::string p = file + ": ";

  // Missing things.
  EXPECT_EQ(input_error([&] { in.variable("v"); }), p + "variable v: missing");
  EXPECT_EQ(input_error([&] { in.variable("v", {"time"}, Stored::kDouble); }), p + "variable v: missing");
  EXPECT_EQ(input_error([&] { in.dimension("layer"); }), p + "dimension layer: missing");
  EXPECT_EQ(input_error([&] { in.text(NC_GLOBAL, "summary"); }),
            p + "global attribute summary: missing: expected a text attribute");
  EXPECT_EQ(input_error([&] { in.text(u, "long_name"); }), p + "u: attribute long_name: missing: expected a text attribute");
  EXPECT_EQ(input_error([&] { in.number(u, "scale_factor"); }), p + "u: attribute scale_factor: missing: expected a number");
  EXPECT_EQ(input_error([&] { in.integer(NC_GLOBAL, "steps"); }), p + "global attribute steps: missing: expected a number");

  // Wrong dimensions and types of variables.
  EXPECT_TRUE(contains(input_error([&] { in.variable("u", {"station", "time"}, Stored::kDouble); }),
                       "u: expected dimensions (station, time), got (time, station)"));
  EXPECT_TRUE(starts_with(input_error([&] { in.variable("u", {"time"}, Stored::kDouble); }), p));
  EXPECT_TRUE(contains(input_error([&] { in.variable("u", {"time"}, Stored::kDouble); }),
                       "u: expected dimensions (time), got (time, station)"));
  EXPECT_TRUE(contains(input_error([&] { in.variable("f", {"time"}, Stored::kDouble); }), "f: expected a double variable"));
  EXPECT_NO_THROW(in.variable("f", {"time"}, Stored::kFloatingPoint));
  EXPECT_TRUE(contains(input_error([&] { in.variable("count", {"time"}, Stored::kFloatingPoint); }),
                       "count: expected a floating-point variable"));
  EXPECT_TRUE(contains(input_error([&] { in.variable("u", {"time", "station"}, Stored::kString); }),
                       "u: expected type string"));
  // A char array is text with the string length as its last dimension.
  EXPECT_NO_THROW(in.variable("label", {"station"}, Stored::kString));
  EXPECT_TRUE(contains(input_error([&] { in.variable("label", {"station", "name_strlen"}, Stored::kString); }),
                       "label: expected dimensions (station, name_strlen) and the string length, got (station, name_strlen)"));
  EXPECT_TRUE(contains(input_error([&] { in.variable("count", {"time"}, Stored::kString); }),
                       "count: expected type string (or char with the string length as last dimension)"));
  EXPECT_TRUE(contains(input_error([&] { in.values(in.variable("label")); }), "label: expected a numeric variable, got text"));
  EXPECT_TRUE(contains(input_error([&] { in.strings(u); }), "u: expected strings"));

  // Attributes of the wrong type or value.
  EXPECT_EQ(input_error([&] { in.text(NC_GLOBAL, "gravity"); }), p + "global attribute gravity: expected a text attribute");
  EXPECT_EQ(input_error([&] { in.optional_text(NC_GLOBAL, "gravity"); }),
            p + "global attribute gravity: expected a text attribute");
  EXPECT_EQ(input_error([&] { in.text(NC_GLOBAL, "two_strings"); }),
            p + "global attribute two_strings: expected a text attribute");
  EXPECT_EQ(input_error([&] { in.number(NC_GLOBAL, "title"); }), p + "global attribute title: expected one number");
  EXPECT_EQ(input_error([&] { in.number(NC_GLOBAL, "pair"); }), p + "global attribute pair: expected one number");
  EXPECT_EQ(input_error([&] { in.number(u, "units"); }), p + "u: attribute units: expected one number");
  EXPECT_EQ(input_error([&] { in.integer(NC_GLOBAL, "half"); }), p + "global attribute half: expected an integer, got 4.5");
  EXPECT_EQ(in.integer(NC_GLOBAL, "four"), 4);
  EXPECT_EQ(input_error([&] { in.expect_text(NC_GLOBAL, "featureType", "timeSeries"); }),
            p + "global attribute featureType: expected \"timeSeries\", got \"trajectory\"");
  EXPECT_EQ(input_error([&] { in.expect_text(NC_GLOBAL, "Conventions", "CF-1.10"); }),
            p + "global attribute Conventions: missing: expected a text attribute");
  EXPECT_NO_THROW(in.expect_text(u, "units", "m s-1"));

  // fail() itself, with and without a field.
  EXPECT_EQ(input_error([&] { in.fail("variable eta", "expected 3 stations"); }), p + "variable eta: expected 3 stations");
  EXPECT_EQ(input_error([&] { in.fail("", "expected a boundary file"); }), p + "expected a boundary file");
}

TEST_F(NetcdfDataset, MissingFileIsBadInputNamingThePath) {
  const std::string file = path("absent.nc");
  const std::string message = input_error([&] { InputFile in(file, "expected a boundary file"); });
  EXPECT_TRUE(starts_with(message, file + ": cannot open as NetCDF (")) << message;
  EXPECT_TRUE(contains(message, "No such file")) << message;
  EXPECT_TRUE(ends_with(message, "): expected a boundary file")) << message;
  EXPECT_FALSE(netcdf::has_netcdf_signature(file));
}

TEST_F(NetcdfDataset, TextFileIsBadInputAndHasNoSignature) {
  const std::string file = path("record.txt");
  std::ofstream(file) << "# t [s]  eta [m]\n0.0 0.01\n0.1 0.02\n";
  const std::string message = input_error([&] { InputFile in(file, "expected a sph_nearshore checkpoint"); });
  EXPECT_TRUE(starts_with(message, file + ": cannot open as NetCDF (")) << message;
  EXPECT_TRUE(ends_with(message, "): expected a sph_nearshore checkpoint")) << message;
  EXPECT_FALSE(netcdf::has_netcdf_signature(file));
}

// A file cut short (a copy interrupted, a disk full): NetCDF by its signature
// (so a caller can say "damaged", not "foreign"), and bad input either at
// opening or at the first read of the lost data; never a crash or garbage.
// The NetCDF-4 (HDF5) formats, the ones hycoast writes, here; the classic
// formats (which netCDF-C 4.9.0 opens and reads as zeros past the cut) below.
TEST_F(NetcdfDataset, TruncatedNetcdf4FileIsBadInput) {
  for (int format : {NC_NETCDF4, NC_NETCDF4 | NC_CLASSIC_MODEL}) {
    const std::size_t n = 20000;  // 160 kB of data behind the header
    const std::string whole = raw_file(
        "whole.nc", format,
        [&](int id) {
          int dim = -1, var = -1;
          nc(nc_def_dim(id, "time", n, &dim));
          nc(nc_def_var(id, "u", NC_DOUBLE, 1, &dim, &var));
        },
        [&](int id) {
          std::vector<double> u(n);
          for (std::size_t i = 0; i < n; ++i) u[i] = double(i);
          nc(nc_put_var_double(id, 0, u.data()));
        });
    EXPECT_TRUE(netcdf::has_netcdf_signature(whole));
    const std::uintmax_t size = std::filesystem::file_size(whole);
    for (std::uintmax_t cut_size : {size - 1, size / 2, std::uintmax_t{100}}) {
      SCOPED_TRACE("format flags " + std::to_string(format) + ", cut to " + std::to_string(cut_size) + " of " +
                   std::to_string(size) + " bytes");
      const std::string cut = path("cut.nc");
      std::filesystem::copy_file(whole, cut, std::filesystem::copy_options::overwrite_existing);
      std::filesystem::resize_file(cut, cut_size);
      EXPECT_TRUE(netcdf::has_netcdf_signature(cut));
      const std::string message = input_error([&] {
        InputFile in(cut, "expected a boundary file");
        in.values(in.variable("u"));
      });
      EXPECT_TRUE(starts_with(message, cut + ": ")) << message;
      EXPECT_TRUE(contains(message, "cannot open as NetCDF (") || contains(message, "truncated or corrupt file")) << message;
    }
  }
}

// A classic file (CDF-1, CDF-2, CDF-5) cut short: netCDF-C 4.9.0 opens it and
// returns zeros for the lost data without an error (or, cut inside the
// header, opens it with the variables missing), so InputFile compares the
// file's length with what its header lays out: the message names the
// variable whose data the cut hits (and the record), or the header.
// Layout of the file below (the NetCDF Classic Format Specification): fixed
// data depth (3 doubles), level (3 floats); then 10 records of eta (3
// doubles) and flag (one short, padded to 4 bytes): 28 bytes a record.
TEST_F(NetcdfDataset, TruncatedClassicFileIsBadInputNamingTheCut) {
  const std::size_t records = 10, stations = 3, record_size = 3 * 8 + 4;
  for (int format : {0, NC_64BIT_OFFSET, NC_64BIT_DATA}) {
    const std::string whole = raw_file(
        "classic.nc", format,
        [&](int id) {
          int time_dim = -1, station_dim = -1, var = -1;
          nc(nc_def_dim(id, "time", NC_UNLIMITED, &time_dim));
          nc(nc_def_dim(id, "station", stations, &station_dim));
          nc(nc_def_var(id, "depth", NC_DOUBLE, 1, &station_dim, &var));
          nc(nc_put_att_text(id, var, "units", 1, "m"));
          nc(nc_def_var(id, "level", NC_FLOAT, 1, &station_dim, &var));
          const int dims[2] = {time_dim, station_dim};
          nc(nc_def_var(id, "eta", NC_DOUBLE, 2, dims, &var));
          nc(nc_def_var(id, "flag", NC_SHORT, 1, &time_dim, &var));
          // Attributes of every padding: 5 chars, 3 shorts, 1 byte, doubles (and 64-bit integers in CDF-5).
          nc(nc_put_att_text(id, NC_GLOBAL, "title", 5, "cut?!"));
          const short shorts[3] = {1, 2, 3};
          nc(nc_put_att_short(id, var, "valid_range", NC_SHORT, 3, shorts));
          const signed char byte = 7;
          nc(nc_put_att_schar(id, NC_GLOBAL, "one_byte", NC_BYTE, 1, &byte));
          const double pair[2] = {0.5, 1.5};
          nc(nc_put_att_double(id, NC_GLOBAL, "pair", NC_DOUBLE, 2, pair));
          if (format == NC_64BIT_DATA) {
            const long long big = 1LL << 40;
            nc(nc_put_att_longlong(id, NC_GLOBAL, "big", NC_INT64, 1, &big));
          }
        },
        [&](int id) {
          const double depth[3] = {0.5, 0.6, 0.7};
          const float level[3] = {0.1f, 0.2f, 0.3f};
          nc(nc_put_var_double(id, 0, depth));
          nc(nc_put_var_float(id, 1, level));
          for (std::size_t t = 0; t < records; ++t) {
            const double eta[3] = {double(t) + 1, double(t) + 2, double(t) + 3};
            const std::size_t start[2] = {t, 0}, count[2] = {1, stations};
            const short flag = short(t + 1);
            nc(nc_put_vara_double(id, 2, start, count, eta));
            nc(nc_put_vara_short(id, 3, start, count, &flag));
          }
        });
    const std::uintmax_t size = std::filesystem::file_size(whole);
    const std::uintmax_t records_begin = size - records * record_size;
    auto read_all = [](const std::string& file) {
      InputFile in(file, "expected a classic test file");
      std::vector<double> all;
      for (const char* name : {"depth", "level", "eta", "flag"}) {
        const auto values = in.values(in.variable(name));
        all.insert(all.end(), values.begin(), values.end());
      }
      return all;
    };
    const std::vector<double> expected = read_all(whole);
    ASSERT_EQ(expected.size(), 3 + 3 + records * stations + records);
    EXPECT_EQ(expected[5], 0.3f);
    EXPECT_EQ(expected.back(), 10.0);

    const std::string cut = path("cut.nc");
    auto cut_to = [&](std::uintmax_t cut_size) {
      std::filesystem::copy_file(whole, cut, std::filesystem::copy_options::overwrite_existing);
      std::filesystem::resize_file(cut, cut_size);
    };
    auto expect_cut = [&](std::uintmax_t cut_size, const std::string& field) {
      SCOPED_TRACE("format flags " + std::to_string(format) + ", cut to " + std::to_string(cut_size) + " of " +
                   std::to_string(size) + " bytes");
      cut_to(cut_size);
      const std::string message = input_error([&] { read_all(cut); });
      EXPECT_TRUE(starts_with(message, cut + ": " + field + ": ")) << message;
      return message;
    };
    // The last flag's two padding bytes are no data: the file without them is whole.
    cut_to(size - 2);
    EXPECT_EQ(read_all(cut), expected) << "format flags " << format;
    // The last flag itself.
    std::string message = expect_cut(size - 3, "variable flag");
    EXPECT_TRUE(ends_with(message, "data cut short in record 9 of 10: expected at least " + std::to_string(size - 2) +
                                       " bytes for the header's data, got " + std::to_string(size - 3) +
                                       " (truncated file?)"))
        << message;
    // Record 8's eta.
    message = expect_cut(size - record_size - 10, "variable eta");
    EXPECT_TRUE(contains(message, "data cut short in record 8 of 10: expected at least " + std::to_string(size - 2)))
        << message;
    // The fixed data: level's last value, and every record.
    message = expect_cut(records_begin - 2, "variable level");
    EXPECT_TRUE(contains(message, ": data cut short: expected at least " + std::to_string(size - 2) +
                                      " bytes for the header's data, got " + std::to_string(records_begin - 2)))
        << message;
    // Inside the header (the variable list; the global attributes; numrecs).
    for (std::uintmax_t cut_size : {records_begin - 36 - 8, std::uintmax_t{60}, std::uintmax_t{6}}) {
      message = expect_cut(cut_size, "file size");
      EXPECT_TRUE(contains(message, "classic NetCDF header cut short: the file ends after " + std::to_string(cut_size) +
                                        " bytes"))
          << message;
    }
  }
}

// A classic header that is not cut but wrong (here the dimension list's
// tag): netCDF-C refuses it ("Unknown file format"); the message says where.
TEST_F(NetcdfDataset, CorruptClassicHeaderIsBadInputNamingTheByte) {
  const std::string file = raw_file("corrupt.nc", 0, [](int id) {
    int dim = -1, var = -1;
    nc(nc_def_dim(id, "x", 2, &dim));
    nc(nc_def_var(id, "u", NC_DOUBLE, 1, &dim, &var));
  });
  {
    std::fstream bytes(file, std::ios::binary | std::ios::in | std::ios::out);
    bytes.seekp(11);  // the last byte of NC_DIMENSION (0x0A), after the magic number and numrecs
    bytes.put('\x0D');
  }
  EXPECT_EQ(input_error([&] { InputFile in(file, "expected a corrupt test file"); }),
            file + ": header: not a valid CDF-1 NetCDF header: list tag 13 where 10 belongs at byte 8");
}

// The one exception to 4-byte record padding: a file whose only record
// variable is of a 1- or 2-byte type packs its records (spec, "Note on
// padding"); a reader that padded them would ask for bytes that never were.
TEST_F(NetcdfDataset, ClassicFileWithOneShortRecordVariableHasUnpaddedRecords) {
  const std::size_t records = 5;
  for (int format : {0, NC_64BIT_OFFSET, NC_64BIT_DATA}) {
    SCOPED_TRACE("format flags " + std::to_string(format));
    const std::string whole = raw_file(
        "packed.nc", format,
        [&](int id) {
          int dims[2] = {-1, -1}, var = -1;
          nc(nc_def_dim(id, "time", NC_UNLIMITED, &dims[0]));
          nc(nc_def_dim(id, "gauge", 3, &dims[1]));
          nc(nc_def_var(id, "level", NC_SHORT, 2, dims, &var));
          nc(nc_def_var(id, "empty", NC_DOUBLE, 1, &dims[1], &var));  // a fixed variable never written: fill values
        },
        [&](int id) {
          for (std::size_t t = 0; t < records; ++t) {
            const short level[3] = {short(t), short(10 + t), short(20 + t)};
            const std::size_t start[2] = {t, 0}, count[2] = {1, 3};
            nc(nc_put_vara_short(id, 0, start, count, level));
          }
        });
    const std::uintmax_t size = std::filesystem::file_size(whole);
    {
      InputFile in(whole, "expected a packed test file");
      const auto level = in.values(in.variable("level"));
      ASSERT_EQ(level.size(), 3 * records);
      EXPECT_EQ(level.back(), 24.0);
    }
    const std::string cut = path("cut.nc");
    std::filesystem::copy_file(whole, cut, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(cut, size - 1);
    const std::string message = input_error([&] { InputFile in(cut, "expected a packed test file"); });
    EXPECT_EQ(message, cut + ": variable level: data cut short in record 4 of 5: expected at least " +
                           std::to_string(size) + " bytes for the header's data, got " + std::to_string(size - 1) +
                           " (truncated file?)");
  }
}

// Classic files with nothing (or little) past the header: no variables; a
// record variable with no records yet and a scalar.
TEST_F(NetcdfDataset, ClassicFilesWithoutDataAreWhole) {
  for (int format : {0, NC_64BIT_OFFSET, NC_64BIT_DATA}) {
    SCOPED_TRACE("format flags " + std::to_string(format));
    const std::string empty = raw_file("empty.nc", format, [](int) {});
    EXPECT_NO_THROW(InputFile(empty, "expected an empty file"));
    const std::string no_records = raw_file("no_records.nc", format, [](int id) {
      int time_dim = -1, var = -1;
      nc(nc_def_dim(id, "time", NC_UNLIMITED, &time_dim));
      nc(nc_def_var(id, "eta", NC_DOUBLE, 1, &time_dim, &var));
      nc(nc_def_var(id, "scalar", NC_INT, 0, nullptr, &var));
    });
    InputFile in(no_records, "expected a file without records");
    EXPECT_TRUE(in.values(in.variable("eta")).empty());
  }
}

// ===========================================================================
// Checked reads: NaN, infinities and fill values stop them; as-stored reads don't.
TEST_F(NetcdfDataset, CheckedReadsStopAtNaNInfinityAndFillValues) {
  const std::string file = path("fills.nc");
  const std::size_t stations = 2;
  {
    OutputFile out;
    out.create(file);
    const int time_dim = out.def_dim("time", 0);
    const int station_dim = out.def_dim("station", stations);
    const int unwritten = out.def_double("unwritten", {time_dim, station_dim}, "m", "record 1 never written");
    const int nan = out.def_double("nan", {station_dim}, "m", "a NaN");
    const int inf = out.def_double("inf", {station_dim}, "m", "an infinity");
    const int pinf = out.def_double("pinf", {station_dim}, "m", "an infinity");
    const int fill = out.def_double("fill", {station_dim}, "m", "_FillValue in the data");
    out.put_double(fill, "_FillValue", -999.0);
    const int missing = out.def_double("missing", {station_dim}, "m", "missing_value in the data");
    out.put_double(missing, "missing_value", -1e30);
    const int near = out.def_double("near", {station_dim}, "m", "values close to fills but not fills");
    out.put_double(near, "_FillValue", -999.0);
    out.end_define();
    out.put_block(unwritten, {0, 0}, {1, stations}, std::vector<double>{1.0, 2.0}.data());
    out.put_block(unwritten, {2, 0}, {1, stations}, std::vector<double>{5.0, 6.0}.data());
    out.put_all(nan, {0.5, std::nan("")});
    out.put_all(inf, {-std::numeric_limits<double>::infinity(), 1.0});
    out.put_all(pinf, {1.0, std::numeric_limits<double>::infinity()});
    out.put_all(fill, {1.0, -999.0});
    out.put_all(missing, {-1e30, 2.0});
    out.put_all(near, {std::nextafter(-999.0, 0.0), std::nextafter(NC_FILL_DOUBLE, 0.0)});
    out.close();
  }
  InputFile in(file, "expected a fill test file");
  const std::string p = file + ": ";
  const auto where = [&](std::size_t i) {
    return " at time index " + std::to_string(i / stations) + ", station P" + std::to_string(i % stations + 1);
  };

  const int unwritten = in.variable("unwritten");
  EXPECT_EQ(in.dimension("time"), 3u);
  EXPECT_EQ(input_error([&] { in.values(unwritten, where); }),
            p + "unwritten at time index 1, station P1: fill value " + format_number(NC_FILL_DOUBLE, 12) +
                " in the data (never written)");
  EXPECT_TRUE(contains(input_error([&] { in.values(unwritten); }), "unwritten[2]: fill value 9.9692"));
  expect_bit_identical(in.values_as_stored(unwritten), {1.0, 2.0, NC_FILL_DOUBLE, NC_FILL_DOUBLE, 5.0, 6.0});

  EXPECT_EQ(input_error([&] { in.values(in.variable("nan"), where); }),
            p + "nan at time index 0, station P2: NaN in the data: expected a finite value");
  EXPECT_EQ(input_error([&] { in.values(in.variable("nan")); }), p + "nan[1]: NaN in the data: expected a finite value");
  EXPECT_EQ(input_error([&] { in.values(in.variable("inf")); }), p + "inf[0]: expected a finite value, got -inf");
  EXPECT_EQ(input_error([&] { in.values(in.variable("pinf")); }), p + "pinf[1]: expected a finite value, got inf");
  EXPECT_EQ(input_error([&] { in.values(in.variable("fill")); }), p + "fill[1]: fill value -999 in the data (never written)");
  EXPECT_EQ(input_error([&] { in.values(in.variable("missing")); }),
            p + "missing[0]: fill value -1e+30 in the data (never written)");

  const std::vector<double> nan = in.values_as_stored(in.variable("nan"));
  ASSERT_EQ(nan.size(), 2u);
  EXPECT_EQ(nan[0], 0.5);
  EXPECT_TRUE(std::isnan(nan[1]));
  expect_bit_identical(in.values_as_stored(in.variable("inf")), {-std::numeric_limits<double>::infinity(), 1.0});
  expect_bit_identical(in.values_as_stored(in.variable("fill")), {1.0, -999.0});
  expect_bit_identical(in.values_as_stored(in.variable("missing")), {-1e30, 2.0});
  // One ulp away from a fill value is data.
  expect_bit_identical(in.values(in.variable("near")), {std::nextafter(-999.0, 0.0), std::nextafter(NC_FILL_DOUBLE, 0.0)});
}

// A float variable of another tool: widened exactly to double; its default
// fill (a record never written) and a float _FillValue are recognised.
TEST_F(NetcdfDataset, FloatVariableWidensExactlyAndItsFillsAreRecognised) {
  const std::string file = raw_file(
      "float.nc", NC_NETCDF4,
      [](int id) {
        int time_dim = -1, var = -1;
        nc(nc_def_dim(id, "time", NC_UNLIMITED, &time_dim));
        nc(nc_def_var(id, "eta", NC_FLOAT, 1, &time_dim, &var));
        nc(nc_def_var(id, "p", NC_FLOAT, 1, &time_dim, &var));
        const float fill = -9999.5f;
        nc(nc_put_att_float(id, var, "_FillValue", NC_FLOAT, 1, &fill));
      },
      [](int id) {
        const float eta[2] = {0.1f, -0.25f}, late = 3.3f, p[3] = {1.5f, -9999.5f, 2.5f};
        const std::size_t start0 = 0, count2 = 2, start3 = 3, count1 = 1, count3 = 3;
        nc(nc_put_vara_float(id, 0, &start0, &count2, eta));
        nc(nc_put_vara_float(id, 0, &start3, &count1, &late));  // record 2 never written
        nc(nc_put_vara_float(id, 1, &start0, &count3, p));
      });
  InputFile in(file, "expected a gauge record");
  const int eta = in.variable("eta", {"time"}, Stored::kFloatingPoint);
  const auto where = [](std::size_t i) { return " at record " + std::to_string(i); };
  const std::string message = input_error([&] { in.values(eta, where); });
  EXPECT_TRUE(starts_with(message, file + ": eta at record 2: fill value 9.9692")) << message;
  EXPECT_TRUE(ends_with(message, " in the data (never written)")) << message;
  expect_bit_identical(in.values_as_stored(eta), {double(0.1f), double(-0.25f), double(NC_FILL_FLOAT), double(3.3f)});
  EXPECT_EQ(bits(double(NC_FILL_FLOAT)), bits(NC_FILL_DOUBLE));  // one default fill covers both types

  const int p = in.variable("p", {"time"}, Stored::kFloatingPoint);
  EXPECT_EQ(input_error([&] { in.values(p, where); }), file + ": p at record 1: fill value -9999.5 in the data (never written)");
  // Record 3 (written for eta only) reads p's own fill value.
  expect_bit_identical(in.values_as_stored(p), {1.5, -9999.5, 2.5, -9999.5});
}

// ===========================================================================
// Text: trailing NULs dropped; NC_STRING attributes; char-array and NC_STRING variables.
TEST_F(NetcdfDataset, TextAttributesAndStringVariablesOfOtherWriters) {
  const std::string file = raw_file("text.nc", NC_NETCDF4, [](int id) {
    nc(nc_put_att_text(id, NC_GLOBAL, "with_nul", 4, "abc\0"));  // a C writer counting the terminator
    nc(nc_put_att_text(id, NC_GLOBAL, "two_nuls", 5, "xyz\0\0"));
    nc(nc_put_att_text(id, NC_GLOBAL, "empty", 0, ""));
    const char* one[1] = {"d\xc3\xa9j\xc3\xa0 vu"};  // netCDF4-python writes non-ASCII text as NC_STRING
    nc(nc_put_att_string(id, NC_GLOBAL, "unicode", 1, one));
    int station_dim = -1, strlen_dim = -1, var = -1;
    nc(nc_def_dim(id, "station", 3, &station_dim));
    nc(nc_def_dim(id, "name_strlen", 8, &strlen_dim));
    const int dims[2] = {station_dim, strlen_dim};
    nc(nc_def_var(id, "station_name", NC_CHAR, 2, dims, &var));
    nc(nc_def_var(id, "one_name", NC_CHAR, 1, &strlen_dim, &var));
    nc(nc_def_var(id, "names", NC_STRING, 1, &station_dim, &var));
    nc(nc_def_var(id, "scalar_char", NC_CHAR, 0, nullptr, &var));
  },
                                     [](int id) {
                                       int var = -1;
                                       nc(nc_inq_varid(id, "station_name", &var));
                                       // NUL-padded, blank-padded and full-width names.
                                       nc(nc_put_var_text(id, var, "WG1\0\0\0\0\0P2      long_nam"));
                                       nc(nc_inq_varid(id, "one_name", &var));
                                       nc(nc_put_var_text(id, var, "piston\0\0"));
                                       const char* names[3] = {"A", "", "B C"};
                                       nc(nc_inq_varid(id, "names", &var));
                                       nc(nc_put_var_string(id, var, names));
                                     });
  InputFile in(file, "expected a text test file");
  EXPECT_EQ(in.text(NC_GLOBAL, "with_nul"), "abc");
  EXPECT_EQ(in.text(NC_GLOBAL, "with_nul").size(), 3u);
  EXPECT_EQ(in.text(NC_GLOBAL, "two_nuls"), "xyz");
  EXPECT_EQ(in.text(NC_GLOBAL, "empty"), "");
  EXPECT_EQ(in.text(NC_GLOBAL, "unicode"), "d\xc3\xa9j\xc3\xa0 vu");
  EXPECT_NO_THROW(in.expect_text(NC_GLOBAL, "with_nul", "abc"));

  EXPECT_EQ(in.strings(in.variable("station_name")), (std::vector<std::string>{"WG1", "P2", "long_nam"}));
  EXPECT_EQ(in.strings(in.variable("one_name")), (std::vector<std::string>{"piston"}));
  EXPECT_EQ(in.strings(in.variable("names", {"station"}, Stored::kString)), (std::vector<std::string>{"A", "", "B C"}));
  EXPECT_TRUE(contains(input_error([&] { in.strings(in.variable("scalar_char")); }), "scalar_char: expected strings"));
}

// ===========================================================================
// Writer failures: std::runtime_error "PATH: WHAT: <netCDF message>"
TEST_F(NetcdfDataset, WriterFailuresAreRuntimeErrorsNamingThePath) {
  const std::string nowhere = path("no_such_directory/out.nc");
  std::string message = runtime_error([&] {
    OutputFile out;
    out.create(nowhere);
  });
  // The netCDF message after the prefix is HDF5's guess ("Permission denied" in netCDF 4.9.0).
  EXPECT_TRUE(starts_with(message, nowhere + ": cannot create: ")) << message;
  EXPECT_GT(message.size(), (nowhere + ": cannot create: ").size()) << message;
  EXPECT_FALSE(std::filesystem::exists(nowhere));

  const std::string file = path("writer.nc");
  OutputFile out;
  out.create(file);
  const int time_dim = out.def_dim("time", 3);
  message = runtime_error([&] { out.def_dim("time", 4); });
  EXPECT_TRUE(starts_with(message, file + ": dimension time: NetCDF: ")) << message;
  message = runtime_error([&] { out.def_double("u", {time_dim + 7}, "m s-1", "velocity"); });
  EXPECT_TRUE(starts_with(message, file + ": variable u: NetCDF: ")) << message;
  message = runtime_error([&] { out.put_text(1234, "units", "m"); });
  EXPECT_TRUE(starts_with(message, file + ": attribute units: NetCDF: ")) << message;
  const int u = out.def_double("u", {time_dim}, "m s-1", "velocity");
  out.end_define();
  const double values[4] = {1, 2, 3, 4};
  message = runtime_error([&] { out.put_block(u, {2}, {2}, values); });  // past the fixed dimension
  EXPECT_TRUE(starts_with(message, file + ": writing records: NetCDF: ")) << message;
  // put_all of a vector that does not fill the variable (nc_put_var would read past its end).
  message = runtime_error([&] { out.put_all(u, {1.0, 2.0}); });
  EXPECT_EQ(message, file + ": writing variable u: 2 values for a variable of 3");
  EXPECT_NO_THROW(out.put_all(u, {1.0, 2.0, 3.0}));
  out.close();
  message = runtime_error([&] { out.put_text(NC_GLOBAL, "title", "after close"); });
  EXPECT_TRUE(starts_with(message, file + ": attribute title: NetCDF: ")) << message;

  EXPECT_NO_THROW(netcdf::check(NC_NOERR, file, "anything"));
  EXPECT_EQ(runtime_error([&] { netcdf::check(NC_ENOTVAR, file, "variable eta"); }),
            file + ": variable eta: " + nc_strerror(NC_ENOTVAR));
}

// ===========================================================================
// The format signature and the chunk sizing.
TEST_F(NetcdfDataset, SignatureOfEveryNetcdfFormatAndOfAnHdf5UserBlock) {
  for (int format : {0, NC_64BIT_OFFSET, NC_64BIT_DATA, NC_NETCDF4, NC_NETCDF4 | NC_CLASSIC_MODEL}) {
    const std::string file = raw_file("format" + std::to_string(format) + ".nc", format, [](int id) {
      int dim = -1;
      nc(nc_def_dim(id, "x", 1, &dim));
    });
    EXPECT_TRUE(netcdf::has_netcdf_signature(file)) << "format flags " << format;
  }
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  };
  const std::string hdf5("\x89HDF\r\n\x1a\n", 8);
  EXPECT_TRUE(netcdf::has_netcdf_signature(write("block512.h5", std::string(512, ' ') + hdf5 + std::string(64, '\0'))));
  EXPECT_TRUE(netcdf::has_netcdf_signature(write("block2048.h5", std::string(2048, ' ') + hdf5)));
  EXPECT_FALSE(netcdf::has_netcdf_signature(write("block100.h5", std::string(100, ' ') + hdf5 + std::string(600, ' '))));
  EXPECT_FALSE(netcdf::has_netcdf_signature(write("cdf3.nc", std::string("CDF\x03", 4) + std::string(60, '\0'))));
  EXPECT_FALSE(netcdf::has_netcdf_signature(write("cdf_short.nc", "CDF")));
  EXPECT_FALSE(netcdf::has_netcdf_signature(write("empty.nc", "")));
}

TEST(NetcdfChunks, RecordsPerChunkFillsAboutTheChunkSize) {
  EXPECT_EQ(netcdf::records_per_chunk(1000), (std::size_t{4} << 20) / 1000);
  EXPECT_EQ(netcdf::records_per_chunk(24, netcdf::kGaugeChunkBytes), 65536u / 24u);
  EXPECT_EQ(netcdf::records_per_chunk(std::size_t{8} << 20), 1u);  // a record larger than a chunk: one per chunk
  EXPECT_EQ(netcdf::records_per_chunk(0, 100), 100u);
  EXPECT_EQ(netcdf::kBoundaryChunkBytes, std::size_t{4} << 20);
  EXPECT_EQ(netcdf::kGaugeChunkBytes, std::size_t{64} << 10);
}
