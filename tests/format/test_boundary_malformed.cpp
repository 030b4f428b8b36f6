// Bad boundary files, one per class of bad input the reader must reject
// (issue 2): each is made here from a valid file, and each must be refused by
// read_file() with a message naming the file and the problem, and by
// `boundary_info` with exit status 2 and the same message.
#include <gtest/gtest.h>
#include <netcdf.h>
#include <sys/wait.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <sstream>

#include "boundary_fixture.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/timeseries_writer.hpp"

using namespace hycoast;
using namespace hycoast::boundary;

namespace {

const std::string kTool = std::string(HYCOAST_BINARY_DIR) + "/interface_format/boundary_info";

void nc(int status) { ASSERT_EQ(status, NC_NOERR) << nc_strerror(status); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class Malformed : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = std::make_unique<test::TempPath>(
        std::string("malformed_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    wave_.stations = 2;
    wave_.layers = 3;
    wave_.records = 20;
    write_file(path(), wave_.make());
  }
  const std::string& path() const { return file_->path; }

  // Opens the valid file for writing, applies `edit` to it, closes it.
  void edit(const std::function<void(int ncid)>& change) {
    int ncid = -1;
    nc(nc_open(path().c_str(), NC_WRITE, &ncid));
    change(ncid);
    nc(nc_close(ncid));
  }
  static int var(int ncid, const char* name) {
    int id = -1;
    EXPECT_EQ(nc_inq_varid(ncid, name, &id), NC_NOERR) << name;
    return id;
  }
  static void put(int ncid, const char* name, std::vector<std::size_t> index, double value) {
    nc(nc_put_var1_double(ncid, var(ncid, name), index.data(), &value));
  }
  static double get(int ncid, const char* name, std::vector<std::size_t> index) {
    double value = 0.0;
    nc(nc_get_var1_double(ncid, var(ncid, name), index.data(), &value));
    return value;
  }

  // read_file() must throw an InputError naming the file and every `needle`;
  // boundary_info must exit 2 and print that message on stderr, nothing on stdout.
  void expect_rejected(const std::vector<std::string>& needles) {
    std::string message;
    try {
      read_file(path());
      ADD_FAILURE() << "read_file accepted the malformed file";
      return;
    } catch (const InputError& e) {
      message = e.what();
    }
    EXPECT_EQ(message.rfind(path() + ": ", 0), 0u) << "the message must start with the file: " << message;
    for (const auto& needle : needles) EXPECT_NE(message.find(needle), std::string::npos) << "'" << needle << "' not in: " << message;

    const std::string out = path() + ".stdout", err = path() + ".stderr";
    const std::string command = "'" + kTool + "' '" + path() + "' > '" + out + "' 2> '" + err + "'";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), kExitBadInput);
    const std::string tool_err = slurp(err), tool_out = slurp(out);
    EXPECT_NE(tool_err.find(message), std::string::npos) << "boundary_info stderr: " << tool_err;
    EXPECT_EQ(tool_out, "");
    std::remove(out.c_str());
    std::remove(err.c_str());
  }

  test::WaveFixture wave_;
  std::unique_ptr<test::TempPath> file_;
};

}  // namespace

