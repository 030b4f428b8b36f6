#include "hycoast/netcdf_dataset.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "hycoast/input_error.hpp"

namespace hycoast::netcdf {

void check(int status, const std::string& path, const std::string& what) {
  if (status != NC_NOERR) throw std::runtime_error(path + ": " + what + ": " + nc_strerror(status));
}

bool has_netcdf_signature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  in.seekg(0, std::ios::end);
  const auto size = static_cast<long long>(in.tellg());
  static const char hdf5[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  char head[8] = {0};
  in.seekg(0);
  in.read(head, 4);
  if (in.gcount() == 4 && std::memcmp(head, "CDF", 3) == 0 && (head[3] == 1 || head[3] == 2 || head[3] == 5)) {
    return true;
  }
  for (long long offset = 0; offset + 8 <= size; offset = offset == 0 ? 512 : offset * 2) {
    in.clear();
    in.seekg(offset);
    in.read(head, 8);
    if (in.gcount() == 8 && std::memcmp(head, hdf5, 8) == 0) return true;
  }
  return false;
}

std::optional<ClassicShortfall> classic_shortfall(const std::string& path) {
  // The layout of "The NetCDF Classic Format Specification" (netCDF-C,
  // docs/file_format_specifications.md), with CDF-5 as PnetCDF's "CDF-5 file
  // format specification" extends it (64-bit NON_NEG, five more types):
  //   header   = magic numrecs dim_list gatt_list var_list
  //   magic    = 'C' 'D' 'F' VERSION          (1: CDF-1, 2: CDF-2, 5: CDF-5)
  //   *_list   = ABSENT | tag nelems [item ...] (ABSENT: tag 0 and nelems 0)
  //   dim      = name dim_length               (length 0: the record dimension)
  //   attr     = name nc_type nelems [values]  (values padded to 4 bytes)
  //   var      = name nelems [dimid ...] vatt_list nc_type vsize begin
  //   name     = nelems chars, padded to 4 bytes
  // NON_NEG (numrecs, nelems, dim_length, dimid, vsize) is a 32-bit integer
  // in CDF-1/2 and 64-bit in CDF-5; begin is 32-bit in CDF-1, 64-bit after.
  // Data: each fixed variable from its begin; then numrecs records, each
  // holding one slab of every record variable at its begin + r recsize, where
  // recsize is the sum of the slabs, each padded to 4 bytes, except that the
  // slab of a file's only record variable is not padded ("Note on padding").
  // vsize is not used: it saturates for variables over 4 GiB; sizes are
  // computed from the dimensions, as netCDF-C does. Trailing padding holds
  // no data, so a file is whole when it reaches the end of every variable's
  // last value.
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  in.seekg(0, std::ios::end);
  const std::uint64_t size = static_cast<std::uint64_t>(std::max<std::streamoff>(0, in.tellg()));
  in.seekg(0);
  char magic[4] = {0};
  if (size < 4 || !in.read(magic, 4) || std::memcmp(magic, "CDF", 3) != 0) return std::nullopt;
  const int version = magic[3];
  if (version != 1 && version != 2 && version != 5) return std::nullopt;
  const std::string kind = version == 1 ? "CDF-1" : version == 2 ? "CDF-2" : "CDF-5";

  constexpr std::uint64_t kDimensionTag = 0x0A, kVariableTag = 0x0B, kAttributeTag = 0x0C;
  struct Stop {  // ends the parse: the header is cut (or corrupt)
    ClassicShortfall shortfall;
  };
  std::uint64_t position = 4;
  std::string part = "numrecs";  // what is being read, for the message
  auto cut = [&]() -> Stop {
    return Stop{{"file size", "classic NetCDF header cut short: the file ends after " + std::to_string(size) +
                                  " bytes, inside " + part + " (truncated file?)"}};
  };
  auto corrupt = [&](const std::string& what) -> Stop {
    return Stop{{"header", "not a valid " + kind + " NetCDF header: " + what + " at byte " + std::to_string(position)}};
  };
  auto skip = [&](std::uint64_t bytes) {
    if (bytes > size - position) throw cut();
    position += bytes;
    in.seekg(static_cast<std::streamoff>(position));
  };
  auto big_endian = [&](int bytes) {
    if (static_cast<std::uint64_t>(bytes) > size - position) throw cut();
    unsigned char raw[8] = {0};
    in.read(reinterpret_cast<char*>(raw), bytes);
    position += static_cast<std::uint64_t>(bytes);
    std::uint64_t value = 0;
    for (int i = 0; i < bytes; ++i) value = value << 8 | raw[i];
    return value;
  };
  // NON_NEG: read unsigned in CDF-1/2 as netCDF-C does (a vsize of 2^32 - 1
  // marks a variable over 4 GiB); a signed 64-bit integer in CDF-5.
  const int non_neg_bytes = version == 5 ? 8 : 4;
  auto non_neg = [&]() {
    const std::uint64_t value = big_endian(non_neg_bytes);
    if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      throw corrupt("negative count " + std::to_string(static_cast<std::int64_t>(value)));
    }
    return value;
  };
  // The list's element count after its tag; `least_bytes` per element bounds
  // it by what is left of the file (an absurd count is a cut or corrupt header).
  auto list = [&](std::uint64_t tag, std::uint64_t least_bytes) -> std::uint64_t {
    const std::uint64_t at = position, got = big_endian(4), count = non_neg();
    if (got == 0 && count == 0) return 0;  // ABSENT
    if (got != tag) {
      position = at;  // the message names the tag's byte
      throw corrupt("list tag " + std::to_string(got) + " where " + std::to_string(tag) + " belongs");
    }
    if (count > (size - position) / least_bytes) throw cut();
    return count;
  };
  auto padded = [](std::uint64_t bytes) { return (bytes + 3) / 4 * 4; };
  auto name = [&]() {
    const std::uint64_t length = non_neg();
    if (length > 4 * NC_MAX_NAME) throw corrupt("a name of " + std::to_string(length) + " bytes");
    if (padded(length) > size - position) throw cut();
    std::string text(length, '\0');
    in.read(text.data(), static_cast<std::streamsize>(length));
    position += length;
    skip(padded(length) - length);
    return text;
  };
  // External size of a value of each type: NC_BYTE .. NC_DOUBLE, then CDF-5's NC_UBYTE .. NC_UINT64.
  auto type_size = [&]() -> std::uint64_t {
    static const std::uint64_t sizes[] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
    const std::uint64_t type = big_endian(4);
    if (type < 1 || type > (version == 5 ? 11u : 6u)) throw corrupt("unknown type " + std::to_string(type));
    return sizes[type];
  };
  auto attributes = [&]() {
    const std::uint64_t count = list(kAttributeTag, 2 * non_neg_bytes + 8);
    for (std::uint64_t a = 0; a < count; ++a) {
      name();
      const std::uint64_t bytes = type_size(), values = non_neg();
      if (values > (size - position) / bytes) throw cut();
      skip(padded(values * bytes));
    }
  };

