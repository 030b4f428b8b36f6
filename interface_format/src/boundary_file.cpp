// The boundary file: writer, reader and validator (schema: ../SCHEMA.md).
#include "hycoast/boundary_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "hycoast/app.hpp"
#include "hycoast/atomic_output.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/timeseries_writer.hpp"
#include "hycoast/netcdf_dataset.hpp"

namespace hycoast::boundary {

namespace {

// ---------------------------------------------------------------------------
// Schema constants (SCHEMA.md lists them; reader and writer share them).
constexpr const char* kConventions = "CF-1.10, ACDD-1.3";
constexpr const char* kFeatureType = "timeSeriesProfile";
constexpr const char* kLength = "m";
constexpr const char* kVelocity = "m s-1";
constexpr const char* kDimensionless = "1";
constexpr double kNetcdfDefaultFill = NC_FILL_DOUBLE;

std::string number_text(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

// A problem found by the shared validation: the field (variable or attribute,
// with indices) and what is wrong. `numerical` marks values a run computed
// (NaN, crossed interfaces), which the writer reports as a numerical failure.
struct Problem {
  std::string field;
  std::string message;
  bool numerical = false;
};
using Check = std::optional<Problem>;

Check problem(std::string field, std::string message, bool numerical = false) {
  return Problem{std::move(field), std::move(message), numerical};
}

bool is_hex_digest(const std::string& s) {
  if (s.size() != 64) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// Everything the stages rely on in a header; the same checks for writing and reading.
Check check_header(const Header& h) {
  if (h.stations.empty()) return problem("station", "expected at least one station");
  std::set<std::string> names;
  for (std::size_t s = 0; s < h.stations.size(); ++s) {
    const Station& st = h.stations[s];
    const std::string at = "[" + std::to_string(s) + "]";
    if (st.name.empty()) return problem("station_name" + at, "expected a non-empty name");
    if (!names.insert(st.name).second) return problem("station_name" + at, "duplicated name \"" + st.name + "\"");
    if (!std::isfinite(st.x)) return problem("x" + at, "expected a finite number");
    if (!std::isfinite(st.y)) return problem("y" + at, "expected a finite number");
    if (!std::isfinite(st.depth) || st.depth <= 0.0) {
      return problem("depth" + at, "expected a still-water depth > 0 m, got " + number_text(st.depth));
    }
  }
  const auto& sig = h.sigma_interfaces;
  if (sig.size() < 2) return problem("sigma_interface", "expected at least two interfaces (one layer)");
  if (std::fabs(sig.front() + 1.0) > 1e-12 || std::fabs(sig.back()) > 1e-12) {
    return problem("sigma_interface", "expected -1 at the bed and 0 at the surface, got " +
                                          number_text(sig.front()) + " .. " + number_text(sig.back()));
  }
  for (std::size_t k = 1; k < sig.size(); ++k) {
    if (!(sig[k] > sig[k - 1])) {
      return problem("sigma_interface[" + std::to_string(k) + "]",
                     "expected strictly increasing values from the bed up, got " + number_text(sig[k]) +
                         " after " + number_text(sig[k - 1]));
    }
  }
  if (h.bed_x.size() != h.bed_z.size()) return problem("bed_z", "expected as many points as bed_x");
  if (h.bed_x.size() < 2) return problem("bed_x", "expected a bed profile of at least two (x, z) points");
  for (std::size_t i = 0; i < h.bed_x.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (!std::isfinite(h.bed_x[i])) return problem("bed_x" + at, "expected a finite number");
    if (!std::isfinite(h.bed_z[i])) return problem("bed_z" + at, "expected a finite number");
    if (i > 0 && !(h.bed_x[i] > h.bed_x[i - 1])) {
      return problem("bed_x" + at, "expected strictly increasing x, got " + number_text(h.bed_x[i]) +
                                       " after " + number_text(h.bed_x[i - 1]));
    }
  }
  const Provenance& p = h.provenance;
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(p.gravity)) return problem("hycoast_gravity", "expected > 0 m s-2, got " + number_text(p.gravity));
  if (!positive(p.density)) return problem("hycoast_density", "expected > 0 kg m-3, got " + number_text(p.density));
  if (!std::isfinite(p.hybridization_x)) return problem("hycoast_hybridization_x", "expected a finite x in m");
  if (!non_negative(p.flat_extension_length)) {
    return problem("hycoast_flat_extension_length", "expected >= 0 m, got " + number_text(p.flat_extension_length));
  }
  if (!non_negative(p.sponge_length)) {
    return problem("hycoast_sponge_length", "expected >= 0 m, got " + number_text(p.sponge_length));
  }
  if (!positive(p.output_interval)) {
    return problem("hycoast_output_interval", "expected > 0 s, got " + number_text(p.output_interval));
  }
  if (!p.case_sha256.empty()) {
    if (!is_hex_digest(p.case_sha256)) {
      return problem("hycoast_case_file_sha256", "expected 64 lowercase hexadecimal digits");
    }
    if (sha256_hex(p.case_text) != p.case_sha256) {
      return problem("hycoast_case_file_sha256",
                     "does not match the SHA-256 of hycoast_case_file (the case text was altered)");
    }
  }
  return std::nullopt;
}

// One time record of all stations, given as pointers into [s][k] / [s][k']
// slabs (v may be null). The checks every record must pass.
Check check_record(const Header& h, std::size_t record, double time, const double* eta, const double* u,
                   const double* v, const double* w, const double* z) {
  const std::size_t K = h.layer_count();
  // Names one value, built only for a failure: "u[record 7 (t = 0.35 s), station 1, layer 2]".
  auto field = [&](const char* name, std::size_t s, const char* inner = nullptr, std::size_t index = 0) {
    std::string f = std::string(name) + "[record " + std::to_string(record) + " (t = " + number_text(time) +
                    " s), station " + std::to_string(s);
    if (inner) f += std::string(", ") + inner + " " + std::to_string(index);
    return f + "]";
  };
  auto not_finite = [](double value) { return "expected a finite value, got " + number_text(value); };
  if (!std::isfinite(time)) return problem("time[" + std::to_string(record) + "]", "expected a finite time", true);
  for (std::size_t s = 0; s < h.station_count(); ++s) {
    const double depth = h.stations[s].depth;
    const double e = eta[s];
    if (!std::isfinite(e)) return problem(field("eta", s), not_finite(e), true);
    if (!(depth + e > 0.0)) {
      return problem(field("eta", s), "the surface " + number_text(e) + " m lies at or below the bed (depth " +
                                          number_text(depth) + " m): expected a wet station",
                     true);
    }
    for (std::size_t k = 0; k < K; ++k) {
      const std::size_t i = s * K + k;
      if (!std::isfinite(u[i])) return problem(field("u", s, "layer", k), not_finite(u[i]), true);
      if (v && !std::isfinite(v[i])) return problem(field("v", s, "layer", k), not_finite(v[i]), true);
    }
    // Interfaces: finite, strictly increasing, then where the sigma mapping puts them.
    const double* zs = z + s * (K + 1);
    for (std::size_t kk = 0; kk <= K; ++kk) {
      const double wk = w[s * (K + 1) + kk];
      if (!std::isfinite(wk)) return problem(field("w", s, "interface", kk), not_finite(wk), true);
      if (!std::isfinite(zs[kk])) return problem(field("z_interface", s, "interface", kk), not_finite(zs[kk]), true);
      if (kk > 0 && !(zs[kk] > zs[kk - 1])) {
        return problem(field("z_interface", s, "interface", kk),
                       "interfaces out of order: expected z increasing from the bed up, got " + number_text(zs[kk]) +
                           " m above " + number_text(zs[kk - 1]) + " m",
                       true);
      }
    }
    const double tolerance = 1e-6 * (depth + std::fabs(e)) + 1e-9;
    for (std::size_t kk = 0; kk <= K; ++kk) {
      const double expected = sigma_to_z(h.sigma_interfaces[kk], e, depth);
      if (std::fabs(zs[kk] - expected) > tolerance) {
        return problem(field("z_interface", s, "interface", kk),
                       "expected eta + sigma_interface * (depth + eta) = " + number_text(expected) + " m, got " +
                           number_text(zs[kk]) + " m",
                       true);
      }
    }
  }
  return std::nullopt;
}

Check check_time_order(std::size_t record, double previous, double time) {
  if (time == previous) {
    return problem("time[" + std::to_string(record) + "]",
                   "duplicated time " + number_text(time) + " s (records " + std::to_string(record - 1) + " and " +
                       std::to_string(record) + "): expected strictly increasing times");
  }
  if (!(time > previous)) {
    return problem("time[" + std::to_string(record) + "]",
                   "non-increasing time: " + number_text(time) + " s after " + number_text(previous) +
                       " s; expected strictly increasing times");
  }
  return std::nullopt;
}

// Writer side: programming errors are invalid_argument, bad numbers NumericalError.
void raise_for_writer(const std::string& path, const Check& c) {
  if (!c) return;
  const std::string message = path + ": " + c->field + ": " + c->message;
  if (c->numerical) throw NumericalError(message);
  throw std::invalid_argument(message);
}

std::vector<double> sigma_centres(const std::vector<double>& interfaces) {
  std::vector<double> centres(interfaces.size() - 1);
  for (std::size_t k = 0; k + 1 < interfaces.size(); ++k) centres[k] = 0.5 * (interfaces[k] + interfaces[k + 1]);
  return centres;
}

// ISO 8601 duration of `seconds` ("PT599.95S"), for the ACDD time coverage.
std::string iso_duration(double seconds) { return "PT" + number_text(seconds) + "S"; }

}  // namespace

// ===========================================================================
// Writer
struct BoundaryWriter::Impl {
  Header header;
  AtomicOutput output;
  netcdf::OutputFile file;
  std::size_t stations = 0, layers = 0, chunk_records = 0;
  bool defined = false, closed = false;
  int time_dim = -1;
  int var_time = -1, var_eta = -1, var_u = -1, var_v = -1, var_w = -1, var_z = -1;
  std::vector<double> buf_time, buf_eta, buf_u, buf_v, buf_w, buf_z;  // records not yet written
  std::size_t flushed = 0;                                            // records in the file
  double first_time = 0.0, last_time = 0.0;