TEST_F(Malformed, ValidFileIsAcceptedByTheTool) {
  const std::string out = path() + ".stdout";
  const int status = std::system(("'" + kTool + "' '" + path() + "' > '" + out + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kExitSuccess);
  const std::string text = slurp(out);
  EXPECT_NE(text.find("valid hycoast boundary file"), std::string::npos) << text;
  EXPECT_NE(text.find("stations: 2"), std::string::npos) << text;
  EXPECT_NE(text.find("layers: 3"), std::string::npos) << text;
  EXPECT_NE(text.find("records: 20, time 0 .. 0.95 s"), std::string::npos) << text;
  EXPECT_NE(text.find("dt: 0.05 s (uniform)"), std::string::npos) << text;
  EXPECT_NE(text.find("SHA-256 " + sha256_hex(wave_.make().header.provenance.case_text)), std::string::npos);
  std::remove(out.c_str());
}

TEST_F(Malformed, MissingVariable) {
  edit([](int ncid) { nc(nc_rename_var(ncid, var(ncid, "u"), "u_renamed")); });
  expect_rejected({"variable u", "missing"});
}

TEST_F(Malformed, WrongUnitsOfVelocity) {
  edit([](int ncid) { nc(nc_put_att_text(ncid, var(ncid, "w"), "units", 6, "cm s-1")); });
  expect_rejected({"w: attribute units", "expected \"m s-1\"", "got \"cm s-1\""});
}

TEST_F(Malformed, TimeWithoutReferenceDate) {
  edit([](int ncid) { nc(nc_put_att_text(ncid, var(ncid, "time"), "units", 1, "s")); });
  expect_rejected({"time: attribute units", "seconds since 2000-01-01 00:00:00", "got \"s\""});
}

TEST_F(Malformed, MissingUnits) {
  edit([](int ncid) { nc(nc_del_att(ncid, var(ncid, "depth"), "units")); });
  expect_rejected({"depth: attribute units", "missing"});
}

TEST_F(Malformed, InterfaceDimensionNotLayerPlusOne) {
  edit([](int ncid) {
    int dim = -1;
    nc(nc_inq_dimid(ncid, "interface", &dim));
    nc(nc_redef(ncid));
    nc(nc_rename_dim(ncid, dim, "interface_written"));
    nc(nc_def_dim(ncid, "interface", 5, &dim));
  });
  expect_rejected({"dimension interface", "expected layer + 1 = 4, got 5"});
}

TEST_F(Malformed, VariableOnWrongDimensions) {
  edit([](int ncid) {
    nc(nc_redef(ncid));
    nc(nc_rename_var(ncid, var(ncid, "w"), "w_written"));
    int dims[3];
    nc(nc_inq_dimid(ncid, "time", &dims[0]));
    nc(nc_inq_dimid(ncid, "station", &dims[1]));
    nc(nc_inq_dimid(ncid, "layer", &dims[2]));
    int id = -1;
    nc(nc_def_var(ncid, "w", NC_DOUBLE, 3, dims, &id));
    nc(nc_put_att_text(ncid, id, "units", 5, "m s-1"));
  });
  expect_rejected({"w: expected dimensions (time, station, interface), got (time, station, layer)"});
}

TEST_F(Malformed, NonIncreasingTime) {
  edit([](int ncid) { put(ncid, "time", {5}, 0.1); });
  expect_rejected({"time[5]", "non-increasing time: 0.1 s after 0.2 s"});
}

TEST_F(Malformed, DuplicatedTime) {
  edit([](int ncid) { put(ncid, "time", {5}, get(ncid, "time", {4})); });
  expect_rejected({"time[5]", "duplicated time 0.2 s (records 4 and 5)"});
}

TEST_F(Malformed, NaNInVelocity) {
  edit([](int ncid) { put(ncid, "u", {7, 1, 2}, std::numeric_limits<double>::quiet_NaN()); });
  expect_rejected({"u[record 7 (t = 0.35 s), station 1, layer 2]", "NaN"});
}

TEST_F(Malformed, FillValueInSurfaceElevation) {
  edit([](int ncid) { put(ncid, "eta", {3, 0}, NC_FILL_DOUBLE); });
  expect_rejected({"eta[record 3 (t = 0.15 s), station 0]", "fill value"});
}

TEST_F(Malformed, RecordsNeverWritten) {
  // A writer that died after extending time: the other variables hold fill values.
  edit([](int ncid) { put(ncid, "time", {20}, 1.0); });
  expect_rejected({"eta[record 20 (t = 1 s), station 0]", "fill value", "never written"});
}

TEST_F(Malformed, ZeroDepth) {
  edit([](int ncid) { put(ncid, "depth", {1}, 0.0); });
  expect_rejected({"depth[1]", "expected a still-water depth > 0 m, got 0"});
}

TEST_F(Malformed, NegativeDepth) {
  edit([](int ncid) { put(ncid, "depth", {0}, -0.5); });
  expect_rejected({"depth[0]", "got -0.5"});
}

TEST_F(Malformed, InterfacesOutOfOrder) {
  edit([](int ncid) {
    const double lower = get(ncid, "z_interface", {2, 0, 1}), upper = get(ncid, "z_interface", {2, 0, 2});
    put(ncid, "z_interface", {2, 0, 1}, upper);
    put(ncid, "z_interface", {2, 0, 2}, lower);
  });
  expect_rejected({"z_interface[record 2 (t = 0.1 s), station 0, interface 2]", "interfaces out of order"});
}

TEST_F(Malformed, InterfaceNotWhereSigmaPutsIt) {
  edit([](int ncid) { put(ncid, "z_interface", {2, 1, 1}, get(ncid, "z_interface", {2, 1, 1}) + 0.01); });
  expect_rejected({"z_interface[record 2 (t = 0.1 s), station 1, interface 1]",
                   "expected eta + sigma_interface * (depth + eta)"});
}

TEST_F(Malformed, SurfaceBelowBed) {
  edit([](int ncid) { put(ncid, "eta", {4, 0}, -0.6); });
  expect_rejected({"eta[record 4 (t = 0.2 s), station 0]", "lies at or below the bed"});
}

TEST_F(Malformed, SigmaNotFromBedToSurface) {
  edit([](int ncid) { put(ncid, "sigma_interface", {0}, -0.9); });
  expect_rejected({"sigma_interface", "expected -1 at the bed and 0 at the surface"});
}

TEST_F(Malformed, SigmaCentreNotMidpoint) {
  edit([](int ncid) { put(ncid, "sigma", {1}, -0.3); });
  expect_rejected({"sigma[1]", "mid-point"});
}

TEST_F(Malformed, BedProfileNotIncreasing) {
  edit([](int ncid) { put(ncid, "bed_x", {2}, 1.0); });
  expect_rejected({"bed_x[2]", "strictly increasing"});
}

TEST_F(Malformed, UnsupportedFormatVersion) {
  edit([](int ncid) {
    const int version = 2;
    nc(nc_put_att_int(ncid, NC_GLOBAL, "hycoast_format_version", NC_INT, 1, &version));
  });
  expect_rejected({"hycoast_format_version", "unsupported version 2", "reads versions 1 to 1"});
}

TEST_F(Malformed, FormatVersionMissing) {
  edit([](int ncid) { nc(nc_del_att(ncid, NC_GLOBAL, "hycoast_format_version")); });
  expect_rejected({"global attribute hycoast_format_version", "missing"});
}

TEST_F(Malformed, FormatVersionAsText) {
  edit([](int ncid) {
    nc(nc_del_att(ncid, NC_GLOBAL, "hycoast_format_version"));
    nc(nc_put_att_text(ncid, NC_GLOBAL, "hycoast_format_version", 1, "1"));
  });
  expect_rejected({"global attribute hycoast_format_version", "expected one number"});
}

TEST_F(Malformed, MissingProvenanceAttribute) {
  edit([](int ncid) { nc(nc_del_att(ncid, NC_GLOBAL, "hycoast_gravity")); });
  expect_rejected({"global attribute hycoast_gravity", "missing"});
}

TEST_F(Malformed, WrongFeatureType) {
  edit([](int ncid) { nc(nc_put_att_text(ncid, NC_GLOBAL, "featureType", 10, "timeSeries")); });
  expect_rejected({"global attribute featureType", "expected \"timeSeriesProfile\", got \"timeSeries\""});
}

TEST_F(Malformed, CaseFileAlteredAfterWriting) {
  edit([](int ncid) {
    const std::string edited = "[waves]\nheight = 0.10\n";
    nc(nc_put_att_text(ncid, NC_GLOBAL, "hycoast_case_file", edited.size(), edited.data()));
  });
  expect_rejected({"hycoast_case_file_sha256", "does not match"});
}

TEST_F(Malformed, TruncatedFile) {
  const std::string bytes = slurp(path());
  std::ofstream(path(), std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size() / 2);
  expect_rejected({"truncated or corrupt"});
}

TEST_F(Malformed, EmptyFile) {
  std::ofstream(path(), std::ios::binary | std::ios::trunc);
  expect_rejected({"empty file"});
}

TEST_F(Malformed, NotANetcdfFile) {
  std::ofstream(path(), std::ios::binary | std::ios::trunc) << "time;eta;u\n0;0.0;0.0\n0.05;0.01;0.02\n";
  expect_rejected({"not a NetCDF file"});
}

TEST_F(Malformed, MissingFile) {
  std::remove(path().c_str());
  expect_rejected({"cannot open the boundary file", "No such file"});
}

// ===========================================================================
// Classic-format copies (CDF-1, CDF-2 64-bit offset, CDF-5). hycoast writes
// NetCDF-4, but a user may convert a file to a classic format; `nccopy -k
// classic` refuses the string variable station_name, so the copy is made here
// the way xarray's to_netcdf(format="NETCDF3_CLASSIC") makes it: every
// dimension, attribute and variable as it is, station_name as a char array
// over (station, name_strlen). Variables keep their order, so the fixed data
// end with bed_z and every record holds time, eta, u, w, z_interface.
namespace {

void copy_as_classic(const std::string& from, const std::string& to, int format) {
  int in = -1, out = -1;
  nc(nc_open(from.c_str(), NC_NOWRITE, &in));
  nc(nc_create(to.c_str(), NC_CLOBBER | format, &out));
  int ndims = 0, nvars = 0, natts = 0, unlimited = -1;
  nc(nc_inq(in, &ndims, &nvars, &natts, &unlimited));
  for (int d = 0; d < ndims; ++d) {
    char name[NC_MAX_NAME + 1] = {0};
    std::size_t length = 0;
    nc(nc_inq_dim(in, d, name, &length));
    int id = -1;
    nc(nc_def_dim(out, name, d == unlimited ? NC_UNLIMITED : length, &id));
    ASSERT_EQ(id, d);
  }
  auto copy_attributes = [&](int varid, int count) {
    for (int a = 0; a < count; ++a) {
      char name[NC_MAX_NAME + 1] = {0};
      nc(nc_inq_attname(in, varid, a, name));
      nc(nc_copy_att(in, varid, name, out, varid));
    }
  };
  copy_attributes(NC_GLOBAL, natts);
  std::vector<std::vector<std::string>> strings(nvars);
  for (int v = 0; v < nvars; ++v) {
    char name[NC_MAX_NAME + 1] = {0};
    nc_type type = NC_NAT;
    int rank = 0, var_natts = 0, dims[NC_MAX_VAR_DIMS];
    nc(nc_inq_var(in, v, name, &type, &rank, dims, &var_natts));
    if (type == NC_STRING) {  // one string per element of a 1-D variable
      ASSERT_EQ(rank, 1);
      std::size_t count = 0, width = 1;
      nc(nc_inq_dimlen(in, dims[0], &count));
      std::vector<char*> raw(count);
      nc(nc_get_var_string(in, v, raw.data()));
      for (char* s : raw) width = std::max(width, std::strlen(s));
      strings[v].assign(raw.begin(), raw.end());
      nc(nc_free_string(count, raw.data()));
      nc(nc_def_dim(out, "name_strlen", width, &dims[1]));
      type = NC_CHAR;
      rank = 2;
    }
    int id = -1;
    nc(nc_def_var(out, name, type, rank, dims, &id));
    ASSERT_EQ(id, v);
    copy_attributes(v, var_natts);
  }
  nc(nc_enddef(out));
  for (int v = 0; v < nvars; ++v) {
    int rank = 0, dims[NC_MAX_VAR_DIMS];
    nc(nc_inq_varndims(out, v, &rank));
    nc(nc_inq_vardimid(out, v, dims));
    std::vector<std::size_t> start(rank, 0), count(rank);
    std::size_t total = 1;
    for (int d = 0; d < rank; ++d) {
      // The copy's record dimension is still empty: take the source's length.
      nc(nc_inq_dimlen(dims[d] == unlimited ? in : out, dims[d], &count[d]));
      total *= count[d];
    }
    if (!strings[v].empty()) {
      std::vector<char> text(total, '\0');
      for (std::size_t s = 0; s < strings[v].size(); ++s) strings[v][s].copy(&text[s * count[1]], count[1]);
      nc(nc_put_vara_text(out, v, start.data(), count.data(), text.data()));
    } else {
      std::vector<double> values(total);
      nc(nc_get_vara_double(in, v, start.data(), count.data(), values.data()));
      nc(nc_put_vara_double(out, v, start.data(), count.data(), values.data()));
    }
  }
  nc(nc_close(out));
  nc(nc_close(in));
}

struct ClassicKind {
  int flags;
  int format;  // what nc_inq_format answers
  const char* name;
};
const ClassicKind kClassicKinds[] = {{0, NC_FORMAT_CLASSIC, "CDF-1 (classic)"},
                                     {NC_64BIT_OFFSET, NC_FORMAT_64BIT_OFFSET, "CDF-2 (64-bit offset)"},
                                     {NC_64BIT_DATA, NC_FORMAT_CDF5, "CDF-5"}};

void expect_same_data(const BoundaryData& got, const BoundaryData& expected) {
  const Header &g = got.header, &e = expected.header;
  ASSERT_EQ(g.station_count(), e.station_count());
  for (std::size_t s = 0; s < e.station_count(); ++s) {
    EXPECT_EQ(g.stations[s].name, e.stations[s].name);
    EXPECT_EQ(g.stations[s].x, e.stations[s].x);
    EXPECT_EQ(g.stations[s].y, e.stations[s].y);
    EXPECT_EQ(g.stations[s].depth, e.stations[s].depth);
  }
  EXPECT_EQ(g.sigma_interfaces, e.sigma_interfaces);
  EXPECT_EQ(g.bed_x, e.bed_x);
  EXPECT_EQ(g.bed_z, e.bed_z);
  EXPECT_EQ(g.has_v, e.has_v);
  EXPECT_EQ(g.provenance.case_text, e.provenance.case_text);
  EXPECT_EQ(g.provenance.case_sha256, e.provenance.case_sha256);
  EXPECT_EQ(g.provenance.title, e.provenance.title);
  EXPECT_EQ(g.provenance.gravity, e.provenance.gravity);
  EXPECT_EQ(g.provenance.hybridization_x, e.provenance.hybridization_x);
  EXPECT_EQ(got.time, expected.time);
  EXPECT_EQ(got.eta, expected.eta);
  EXPECT_EQ(got.u, expected.u);
  EXPECT_EQ(got.w, expected.w);
  EXPECT_EQ(got.z_interface, expected.z_interface);
}

}  // namespace

TEST_F(Malformed, ClassicCopiesReadAsTheNetcdf4File) {
  const BoundaryData original = read_file(path());
  const std::string netcdf4 = path() + ".netcdf4";
  std::filesystem::copy_file(path(), netcdf4);
  for (const auto& kind : kClassicKinds) {
    SCOPED_TRACE(kind.name);
    copy_as_classic(netcdf4, path(), kind.flags);
    int id = -1, format = -1;
    nc(nc_open(path().c_str(), NC_NOWRITE, &id));
    nc(nc_inq_format(id, &format));
    nc(nc_close(id));
    ASSERT_EQ(format, kind.format);
    expect_same_data(read_file(path()), original);
    const int status = std::system(("'" + kTool + "' '" + path() + "' > /dev/null").c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), kExitSuccess);
  }
  std::remove(netcdf4.c_str());
}