  struct Variable {
    std::string name;
    bool record = false;
    std::uint64_t slab = 0, begin = 0;  // bytes of data (of one record for a record variable), file offset
  };
  std::vector<Variable> variables;
  std::uint64_t numrecs = 0;
  try {
    numrecs = big_endian(non_neg_bytes);
    // STREAMING (all bits set): the record count is unknown, so only the fixed data are checked.
    if (numrecs == (version == 5 ? ~std::uint64_t{0} : 0xFFFFFFFFu)) numrecs = 0;
    if (numrecs > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) throw corrupt("negative numrecs");
    part = "the dimension list";
    std::vector<std::uint64_t> dimension_lengths(list(kDimensionTag, 2 * non_neg_bytes + 4));
    for (auto& length : dimension_lengths) {
      name();
      length = non_neg();
    }
    part = "the global attributes";
    attributes();
    part = "the variable list";
    const std::uint64_t count = list(kVariableTag, 4 * non_neg_bytes + 4 * 4);
    for (std::uint64_t v = 0; v < count; ++v) {
      Variable var;
      var.name = name();
      part = "the header entry of variable " + var.name;
      const std::uint64_t rank = non_neg();
      if (rank > NC_MAX_VAR_DIMS) throw corrupt("variable " + var.name + " of rank " + std::to_string(rank));
      std::uint64_t values = 1;
      for (std::uint64_t d = 0; d < rank; ++d) {
        const std::uint64_t dimid = non_neg();
        if (dimid >= dimension_lengths.size()) throw corrupt("variable " + var.name + " on dimension " + std::to_string(dimid));
        if (dimension_lengths[dimid] == 0 && d == 0) {
          var.record = true;  // the record dimension counts in records, not in the slab
        } else if (__builtin_mul_overflow(values, dimension_lengths[dimid], &values)) {
          throw corrupt("variable " + var.name + " larger than 2^64 values");
        }
      }
      attributes();
      if (__builtin_mul_overflow(values, type_size(), &var.slab)) throw corrupt("variable " + var.name + " larger than 2^64 bytes");
      non_neg();  // vsize
      var.begin = big_endian(version == 1 ? 4 : 8);
      variables.push_back(var);
      part = "the variable list";
    }
  } catch (const Stop& stop) {
    return stop.shortfall;
  }

