// The one wrapper over the netCDF-C API for every NetCDF file hycoast writes
// (boundary files, gauge files, sph_nearshore checkpoints) or reads (boundary
// files, checkpoints, gauge records of hycoast and of other tools).
//
// Why a wrapper: the C API answers every call with a status code, and the
// project's rule is that a failure names the file and the field. The two
// directions fail for different reasons and so differently:
//   - OutputFile: a failure is the machine's (disk full, permissions):
//     std::runtime_error "PATH: WHAT: <netCDF message>", exit status 1.
//   - InputFile: a failure is the input's (truncated, foreign or edited file):
//     InputError "PATH: FIELD: expected ...", exit status 2.
// Schemas (which variables, units and ranges a file must have) stay with
// their formats; this header only knows NetCDF and CF.
#pragma once

#include <netcdf.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hycoast::netcdf {

// Throws std::runtime_error "PATH: WHAT: <netCDF message>" unless status is NC_NOERR.
void check(int status, const std::string& path, const std::string& what);

// True when `path` starts like a NetCDF file: a classic CDF header (versions
// 1, 2, 5) or the HDF5 signature of NetCDF-4 at 0, 512, 1024, ... (HDF5 allows
// a user block before it). Lets a reader tell "not NetCDF at all" (a text
// record, a wrong file) from "NetCDF, but damaged" before netCDF-C's generic message.
bool has_netcdf_signature(const std::string& path);

// What a classic-format file (CDF-1, CDF-2 64-bit offset, CDF-5) at `path`
// lacks when it is shorter than its header lays out: the header itself cut
// ("file size"), or the data of a variable ("variable NAME", with the record
// and the bytes expected and found). Nothing for a whole file, or a file of
// another format. netCDF-C 4.9.0 opens such a file without an error and reads
// the lost bytes as zeros; InputFile refuses it with this message.
struct ClassicShortfall {
  std::string field;     // "file size", "header" or "variable NAME"
  std::string expected;  // e.g. "data cut short in record 19 of 20: expected at least N bytes ..."
};
std::optional<ClassicShortfall> classic_shortfall(const std::string& path);

// Records per chunk along time so that the largest per-record slab
// (`largest_record_bytes`) makes a chunk of about `chunk_bytes`. HDF5 stores
// whole chunks, so a file is at least one chunk per variable: 4 MiB suits the
// boundary file's large records (streaming at disk speed); the gauge files,
// a few stations per record, use 64 KiB (kGaugeChunkBytes) so that a short
// record does not make a 12 MiB file.
inline constexpr std::size_t kBoundaryChunkBytes = std::size_t{4} << 20;
inline constexpr std::size_t kGaugeChunkBytes = std::size_t{64} << 10;
std::size_t records_per_chunk(std::size_t largest_record_bytes, std::size_t chunk_bytes = kBoundaryChunkBytes);

// A file being written, closed on destruction (errors on that path are
// ignored: close() is the checked way, called before AtomicOutput::commit()).
class OutputFile {
 public:
  OutputFile() = default;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();
  // NetCDF-4 (HDF5) file, clobbering any file at `path`. Separate from the
  // constructor so that a writer validates its input before any file exists.
  void create(const std::string& path);
  void close();
  const std::string& path() const { return path_; }

  // Attributes of `varid` (NC_GLOBAL for the file's own).
  void put_text(int varid, const std::string& name, const std::string& value) const;
  void put_double(int varid, const std::string& name, double value) const;
  void put_int(int varid, const std::string& name, int value) const;
  void put_int64(int varid, const std::string& name, long long value) const;  // counters past 2^31

  int def_dim(const std::string& name, std::size_t length) const;  // 0: unlimited
  // A double variable with `units` and `long_name` (and `standard_name` if not empty).
  int def_double(const std::string& name, const std::vector<int>& dims, const std::string& units,
                 const std::string& long_name, const std::string& standard_name = "") const;
  // The CF time coordinate (units, calendar, axis T) over `time_dim`.
  int def_time(int time_dim, const std::string& units) const;
  // The CF discrete-sampling station identifier: station_name(station), cf_role timeseries_id.
  int def_station_name(int station_dim) const;
  // Chunks of `records` along the first (record) dimension, whole along the
  // others: a writer that buffers `records` records writes whole chunks.
  void def_record_chunks(int varid, std::size_t records) const;
  // No chunk cache for `varid`: whole chunks then go from the caller's buffer
  // straight to disk instead of being copied through the cache.
  void bypass_chunk_cache(int varid) const;
  void end_define() const;