// A classic file cut short opens in netCDF-C 4.9.0 and reads its lost bytes
// as zeros; the reader must say that the file is cut, and where. The record
// section ends the file: `records` records of time, eta, u, w and
// z_interface (the record size below); the fixed data end with bed_z.
TEST_F(Malformed, TruncatedClassicFileCutInRecordData) {
  const std::string netcdf4 = path() + ".netcdf4";
  std::filesystem::copy_file(path(), netcdf4);
  const std::size_t S = wave_.stations, K = wave_.layers;
  const std::uintmax_t w_and_z = 2 * 8 * S * (K + 1);  // the last record's w and z_interface
  for (const auto& kind : kClassicKinds) {
    SCOPED_TRACE(kind.name);
    copy_as_classic(netcdf4, path(), kind.flags);
    const std::uintmax_t size = std::filesystem::file_size(path());
    // Into the last record's u: its last 3 values (and w, z_interface) lost.
    const std::uintmax_t cut = size - w_and_z - 3 * 8;
    std::filesystem::resize_file(path(), cut);
    expect_rejected({"variable u", "data cut short in record 19 of 20",
                     "expected at least " + std::to_string(size) + " bytes for the header's data, got " +
                         std::to_string(cut)});
  }
  std::remove(netcdf4.c_str());
}