  // Sums and ends in 128 bits: counts and offsets are 64-bit, their products may not fit.
  using Bytes = unsigned __int128;
  const auto record_variables = std::count_if(variables.begin(), variables.end(), [](const Variable& v) { return v.record; });
  Bytes record_size = 0;
  for (const auto& v : variables) {
    if (v.record) record_size += record_variables == 1 ? v.slab : padded(v.slab);
  }
  if (record_size >> 64) return ClassicShortfall{"header", "not a valid " + kind + " NetCDF header: records over 2^64 bytes"};
  auto text = [](Bytes value) {
    std::string digits;
    do digits.insert(digits.begin(), char('0' + int(value % 10))); while (value /= 10);
    return digits;
  };
  // The end of every variable's data, and where each first falls short of
  // the file: the variable named is the one whose data the cut hits first.
  Bytes needed = 0, first_short = ~Bytes{0};
  const Variable* culprit = nullptr;
  std::uint64_t culprit_record = 0;
  for (const auto& v : variables) {
    if (v.slab == 0 || (v.record && numrecs == 0)) continue;
    const Bytes begin = v.begin, last_end = begin + (v.record ? (numrecs - 1) * record_size : 0) + v.slab;
    needed = std::max(needed, last_end);
    if (last_end <= size) continue;
    // The first record whose slab is not whole (0: fixed data, or the first record).
    const std::uint64_t record =
        v.record && size >= begin + v.slab ? static_cast<std::uint64_t>((size - begin - v.slab) / record_size) + 1 : 0;
    const Bytes start = begin + record * record_size;
    if (start < first_short) {
      first_short = start;
      culprit = &v;
      culprit_record = record;
    }
  }
  if (!culprit) return std::nullopt;
  std::string where = "data cut short";
  if (culprit->record) where += " in record " + std::to_string(culprit_record) + " of " + std::to_string(numrecs);
  return ClassicShortfall{"variable " + culprit->name, where + ": expected at least " + text(needed) +
                                                          " bytes for the header's data, got " + std::to_string(size) +
                                                          " (truncated file?)"};
}

std::size_t records_per_chunk(std::size_t largest_record_bytes, std::size_t chunk_bytes) {
  return std::max<std::size_t>(1, chunk_bytes / std::max<std::size_t>(1, largest_record_bytes));
}