  Impl(const std::string& path, const Header& h) : header(h), output(path) {
    stations = header.station_count();
    layers = header.layer_count();
    Provenance& p = header.provenance;
    if (p.case_sha256.empty()) p.case_sha256 = sha256_hex(p.case_text);
    if (p.date_created.empty()) p.date_created = utc_now_iso8601();
    if (p.title.empty()) p.title = "hycoast boundary file";
    if (p.summary.empty()) {
      p.summary = std::string("Layer velocities, vertical velocities and surface elevation at the ") +
                  "hybridization point, written by the hycoast wave propagator for the SPH stage.";
    }
    if (p.source.empty()) p.source = version_string("hycoast_format");
    if (p.history.empty()) p.history = p.date_created + " written by " + p.source;
    raise_for_writer(path, check_header(header));
    const std::size_t interface_bytes = stations * (layers + 1) * sizeof(double);
    chunk_records = netcdf::records_per_chunk(interface_bytes);
    file.create(output.temp_path());
  }

  // Defines the schema once the chunk length is known (the first full buffer,
  // or close() for a file shorter than one chunk), and writes the header.
  void define(std::size_t records_in_chunk) {
    const Provenance& p = header.provenance;
    const int G = NC_GLOBAL;
    file.put_text(G, "Conventions", kConventions);
    file.put_text(G, "featureType", kFeatureType);
    file.put_text(G, "title", p.title);
    file.put_text(G, "summary", p.summary);
    file.put_text(G, "keywords", "coastal engineering, wave propagation, boundary conditions, hybrid model, SPH");
    file.put_text(G, "history", p.history);
    file.put_text(G, "source", p.source);
    file.put_text(G, "date_created", p.date_created);
    file.put_text(G, "processing_level", "model output");
    file.put_text(G, "standard_name_vocabulary", "CF Standard Name Table");
    file.put_int(G, "hycoast_format_version", kFormatVersion);
    file.put_text(G, "hycoast_case_file", p.case_text);
    file.put_text(G, "hycoast_case_file_sha256", p.case_sha256);
    file.put_double(G, "hycoast_gravity", p.gravity);
    file.put_double(G, "hycoast_density", p.density);
    file.put_double(G, "hycoast_hybridization_x", p.hybridization_x);
    file.put_double(G, "hycoast_flat_extension_length", p.flat_extension_length);
    file.put_double(G, "hycoast_sponge_length", p.sponge_length);
    file.put_double(G, "hycoast_output_interval", p.output_interval);
    file.put_int(G, "hycoast_incident_only", p.incident_only ? 1 : 0);

    time_dim = file.def_dim("time", 0);
    const int station_dim = file.def_dim("station", stations);
    const int layer_dim = file.def_dim("layer", layers);
    const int interface_dim = file.def_dim("interface", layers + 1);
    const int nv_dim = file.def_dim("nv", 2);
    const int bed_dim = file.def_dim("bed_point", header.bed_x.size());

    var_time = file.def_time(time_dim, kTimeUnits);
    const int var_name = file.def_station_name(station_dim);
    const int var_x = file.def_double("x", {station_dim}, kLength, "x of the station (along the flume)");
    const int var_y = file.def_double("y", {station_dim}, kLength, "y of the station (across the flume)");
    const int var_depth = file.def_double("depth", {station_dim}, kLength, "still-water depth at the station",
                                          "sea_floor_depth_below_mean_sea_level");
    file.put_text(var_depth, "positive", "down");

    const int var_sigma = file.def_double("sigma", {layer_dim}, kDimensionless, "sigma at the layer centres",
                                          "ocean_sigma_coordinate");
    file.put_text(var_sigma, "positive", "up");
    file.put_text(var_sigma, "axis", "Z");
    file.put_text(var_sigma, "formula_terms", "sigma: sigma eta: eta depth: depth");
    file.put_text(var_sigma, "computed_standard_name", "height_above_mean_sea_level");
    file.put_text(var_sigma, "bounds", "sigma_bounds");
    const int var_bounds = file.def_double("sigma_bounds", {layer_dim, nv_dim}, kDimensionless,
                                           "sigma at the lower and upper interface of each layer");
    const int var_sigma_if = file.def_double("sigma_interface", {interface_dim}, kDimensionless,
                                             "sigma at the layer interfaces (0 = bed)", "ocean_sigma_coordinate");
    file.put_text(var_sigma_if, "positive", "up");
    file.put_text(var_sigma_if, "formula_terms", "sigma: sigma_interface eta: eta depth: depth");
    file.put_text(var_sigma_if, "computed_standard_name", "height_above_mean_sea_level");

    const int var_bed_x = file.def_double("bed_x", {bed_dim}, kLength, "x of the bed profile of the original domain");
    const int var_bed_z = file.def_double("bed_z", {bed_dim}, kLength,
                                          "bed elevation above still water level of the original domain");
    file.put_text(var_bed_z, "positive", "up");

    auto data_var = [&](const char* name, std::vector<int> dims, const char* units, const char* long_name,
                        const char* standard_name, const char* coordinates) {
      const int id = file.def_double(name, dims, units, long_name, standard_name);
      file.put_text(id, "coordinates", coordinates);
      file.put_double(id, "_FillValue", kNetcdfDefaultFill);
      file.def_record_chunks(id, records_in_chunk);
      file.bypass_chunk_cache(id);  // flush() writes whole chunks
      return id;
    };
    file.def_record_chunks(var_time, records_in_chunk);
    var_eta = data_var("eta", {time_dim, station_dim}, kLength, "surface elevation above still water level",
                       "sea_surface_height_above_mean_sea_level", "time x y station_name");
    var_u = data_var("u", {time_dim, station_dim, layer_dim}, kVelocity, "layer-averaged x-velocity",
                     "sea_water_x_velocity", "time x y station_name sigma");
    file.put_text(var_u, "cell_methods", "layer: mean");
    if (header.has_v) {
      var_v = data_var("v", {time_dim, station_dim, layer_dim}, kVelocity, "layer-averaged y-velocity",
                       "sea_water_y_velocity", "time x y station_name sigma");
      file.put_text(var_v, "cell_methods", "layer: mean");
    }
    var_w = data_var("w", {time_dim, station_dim, interface_dim}, kVelocity, "vertical velocity at the layer interfaces",
                     "upward_sea_water_velocity", "time x y station_name sigma_interface");
    var_z = data_var("z_interface", {time_dim, station_dim, interface_dim}, kLength,
                     "elevation of the layer interfaces above still water level", "height_above_mean_sea_level",
                     "time x y station_name sigma_interface");
    file.end_define();

    std::vector<std::string> names;
    std::vector<double> x, y, depth;
    for (const auto& st : header.stations) {
      names.push_back(st.name);
      x.push_back(st.x);
      y.push_back(st.y);
      depth.push_back(st.depth);
    }
    file.put_strings(var_name, names);
    file.put_all(var_x, x);
    file.put_all(var_y, y);
    file.put_all(var_depth, depth);
    file.put_all(var_sigma, sigma_centres(header.sigma_interfaces));
    std::vector<double> bounds;
    for (std::size_t k = 0; k < layers; ++k) {
      bounds.push_back(header.sigma_interfaces[k]);
      bounds.push_back(header.sigma_interfaces[k + 1]);
    }
    file.put_all(var_bounds, bounds);
    file.put_all(var_sigma_if, header.sigma_interfaces);
    file.put_all(var_bed_x, header.bed_x);
    file.put_all(var_bed_z, header.bed_z);
    defined = true;
  }