  void put_all(int varid, const std::vector<double>& values) const;
  // Writes `values` into [start, start + count) along each dimension (nothing when a count is 0).
  void put_block(int varid, const std::vector<std::size_t>& start, const std::vector<std::size_t>& count,
                 const double* values) const;
  void put_strings(int varid, const std::vector<std::string>& values) const;

 private:
  int id_ = -1;
  std::string path_;
};

// How a reader wants a variable stored.
enum class Stored {
  kFloatingPoint,  // double or float, read as double (files of other tools)
  kDouble,         // exactly double (a state resumed bit for bit)
  kString,         // NC_STRING, or (classic files) char with the string length as one more, last dimension
};

// A file being read. Every problem (missing, mistyped, unreadable, NaN or
// never written) throws InputError naming the file, the field and what was
// expected; fields are named as a user finds them in `ncdump -h`:
// "global attribute title", "eta: attribute units", "variable u", "dimension layer".
class InputFile {
 public:
  // Opens `path` read-only; a failure is "PATH: cannot open as NetCDF
  // (<netCDF message>): EXPECTATION" (e.g. "expected a sph_nearshore checkpoint"),
  // or, for a classic-format file shorter than its header lays out, the
  // classic_shortfall() message.
  InputFile(const std::string& path, const std::string& expectation);
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();
  const std::string& path() const { return path_; }

  // Throws InputError "PATH: FIELD: EXPECTED" (FIELD may be empty).
  [[noreturn]] void fail(const std::string& field, const std::string& expected) const;

  // --- attributes of `varid` (NC_GLOBAL for the file's own) ---------------
  bool has_attribute(int varid, const std::string& name) const;
  // "global attribute NAME" or "VARIABLE: attribute NAME", for messages.
  std::string attribute_field(int varid, const std::string& name) const;
  // A text attribute: NC_CHAR, or one NC_STRING (how netCDF4-python/xarray
  // store non-ASCII text); trailing NULs (C writers that count the terminator)
  // are dropped. Missing or not text: bad input.
  std::string text(int varid, const std::string& name) const;
  // The same, or nothing when the attribute is absent (optional metadata such as units).
  std::optional<std::string> optional_text(int varid, const std::string& name) const;
  // text() == expected, else bad input: expected "EXPECTED", got "VALUE".
  void expect_text(int varid, const std::string& name, const std::string& expected) const;
  // One number of any numeric type.
  double number(int varid, const std::string& name) const;
  // One number with an integral value (of any numeric type; int64 read exactly).
  long long integer(int varid, const std::string& name) const;

  // --- dimensions ---------------------------------------------------------
  std::size_t dimension(const std::string& name) const;          // missing: bad input
  std::size_t dimension_or_zero(const std::string& name) const;  // for optional parts of a file
  std::size_t dimension_length(int dimid) const;

  // --- variables ----------------------------------------------------------
  int variable_count() const;
  bool has_variable(const std::string& name) const;
  int variable(const std::string& name) const;  // missing: bad input
  // `name` stored as `stored` over exactly the dimensions `dims` (by name).
  int variable(const std::string& name, const std::vector<std::string>& dims, Stored stored) const;
  std::string variable_name(int varid) const;
  nc_type type(int varid) const;
  std::vector<int> dimension_ids(int varid) const;

  // Every value of a numeric variable in file order, as double, checked: a
  // NaN, an infinity or a fill value (netCDF's default for double or float,
  // _FillValue, missing_value: a record never written) is bad input naming
  // the element as the variable name followed by `where(index)` (default "[index]").
  using ElementName = std::function<std::string(std::size_t index)>;
  std::vector<double> values(int varid, const ElementName& where = {}) const;
  // Every value as stored, fill values and NaN included (a dry probe's fill
  // value is a reading, a resumed state is taken as it was written).
  std::vector<double> values_as_stored(int varid) const;
  // A string variable: NC_STRING over any dimensions, or a char array whose
  // last dimension is the string length (classic files; cut at the first NUL,
  // trailing blanks dropped).
  std::vector<std::string> strings(int varid) const;

 private:
  std::vector<double> read_doubles(int varid, const ElementName* where) const;
  // Fails with "cannot read (<netCDF message>): truncated or corrupt file".
  void read_check(int status, const std::string& field) const;

  std::string path_;
  int id_ = -1;
};

}  // namespace hycoast::netcdf