// ===========================================================================
// Writing
OutputFile::~OutputFile() {
  if (id_ >= 0) nc_close(id_);
}

void OutputFile::create(const std::string& path) {
  path_ = path;
  check(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id_), path, "cannot create");
}

void OutputFile::close() {
  if (id_ < 0) return;
  const int id = id_;
  id_ = -1;
  check(nc_close(id), path_, "cannot close");
}

void OutputFile::put_text(int varid, const std::string& name, const std::string& value) const {
  check(nc_put_att_text(id_, varid, name.c_str(), value.size(), value.data()), path_, "attribute " + name);
}

void OutputFile::put_double(int varid, const std::string& name, double value) const {
  check(nc_put_att_double(id_, varid, name.c_str(), NC_DOUBLE, 1, &value), path_, "attribute " + name);
}

void OutputFile::put_int(int varid, const std::string& name, int value) const {
  check(nc_put_att_int(id_, varid, name.c_str(), NC_INT, 1, &value), path_, "attribute " + name);
}

void OutputFile::put_int64(int varid, const std::string& name, long long value) const {
  check(nc_put_att_longlong(id_, varid, name.c_str(), NC_INT64, 1, &value), path_, "attribute " + name);
}

int OutputFile::def_dim(const std::string& name, std::size_t length) const {
  int dimid = -1;
  check(nc_def_dim(id_, name.c_str(), length == 0 ? NC_UNLIMITED : length, &dimid), path_, "dimension " + name);
  return dimid;
}

int OutputFile::def_double(const std::string& name, const std::vector<int>& dims, const std::string& units,
                           const std::string& long_name, const std::string& standard_name) const {
  int varid = -1;
  check(nc_def_var(id_, name.c_str(), NC_DOUBLE, static_cast<int>(dims.size()), dims.data(), &varid), path_,
        "variable " + name);
  if (!standard_name.empty()) put_text(varid, "standard_name", standard_name);
  put_text(varid, "long_name", long_name);
  put_text(varid, "units", units);
  return varid;
}

int OutputFile::def_time(int time_dim, const std::string& units) const {
  const int varid = def_double("time", {time_dim}, units, "time since the start of the simulation", "time");
  put_text(varid, "calendar", "standard");
  put_text(varid, "axis", "T");
  return varid;
}

int OutputFile::def_station_name(int station_dim) const {
  int varid = -1;
  check(nc_def_var(id_, "station_name", NC_STRING, 1, &station_dim, &varid), path_, "variable station_name");
  put_text(varid, "long_name", "station name");
  put_text(varid, "cf_role", "timeseries_id");
  return varid;
}

void OutputFile::def_record_chunks(int varid, std::size_t records) const {
  char name[NC_MAX_NAME + 1] = {0};
  int ndims = 0;
  int dims[NC_MAX_VAR_DIMS];
  check(nc_inq_var(id_, varid, name, nullptr, &ndims, dims, nullptr), path_, "variable");
  std::vector<std::size_t> chunks(static_cast<std::size_t>(ndims));
  chunks[0] = records;
  for (int d = 1; d < ndims; ++d) check(nc_inq_dimlen(id_, dims[d], &chunks[d]), path_, "dimension length");
  check(nc_def_var_chunking(id_, varid, NC_CHUNKED, chunks.data()), path_, std::string("chunking of ") + name);
}

void OutputFile::bypass_chunk_cache(int varid) const {
  check(nc_set_var_chunk_cache(id_, varid, 0, 0, 0.0f), path_, "chunk cache");
}

void OutputFile::end_define() const { check(nc_enddef(id_), path_, "end of definitions"); }