TEST_F(Malformed, TruncatedClassicFileCutInFixedData) {
  const std::string netcdf4 = path() + ".netcdf4";
  std::filesystem::copy_file(path(), netcdf4);
  const std::size_t S = wave_.stations, K = wave_.layers;
  const std::uintmax_t record_size = 8 * (1 + S + S * K + 2 * S * (K + 1));  // time, eta, u, w, z_interface
  for (const auto& kind : kClassicKinds) {
    SCOPED_TRACE(kind.name);
    copy_as_classic(netcdf4, path(), kind.flags);
    const std::uintmax_t size = std::filesystem::file_size(path());
    // Into bed_z (3 doubles, the last fixed variable): its last value and every record lost.
    const std::uintmax_t cut = size - wave_.records * record_size - 8;
    std::filesystem::resize_file(path(), cut);
    expect_rejected({"variable bed_z", "data cut short",
                     "expected at least " + std::to_string(size) + " bytes for the header's data, got " +
                         std::to_string(cut)});
  }
  std::remove(netcdf4.c_str());
}

TEST_F(Malformed, TruncatedClassicFileCutInHeader) {
  const std::string netcdf4 = path() + ".netcdf4";
  std::filesystem::copy_file(path(), netcdf4);
  for (const auto& kind : kClassicKinds) {
    // 8: the magic number and numrecs only; 40: inside the dimensions; 400: inside the global attributes.
    for (std::uintmax_t cut : {8, 40, 400}) {
      SCOPED_TRACE(std::string(kind.name) + ", cut to " + std::to_string(cut) + " bytes");
      copy_as_classic(netcdf4, path(), kind.flags);
      std::filesystem::resize_file(path(), cut);
      expect_rejected({"file size", "header cut short", "the file ends after " + std::to_string(cut) + " bytes"});
    }
  }
  std::remove(netcdf4.c_str());
}

TEST(BoundaryInfoTool, CommandLine) {
  const std::string out = "boundary_info_cli." + std::to_string(::getpid()) + ".txt";
  auto status_of = [&](const std::string& args) {
    const int s = std::system(("'" + kTool + "' " + args + " > '" + out + "' 2>&1").c_str());
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  };
  EXPECT_EQ(status_of("--version"), kExitSuccess);
  EXPECT_EQ(slurp(out).rfind("boundary_info 0.", 0), 0u) << slurp(out);
  EXPECT_EQ(status_of("--help"), kExitSuccess);
  EXPECT_NE(slurp(out).find("FILE"), std::string::npos);
  EXPECT_EQ(status_of(""), kExitBadInput);  // FILE is required
  EXPECT_NE(slurp(out).find("FILE"), std::string::npos) << slurp(out);
  EXPECT_EQ(status_of("--no-such-flag x.nc"), kExitBadInput);
  std::remove(out.c_str());
}