  std::size_t buffered() const { return buf_time.size(); }

  void flush() {
    const std::size_t n = buffered();
    if (n == 0) return;
    if (!defined) define(n);
    const std::size_t t0 = flushed;
    file.put_block(var_time, {t0}, {n}, buf_time.data());
    file.put_block(var_eta, {t0, 0}, {n, stations}, buf_eta.data());
    file.put_block(var_u, {t0, 0, 0}, {n, stations, layers}, buf_u.data());
    if (header.has_v) file.put_block(var_v, {t0, 0, 0}, {n, stations, layers}, buf_v.data());
    file.put_block(var_w, {t0, 0, 0}, {n, stations, layers + 1}, buf_w.data());
    file.put_block(var_z, {t0, 0, 0}, {n, stations, layers + 1}, buf_z.data());
    flushed += n;
    for (auto* b : {&buf_time, &buf_eta, &buf_u, &buf_v, &buf_w, &buf_z}) b->clear();
  }

  std::size_t records() const { return flushed + buffered(); }

  void append(const Record& r) {
    if (closed) throw std::logic_error(output.final_path() + ": append() after close()");
    const std::string& path = output.final_path();
    auto expect_size = [&](const std::vector<double>& values, std::size_t n, const char* name) {
      if (values.size() != n) {
        throw std::invalid_argument(path + ": record " + std::to_string(records()) + ": " + name + ": expected " +
                                    std::to_string(n) + " values, got " + std::to_string(values.size()));
      }
    };
    expect_size(r.eta, stations, "eta");
    expect_size(r.u, stations * layers, "u");
    expect_size(r.v, header.has_v ? stations * layers : 0, "v");
    expect_size(r.w, stations * (layers + 1), "w");
    expect_size(r.z_interface, stations * (layers + 1), "z_interface");
    const std::size_t index = records();
    raise_for_writer(path, check_record(header, index, r.time, r.eta.data(), r.u.data(),
                                        header.has_v ? r.v.data() : nullptr, r.w.data(), r.z_interface.data()));
    if (index > 0) {
      raise_for_writer(path, check_time_order(index, last_time, r.time));
    } else {
      first_time = r.time;
    }
    last_time = r.time;
    buf_time.push_back(r.time);
    buf_eta.insert(buf_eta.end(), r.eta.begin(), r.eta.end());
    buf_u.insert(buf_u.end(), r.u.begin(), r.u.end());
    buf_v.insert(buf_v.end(), r.v.begin(), r.v.end());
    buf_w.insert(buf_w.end(), r.w.begin(), r.w.end());
    buf_z.insert(buf_z.end(), r.z_interface.begin(), r.z_interface.end());
    if (buffered() == chunk_records) flush();
  }