void OutputFile::put_all(int varid, const std::vector<double>& values) const {
  // nc_put_var reads as many values as the variable holds: a shorter vector
  // would be read past its end.
  int ndims = 0;
  check(nc_inq_varndims(id_, varid, &ndims), path_, "inquiring a variable");
  std::vector<int> dims(ndims);
  if (ndims) check(nc_inq_vardimid(id_, varid, dims.data()), path_, "inquiring a variable");
  std::size_t size = 1;
  for (int dim : dims) {
    std::size_t length = 0;
    check(nc_inq_dimlen(id_, dim, &length), path_, "inquiring a dimension");
    size *= length;
  }
  if (values.size() != size) {
    char name[NC_MAX_NAME + 1] = {};
    nc_inq_varname(id_, varid, name);
    throw std::runtime_error(path_ + ": writing variable " + name + ": " + std::to_string(values.size()) +
                             " values for a variable of " + std::to_string(size));
  }
  check(nc_put_var_double(id_, varid, values.data()), path_, "writing a variable");
}

void OutputFile::put_block(int varid, const std::vector<std::size_t>& start, const std::vector<std::size_t>& count,
                           const double* values) const {
  if (std::find(count.begin(), count.end(), std::size_t{0}) != count.end()) return;
  check(nc_put_vara_double(id_, varid, start.data(), count.data(), values), path_, "writing records");
}

void OutputFile::put_strings(int varid, const std::vector<std::string>& values) const {
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  check(nc_put_var_string(id_, varid, pointers.data()), path_, "writing strings");
}

// ===========================================================================
// Reading
namespace {
// Whether values[0, n) holds a NaN, an infinity or one of `fills`, in
// branch-free passes: the element-by-element scan that names the culprit
// runs only on a bad block, and a good file (the common case) is checked
// without a branch per value (read_file keeps its speed with the extra
// infinity check).
bool block_is_suspect(const double* values, std::size_t n, const std::vector<double>& fills) {
  int suspect = 0;
  for (std::size_t i = 0; i < n; ++i) suspect |= !(std::fabs(values[i]) <= std::numeric_limits<double>::max());
  for (double f : fills) {
    for (std::size_t i = 0; i < n; ++i) suspect |= values[i] == f;
  }
  return suspect != 0;
}

std::string list(const std::vector<std::string>& names) {
  std::string out = "(";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out + ")";
}
}  // namespace

InputFile::InputFile(const std::string& path, const std::string& expectation) : path_(path) {
  int id = -1;
  const int status = nc_open(path.c_str(), NC_NOWRITE, &id);
  int format = NC_FORMAT_NETCDF4;
  if (status == NC_NOERR) nc_inq_format(id, &format);
  // netCDF-C reads past the end of a classic file as zeros (and a header cut
  // short as one without variables), so the length is checked here; a file
  // netCDF-C refused is looked at too, for a message better than its guess.
  if (status != NC_NOERR || format == NC_FORMAT_CLASSIC || format == NC_FORMAT_64BIT_OFFSET || format == NC_FORMAT_CDF5) {
    if (const auto shortfall = classic_shortfall(path)) {
      if (status == NC_NOERR) nc_close(id);
      fail(shortfall->field, shortfall->expected);
    }
  }
  if (status != NC_NOERR) fail("", std::string("cannot open as NetCDF (") + nc_strerror(status) + "): " + expectation);
  id_ = id;
}

InputFile::~InputFile() {
  if (id_ >= 0) nc_close(id_);
}

void InputFile::fail(const std::string& field, const std::string& expected) const {
  throw InputError(input_message(path_, field, expected));
}

void InputFile::read_check(int status, const std::string& field) const {
  if (status != NC_NOERR) fail(field, std::string("cannot read (") + nc_strerror(status) + "): truncated or corrupt file");
}

// --- attributes ------------------------------------------------------------
bool InputFile::has_attribute(int varid, const std::string& name) const {
  return nc_inq_att(id_, varid, name.c_str(), nullptr, nullptr) == NC_NOERR;
}

std::string InputFile::attribute_field(int varid, const std::string& name) const {
  return varid == NC_GLOBAL ? "global attribute " + name : variable_name(varid) + ": attribute " + name;
}

std::optional<std::string> InputFile::optional_text(int varid, const std::string& name) const {
  nc_type type;
  std::size_t length = 0;
  if (nc_inq_att(id_, varid, name.c_str(), &type, &length) != NC_NOERR) return std::nullopt;
  std::string value;
  if (type == NC_STRING && length == 1) {
    char* text = nullptr;
    read_check(nc_get_att_string(id_, varid, name.c_str(), &text), attribute_field(varid, name));
    value = text ? text : "";
    nc_free_string(1, &text);
  } else if (type == NC_CHAR) {
    value.assign(length, '\0');
    if (length > 0) read_check(nc_get_att_text(id_, varid, name.c_str(), value.data()), attribute_field(varid, name));
    while (!value.empty() && value.back() == '\0') value.pop_back();
  } else {
    fail(attribute_field(varid, name), "expected a text attribute");
  }
  return value;
}

std::string InputFile::text(int varid, const std::string& name) const {
  auto value = optional_text(varid, name);
  if (!value) fail(attribute_field(varid, name), "missing: expected a text attribute");
  return *value;
}

void InputFile::expect_text(int varid, const std::string& name, const std::string& expected) const {
  const std::string got = text(varid, name);
  if (got != expected) fail(attribute_field(varid, name), "expected \"" + expected + "\", got \"" + got + "\"");
}

double InputFile::number(int varid, const std::string& name) const {
  nc_type type;
  std::size_t length = 0;
  if (nc_inq_att(id_, varid, name.c_str(), &type, &length) != NC_NOERR) {
    fail(attribute_field(varid, name), "missing: expected a number");
  }
  if (type == NC_CHAR || type == NC_STRING || length != 1) fail(attribute_field(varid, name), "expected one number");
  double value = 0.0;
  read_check(nc_get_att_double(id_, varid, name.c_str(), &value), attribute_field(varid, name));
  return value;
}

long long InputFile::integer(int varid, const std::string& name) const {
  const double v = number(varid, name);  // checks presence, type and length
  nc_type type;
  nc_inq_atttype(id_, varid, name.c_str(), &type);
  if (type == NC_FLOAT || type == NC_DOUBLE) {
    if (v != std::floor(v)) fail(attribute_field(varid, name), "expected an integer, got " + format_number(v, 12));
    return static_cast<long long>(v);
  }
  long long value = 0;  // integer types exactly (a double holds 53 bits)
  read_check(nc_get_att_longlong(id_, varid, name.c_str(), &value), attribute_field(varid, name));
  return value;
}

// --- dimensions --------------------------------------------------------------
std::size_t InputFile::dimension(const std::string& name) const {
  int dimid = -1;
  if (nc_inq_dimid(id_, name.c_str(), &dimid) != NC_NOERR) fail("dimension " + name, "missing");
  return dimension_length(dimid);
}

std::size_t InputFile::dimension_or_zero(const std::string& name) const {
  int dimid = -1;
  if (nc_inq_dimid(id_, name.c_str(), &dimid) != NC_NOERR) return 0;
  return dimension_length(dimid);
}

std::size_t InputFile::dimension_length(int dimid) const {
  std::size_t length = 0;
  const int status = nc_inq_dimlen(id_, dimid, &length);
  if (status != NC_NOERR) {
    char name[NC_MAX_NAME + 1] = {0};
    nc_inq_dimname(id_, dimid, name);
    read_check(status, "dimension " + std::string(name));
  }
  return length;
}

// --- variables -----------------------------------------------------------------
int InputFile::variable_count() const {
  int count = 0;
  read_check(nc_inq_nvars(id_, &count), "variables");
  return count;
}

bool InputFile::has_variable(const std::string& name) const {
  int varid = -1;
  return nc_inq_varid(id_, name.c_str(), &varid) == NC_NOERR;
}

int InputFile::variable(const std::string& name) const {
  int varid = -1;
  if (nc_inq_varid(id_, name.c_str(), &varid) != NC_NOERR) fail("variable " + name, "missing");
  return varid;
}