  void close() {
    if (closed) return;
    if (records() < 2) {
      throw std::invalid_argument(output.final_path() + ": time: expected at least two records, got " +
                                  std::to_string(records()));
    }
    flush();
    file.put_text(NC_GLOBAL, "time_coverage_duration", iso_duration(last_time - first_time));
    file.put_text(NC_GLOBAL, "time_coverage_resolution", iso_duration(header.provenance.output_interval));
    file.close();
    output.commit();
    closed = true;
  }
};

BoundaryWriter::BoundaryWriter(const std::string& path, const Header& header)
    : impl_(std::make_unique<Impl>(path, header)) {}
BoundaryWriter::~BoundaryWriter() = default;
void BoundaryWriter::append(const Record& record) { impl_->append(record); }
void BoundaryWriter::close() { impl_->close(); }
std::size_t BoundaryWriter::records_written() const { return impl_->records(); }

void write_file(const std::string& path, const BoundaryData& data) {
  const Header& h = data.header;
  const std::size_t S = h.station_count(), K = h.layer_count(), T = data.time_count();
  auto expect_size = [&](const std::vector<double>& values, std::size_t n, const char* name) {
    if (values.size() != n) {
      throw std::invalid_argument(path + ": " + name + ": expected " + std::to_string(n) + " values, got " +
                                  std::to_string(values.size()));
    }
  };
  expect_size(data.eta, T * S, "eta");
  expect_size(data.u, T * S * K, "u");
  expect_size(data.v, h.has_v ? T * S * K : 0, "v");
  expect_size(data.w, T * S * (K + 1), "w");
  expect_size(data.z_interface, T * S * (K + 1), "z_interface");
  BoundaryWriter writer(path, h);
  Record r;
  auto slice = [](const std::vector<double>& all, std::size_t t, std::size_t n, std::vector<double>& out) {
    out.assign(all.begin() + static_cast<std::ptrdiff_t>(t * n), all.begin() + static_cast<std::ptrdiff_t>((t + 1) * n));
  };
  for (std::size_t t = 0; t < T; ++t) {
    r.time = data.time[t];
    slice(data.eta, t, S, r.eta);
    slice(data.u, t, S * K, r.u);
    if (h.has_v) slice(data.v, t, S * K, r.v);
    slice(data.w, t, S * (K + 1), r.w);
    slice(data.z_interface, t, S * (K + 1), r.z_interface);
    writer.append(r);
  }
  writer.close();
}

// ===========================================================================
// Reader
namespace {

// `path`, once whole-file problems are ruled out in the boundary file's own
// words (netCDF-C would say only "Unknown file format" or "HDF error").
const std::string& openable(const std::string& path) {
  auto fail = [&path](const std::string& expected) { throw InputError(input_message(path, "", expected)); };
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(std::string("cannot open the boundary file: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  if (in.tellg() == 0) fail("empty file (0 bytes): expected a NetCDF-4 boundary file (truncated?)");
  if (!netcdf::has_netcdf_signature(path)) {
    fail("not a NetCDF file (no NetCDF or HDF5 signature): expected a NetCDF-4 boundary file");
  }
  return path;
}

void raise(const netcdf::InputFile& file, const Check& c) {
  if (c) file.fail(c->field, c->message);
}

// The variable `name` over exactly `dims`, with `units` (unless empty; other
// spellings in `also_accepted`; absent units allowed if `units_optional`).
int variable(const netcdf::InputFile& file, const std::string& name, const std::vector<std::string>& dims,
             const std::string& units, netcdf::Stored stored = netcdf::Stored::kFloatingPoint,
             const std::vector<std::string>& also_accepted = {}, bool units_optional = false) {
  const int varid = file.variable(name, dims, stored);
  const bool has_units = file.has_attribute(varid, "units");
  if (!units.empty() && !(units_optional && !has_units)) {
    if (!has_units) file.fail(name + ": attribute units", "missing: expected \"" + units + "\"");
    const std::string u = file.text(varid, "units");
    if (u != units && std::find(also_accepted.begin(), also_accepted.end(), u) == also_accepted.end()) {
      file.fail(name + ": attribute units", "expected \"" + units + "\", got \"" + u + "\"");
    }
  }
  return varid;
}

}  // namespace

BoundaryData read_file(const std::string& path) {
  const netcdf::InputFile r(openable(path), "the file is truncated or corrupt");
  const int G = NC_GLOBAL;

  // Version first: a later version may differ in everything else.
  const long long version = r.integer(G, "hycoast_format_version");
  if (version < kOldestReadableVersion || version > kFormatVersion) {
    r.fail("global attribute hycoast_format_version",
           "unsupported version " + std::to_string(version) + ": this build reads versions " +
               std::to_string(kOldestReadableVersion) + " to " + std::to_string(kFormatVersion));
  }
  const std::string conventions = r.text(G, "Conventions");
  if (conventions.find("CF-1.10") == std::string::npos) {
    r.fail("global attribute Conventions", "expected \"" + std::string(kConventions) + "\", got \"" + conventions + "\"");
  }
  r.expect_text(G, "featureType", kFeatureType);

  BoundaryData data;
  Header& h = data.header;
  Provenance& p = h.provenance;
  p.title = r.text(G, "title");
  p.summary = r.text(G, "summary");
  p.history = r.text(G, "history");
  p.source = r.text(G, "source");
  p.date_created = r.text(G, "date_created");
  p.case_text = r.text(G, "hycoast_case_file");
  p.case_sha256 = r.text(G, "hycoast_case_file_sha256");
  if (p.case_sha256.empty()) r.fail("global attribute hycoast_case_file_sha256", "expected 64 hexadecimal digits, got \"\"");
  p.gravity = r.number(G, "hycoast_gravity");
  p.density = r.number(G, "hycoast_density");
  p.hybridization_x = r.number(G, "hycoast_hybridization_x");
  p.flat_extension_length = r.number(G, "hycoast_flat_extension_length");
  p.sponge_length = r.number(G, "hycoast_sponge_length");
  p.output_interval = r.number(G, "hycoast_output_interval");
  const long long incident = r.integer(G, "hycoast_incident_only");
  if (incident != 0 && incident != 1) {
    r.fail("global attribute hycoast_incident_only", "expected 0 or 1, got " + std::to_string(incident));
  }
  p.incident_only = incident == 1;

  const std::size_t T = r.dimension("time");
  const std::size_t S = r.dimension("station");
  const std::size_t K = r.dimension("layer");
  const std::size_t KI = r.dimension("interface");
  const std::size_t NV = r.dimension("nv");
  r.dimension("bed_point");  // every dimension of the schema, before its variables
  if (K < 1) r.fail("dimension layer", "expected at least 1 layer, got 0");
  if (KI != K + 1) {
    r.fail("dimension interface", "expected layer + 1 = " + std::to_string(K + 1) + ", got " + std::to_string(KI));
  }
  if (NV != 2) r.fail("dimension nv", "expected 2, got " + std::to_string(NV));
  if (S < 1) r.fail("dimension station", "expected at least 1 station, got 0");
  if (T < 2) r.fail("dimension time", "expected at least 2 records, got " + std::to_string(T));

  // The same epoch as other tools spell it (xarray's to_netcdf writes the first).
  const int var_time = variable(r, "time", {"time"}, kTimeUnits, netcdf::Stored::kFloatingPoint,
                                  {"seconds since 2000-01-01", "seconds since 2000-01-01T00:00:00",
                                   "seconds since 2000-01-01 00:00:00Z", "seconds since 2000-01-01T00:00:00Z"});
  const int var_name = variable(r, "station_name", {"station"}, "", netcdf::Stored::kString);
  const int var_x = variable(r, "x", {"station"}, kLength);
  const int var_y = variable(r, "y", {"station"}, kLength);
  const int var_depth = variable(r, "depth", {"station"}, kLength);
  const int var_sigma = variable(r, "sigma", {"layer"}, kDimensionless);
  // CF lets bounds inherit the units of their coordinate (xarray drops them).
  const int var_bounds = variable(r, "sigma_bounds", {"layer", "nv"}, kDimensionless, netcdf::Stored::kFloatingPoint, {}, true);
  const int var_sigma_if = variable(r, "sigma_interface", {"interface"}, kDimensionless);
  const int var_bed_x = variable(r, "bed_x", {"bed_point"}, kLength);
  const int var_bed_z = variable(r, "bed_z", {"bed_point"}, kLength);
  const int var_eta = variable(r, "eta", {"time", "station"}, kLength);
  const int var_u = variable(r, "u", {"time", "station", "layer"}, kVelocity);
  h.has_v = r.has_variable("v");
  const int var_v = h.has_v ? variable(r, "v", {"time", "station", "layer"}, kVelocity) : -1;
  const int var_w = variable(r, "w", {"time", "station", "interface"}, kVelocity);
  const int var_z = variable(r, "z_interface", {"time", "station", "interface"}, kLength);
  r.expect_text(var_sigma, "standard_name", "ocean_sigma_coordinate");
  r.expect_text(var_sigma_if, "standard_name", "ocean_sigma_coordinate");
  r.expect_text(var_name, "cf_role", "timeseries_id");

  // Header.
  const auto names = r.strings(var_name);
  const auto x = r.values(var_x), y = r.values(var_y), depth = r.values(var_depth);
  for (std::size_t s = 0; s < S; ++s) h.stations.push_back(Station{names[s], x[s], y[s], depth[s]});
  h.sigma_interfaces = r.values(var_sigma_if);
  h.bed_x = r.values(var_bed_x);
  h.bed_z = r.values(var_bed_z);
  raise(r, check_header(h));
  const auto sigma = r.values(var_sigma);
  const auto bounds = r.values(var_bounds);
  for (std::size_t k = 0; k < K; ++k) {
    const double lo = h.sigma_interfaces[k], hi = h.sigma_interfaces[k + 1];
    if (std::fabs(sigma[k] - 0.5 * (lo + hi)) > 1e-12) {
      r.fail("sigma[" + std::to_string(k) + "]", "expected the mid-point of sigma_interface " +
                                                     std::to_string(k) + " and " + std::to_string(k + 1) + " = " +
                                                     number_text(0.5 * (lo + hi)) + ", got " + number_text(sigma[k]));
    }
    if (bounds[2 * k] != lo || bounds[2 * k + 1] != hi) {
      r.fail("sigma_bounds[" + std::to_string(k) + "]", "expected sigma_interface " + std::to_string(k) + " and " +
                                                            std::to_string(k + 1));
    }
  }

  // Records.
  data.time = r.values(var_time);
  // Names element i of a [time][station][inner] array: "[record 12 (t = 0.6 s), station 0, layer 3]".
  auto at_time = [&data, S](std::size_t inner_count, const char* inner_name) {
    return [&data, S, inner_count, inner_name](std::size_t i) {
      const std::size_t t = i / (S * inner_count), rest = i % (S * inner_count);
      std::string where = "[record " + std::to_string(t) + " (t = " + number_text(data.time[t]) + " s), station " +
                          std::to_string(rest / inner_count);
      if (*inner_name) where += std::string(", ") + inner_name + " " + std::to_string(rest % inner_count);
      return where + "]";
    };
  };
  data.eta = r.values(var_eta, at_time(1, ""));
  data.u = r.values(var_u, at_time(K, "layer"));
  if (h.has_v) data.v = r.values(var_v, at_time(K, "layer"));
  data.w = r.values(var_w, at_time(K + 1, "interface"));
  data.z_interface = r.values(var_z, at_time(K + 1, "interface"));
  for (std::size_t t = 0; t < T; ++t) {
    if (t > 0) raise(r, check_time_order(t, data.time[t - 1], data.time[t]));
    raise(r, check_record(h, t, data.time[t], &data.eta[t * S], &data.u[t * S * K], h.has_v ? &data.v[t * S * K] : nullptr,
                         &data.w[t * S * (K + 1)], &data.z_interface[t * S * (K + 1)]));
  }
  return data;
}

// ===========================================================================
// Helpers of the SPH stage.
TimeInterval locate_time(const std::vector<double>& time, double t) {
  if (time.size() < 2) throw std::out_of_range("locate_time: fewer than two records");
  if (!(t >= time.front() && t <= time.back())) {
    throw std::out_of_range("t = " + number_text(t) + " s outside the record [" + number_text(time.front()) + ", " +
                            number_text(time.back()) + "] s");
  }
  // First time > t, then step back into [time[i], time[i+1]].
  auto it = std::upper_bound(time.begin(), time.end(), t);
  std::size_t i = static_cast<std::size_t>(it - time.begin());
  i = std::min(i, time.size() - 1) - 1;
  return TimeInterval{i, (t - time[i]) / (time[i + 1] - time[i])};
}

void sample(const BoundaryData& data, std::size_t station, double t, StationSample& out) {
  const std::size_t S = data.header.station_count(), K = data.header.layer_count();
  if (station >= S) throw std::out_of_range("sample: station " + std::to_string(station) + " of " + std::to_string(S));
  const TimeInterval at = locate_time(data.time, t);
  const std::size_t n = at.index;
  const double a = 1.0 - at.weight, b = at.weight;
  out.eta = a * data.eta_at(n, station) + b * data.eta_at(n + 1, station);
  out.u.resize(K);
  out.w.resize(K + 1);
  out.z_interface.resize(K + 1);
  for (std::size_t k = 0; k < K; ++k) out.u[k] = a * data.u_at(n, station, k) + b * data.u_at(n + 1, station, k);
  for (std::size_t kk = 0; kk <= K; ++kk) {
    out.w[kk] = a * data.w_at(n, station, kk) + b * data.w_at(n + 1, station, kk);
    out.z_interface[kk] = a * data.z_interface_at(n, station, kk) + b * data.z_interface_at(n + 1, station, kk);
  }
}

StationSample sample(const BoundaryData& data, std::size_t station, double t) {
  StationSample out;
  sample(data, station, t, out);
  return out;
}

std::size_t layer_of_sigma(const std::vector<double>& sigma_interfaces, double sigma) {
  if (sigma_interfaces.size() < 2) throw std::invalid_argument("layer_of_sigma: fewer than two interfaces");
  const std::size_t K = sigma_interfaces.size() - 1;
  // Interfaces 1..K-1 separate the layers; a point on an interface belongs to the layer above.
  const auto it = std::upper_bound(sigma_interfaces.begin() + 1, sigma_interfaces.end() - 1, sigma);
  return std::min(static_cast<std::size_t>(it - (sigma_interfaces.begin() + 1)), K - 1);
}

double CumulativeIntegral::at(double t) const {
  const TimeInterval i = locate_time(time_, t);
  return cumulative_[i.index] +
         partial_trapezoid(time_[i.index], values_[i.index], time_[i.index + 1], values_[i.index + 1], t);
}

double CumulativeIntegral::value_at(double t) const {
  const TimeInterval i = locate_time(time_, t);
  return (1.0 - i.weight) * values_[i.index] + i.weight * values_[i.index + 1];
}

double CumulativeIntegral::rate_at(double t) const {
  const TimeInterval i = locate_time(time_, t);
  return (values_[i.index + 1] - values_[i.index]) / (time_[i.index + 1] - time_[i.index]);
}

}  // namespace hycoast::boundary