int InputFile::variable(const std::string& name, const std::vector<std::string>& dims, Stored stored) const {
  const int varid = variable(name);
  const nc_type stored_type = type(varid);
  switch (stored) {
    case Stored::kFloatingPoint:
      if (stored_type != NC_DOUBLE && stored_type != NC_FLOAT) fail(name, "expected a floating-point variable (double)");
      break;
    case Stored::kDouble:
      if (stored_type != NC_DOUBLE) fail(name, "expected a double variable");
      break;
    case Stored::kString:
      if (stored_type != NC_STRING && stored_type != NC_CHAR) {
        fail(name, "expected type string (or char with the string length as last dimension)");
      }
      break;
  }
  std::vector<std::string> got;
  for (int dimid : dimension_ids(varid)) {
    char dim_name[NC_MAX_NAME + 1] = {0};
    read_check(nc_inq_dimname(id_, dimid, dim_name), "variable " + name);
    got.push_back(dim_name);
  }
  // Classic files have no string type: their strings are char arrays with
  // the string length as one more, last dimension (of any name).
  const bool char_strings = stored == Stored::kString && stored_type == NC_CHAR;
  std::vector<std::string> outer = got;
  if (char_strings && !outer.empty()) outer.pop_back();
  if (outer != dims || (char_strings && got.empty())) {
    fail(name, "expected dimensions " + list(dims) + (char_strings ? " and the string length" : "") + ", got " + list(got));
  }
  return varid;
}

std::string InputFile::variable_name(int varid) const {
  char name[NC_MAX_NAME + 1] = {0};
  nc_inq_varname(id_, varid, name);
  return name;
}

nc_type InputFile::type(int varid) const {
  nc_type stored_type = NC_NAT;
  read_check(nc_inq_vartype(id_, varid, &stored_type), "variable " + variable_name(varid));
  return stored_type;
}

std::vector<int> InputFile::dimension_ids(int varid) const {
  int ndims = 0;
  read_check(nc_inq_varndims(id_, varid, &ndims), "variable " + variable_name(varid));
  std::vector<int> dims(static_cast<std::size_t>(ndims));
  if (ndims > 0) read_check(nc_inq_vardimid(id_, varid, dims.data()), "variable " + variable_name(varid));
  return dims;
}

std::vector<double> InputFile::values(int varid, const ElementName& where) const {
  static const ElementName index = [](std::size_t i) { return "[" + std::to_string(i) + "]"; };
  return read_doubles(varid, where ? &where : &index);
}

std::vector<double> InputFile::values_as_stored(int varid) const { return read_doubles(varid, nullptr); }

std::vector<double> InputFile::read_doubles(int varid, const ElementName* where) const {
  const std::string name = variable_name(varid);
  const nc_type stored_type = type(varid);
  if (stored_type == NC_CHAR || stored_type == NC_STRING) fail(name, "expected a numeric variable, got text");
  const std::vector<int> dimids = dimension_ids(varid);
  const std::size_t ndims = dimids.size();
  std::vector<std::size_t> shape(ndims);
  std::size_t count = 1;
  for (std::size_t d = 0; d < ndims; ++d) count *= shape[d] = dimension_length(dimids[d]);
  // No values (an empty dimension, possibly after a non-empty one): nothing
  // to read or check, and the per-row block sizing below would divide by 0.
  if (count == 0) return {};

  // What "never written" reads as: the netCDF default of the stored type
  // (NC_FILL_FLOAT widens exactly to NC_FILL_DOUBLE, 1.875 * 2^122, so one
  // value covers both), _FillValue, missing_value.
  std::vector<double> fills{NC_FILL_DOUBLE};
  if (where) {
    for (const char* attr : {"_FillValue", "missing_value"}) {
      if (has_attribute(varid, attr)) fills.push_back(number(varid, attr));
    }
  }
  // Read in blocks of whole chunks along the first dimension into a scratch
  // buffer that stays in cache: HDF5 reads whole chunks straight into it
  // when the chunk cache is smaller than a chunk, the checks run on cached
  // data, and `out` is written once (no zero-fill pass over it).
  nc_set_var_chunk_cache(id_, varid, 0, 0, 0.0f);
  std::vector<std::size_t> chunk(std::max<std::size_t>(ndims, 1), 0);
  int storage = NC_CONTIGUOUS;
  read_check(nc_inq_var_chunking(id_, varid, &storage, chunk.data()), "variable " + name);
  const std::size_t per_row = ndims == 0 || shape[0] == 0 ? std::max<std::size_t>(count, 1) : count / shape[0];
  std::size_t rows_per_block = ndims == 0 ? 1 : std::max<std::size_t>(shape[0], 1);
  if (ndims > 0 && storage == NC_CHUNKED && chunk[0] > 0) {
    const std::size_t target_rows = std::max<std::size_t>(1, (std::size_t{4} << 20) / (per_row * sizeof(double)));
    rows_per_block = std::max<std::size_t>(1, target_rows / chunk[0]) * chunk[0];
  }
  std::vector<double> out;
  out.reserve(count);
  std::vector<double> block(std::min(count, rows_per_block * per_row));
  std::vector<std::size_t> start(ndims, 0), extent(shape);
  for (std::size_t row = 0; out.size() < count; row += rows_per_block) {
    std::size_t n = count;
    if (ndims > 0) {
      start[0] = row;
      extent[0] = std::min(rows_per_block, shape[0] - row);
      n = extent[0] * per_row;
      read_check(nc_get_vara_double(id_, varid, start.data(), extent.data(), block.data()), "variable " + name);
    } else {
      read_check(nc_get_var_double(id_, varid, block.data()), "variable " + name);
    }
    if (where && block_is_suspect(block.data(), n, fills)) {
      for (std::size_t i = 0; i < n; ++i) {
        const double v = block[i];
        if (!std::isfinite(v)) {
          fail(name + (*where)(out.size() + i), std::isnan(v) ? std::string("NaN in the data: expected a finite value")
                                                              : "expected a finite value, got " + format_number(v));
        }
        for (double f : fills) {
          if (v == f) {
            fail(name + (*where)(out.size() + i), "fill value " + format_number(f, 12) + " in the data (never written)");
          }
        }
      }
    }
    out.insert(out.end(), block.begin(), block.begin() + static_cast<std::ptrdiff_t>(n));
  }
  return out;
}

std::vector<std::string> InputFile::strings(int varid) const {
  const std::string field = "variable " + variable_name(varid);
  const std::vector<int> dimids = dimension_ids(varid);
  std::size_t count = 1;
  for (int dimid : dimids) count *= dimension_length(dimid);
  std::vector<std::string> out;
  const nc_type stored_type = type(varid);
  if (stored_type == NC_STRING) {
    std::vector<char*> raw(count, nullptr);
    if (count > 0) read_check(nc_get_var_string(id_, varid, raw.data()), field);
    for (char* s : raw) out.emplace_back(s ? s : "");
    if (count > 0) nc_free_string(count, raw.data());
  } else if (stored_type == NC_CHAR && !dimids.empty()) {
    const std::size_t width = dimension_length(dimids.back());
    std::vector<char> raw(count);
    if (count > 0) read_check(nc_get_var_text(id_, varid, raw.data()), field);
    for (std::size_t s = 0; width > 0 && s < count / width; ++s) {
      std::string name(raw.data() + s * width, width);
      name = name.substr(0, name.find('\0'));
      while (!name.empty() && name.back() == ' ') name.pop_back();
      out.push_back(name);
    }
  } else {
    fail(variable_name(varid), "expected strings (type string, or a char array of names)");
  }
  return out;
}

}  // namespace hycoast::netcdf
