// The frozen boundary file between the two stages (schema: ../../SCHEMA.md).
//
// Vertical convention everywhere in hycoast: z is positive upward, z = 0 is the
// still water level, the bed at a station lies at z = -depth. Layers are
// numbered from the bed (k = 0) to the surface (k = K-1); interfaces from the
// bed (0) to the surface (K). sigma runs from -1 at the bed to 0 at the
// surface, and z = eta + sigma * (depth + eta) (CF ocean_sigma_coordinate).
//
// Arrays are time-major and contiguous: eta[t][s], u[t][s][k], w[t][s][k'],
// z_interface[t][s][k'] with k' = 0..K.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace hycoast::boundary {

// Files of this version are written; versions in [kOldestReadableVersion,
// kFormatVersion] are read, others rejected with a clear message.
inline constexpr int kFormatVersion = 1;
inline constexpr int kOldestReadableVersion = 1;

// Units of the time coordinate of every hycoast NetCDF file (boundary files
// and gauges). CF needs a reference date; simulated time is relative, so t = 0
// (the start of the simulation) is dated at this nominal epoch. Values are
// seconds since the start; xarray decodes them to datetime64 from 2000-01-01.
inline constexpr const char* kTimeUnits = "seconds since 2000-01-01 00:00:00";

struct Station {
  std::string name;
  double x = 0.0;      // m, along the flume
  double y = 0.0;      // m
  double depth = 0.0;  // m, still-water depth (> 0)
};

// Everything needed to reproduce the file and to know what it holds.
struct Provenance {
  std::string title;
  std::string summary;
  std::string history;      // command line and time of the run that wrote it
  std::string source;       // program, version, git revision
  std::string case_text;    // full text of the propagator case file
  std::string case_sha256;  // its SHA-256 (hex); computed by the writer if empty
  double gravity = 9.81;    // m s-2
  double density = 1000.0;  // kg m-3
  double hybridization_x = 0.0;        // m
  double flat_extension_length = 0.0;  // m of flat bed added behind the point
  double sponge_length = 0.0;          // m of sponge at the end of the extension
  double output_interval = 0.0;        // s
  bool incident_only = true;           // true: the domain behind was replaced
  std::string date_created;            // ISO 8601 UTC; filled by the writer if empty
};

// Header of a file: everything except the per-time records.
struct Header {
  std::vector<Station> stations;
  std::vector<double> sigma_interfaces;  // size K+1, strictly increasing, -1 .. 0
  bool has_v = false;                    // 2DH run: also the y-velocity v
  std::vector<double> bed_x, bed_z;      // original bed profile (z of the bed, m)
  Provenance provenance;

  std::size_t station_count() const { return stations.size(); }
  std::size_t layer_count() const { return sigma_interfaces.empty() ? 0 : sigma_interfaces.size() - 1; }
};

// One time record for all stations.
struct Record {
  double time = 0.0;
  std::vector<double> eta;          // [s]
  std::vector<double> u;            // [s][k]
  std::vector<double> v;            // [s][k] (empty unless has_v)
  std::vector<double> w;            // [s][k'] vertical velocity at interfaces
  std::vector<double> z_interface;  // [s][k'] elevation of interfaces
};

// A whole file in memory.
struct BoundaryData {
  Header header;
  std::vector<double> time;         // [t]
  std::vector<double> eta;          // [t][s]
  std::vector<double> u;            // [t][s][k]
  std::vector<double> v;            // [t][s][k] or empty
  std::vector<double> w;            // [t][s][k']
  std::vector<double> z_interface;  // [t][s][k']

  std::size_t time_count() const { return time.size(); }

  // Element access in the time-major layout above (k' = interface index).
  double eta_at(std::size_t t, std::size_t s) const { return eta[t * header.station_count() + s]; }
  double u_at(std::size_t t, std::size_t s, std::size_t k) const { return u[layer_index(t, s, k)]; }
  double v_at(std::size_t t, std::size_t s, std::size_t k) const { return v[layer_index(t, s, k)]; }
  double w_at(std::size_t t, std::size_t s, std::size_t kk) const { return w[interface_index(t, s, kk)]; }
  double z_interface_at(std::size_t t, std::size_t s, std::size_t kk) const {
    return z_interface[interface_index(t, s, kk)];
  }
  std::size_t layer_index(std::size_t t, std::size_t s, std::size_t k) const {
    return (t * header.station_count() + s) * header.layer_count() + k;
  }
  std::size_t interface_index(std::size_t t, std::size_t s, std::size_t kk) const {
    return (t * header.station_count() + s) * (header.layer_count() + 1) + kk;
  }
};

// Streaming, atomic writer: records go to FILE.partial.PID; close() validates
// the count, closes, syncs and renames it to FILE. Destroying a writer that was
// not closed removes the partial file. Records are buffered and written in
// whole chunks along time (about 4 MiB each) for streaming speed.
// The header is checked in the constructor (std::invalid_argument naming the
// field); append() checks each record like the reader does: wrong sizes or
// non-increasing time -> std::invalid_argument, NaN/inf or interfaces out of
// order -> hycoast::NumericalError (the run that produced it went wrong).
class BoundaryWriter {
 public:
  BoundaryWriter(const std::string& path, const Header& header);
  ~BoundaryWriter();
  BoundaryWriter(const BoundaryWriter&) = delete;
  BoundaryWriter& operator=(const BoundaryWriter&) = delete;

  void append(const Record& record);  // times must increase strictly
  void close();                       // at least two records required
  std::size_t records_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes a whole file at once (atomic).
void write_file(const std::string& path, const BoundaryData& data);

// Reads and validates a whole file. Throws hycoast::InputError naming the file
// and the variable or attribute for: a missing, truncated or non-NetCDF file;
// an unsupported hycoast_format_version; missing variables or attributes;
// wrong units; wrong dimension sizes; non-increasing or duplicated times;
// NaN or fill values in the data; depth <= 0; interfaces out of order.
BoundaryData read_file(const std::string& path);

// ---------------------------------------------------------------------------
// Helpers the SPH stage uses, so both sides agree on what the numbers mean.

// Linear interpolation in time at one station: fills the layer velocities
// u[k], the interface velocities w[k'] and interface elevations z[k'].
struct StationSample {
  double eta = 0.0;
  std::vector<double> u, w, z_interface;
};
// Throws std::out_of_range if t lies outside [time.front(), time.back()].
StationSample sample(const BoundaryData& data, std::size_t station, double t);
// The same, into an existing sample (no allocation once sized): for every step.
void sample(const BoundaryData& data, std::size_t station, double t, StationSample& out);

// Where t lies in a strictly increasing `time`: the value of the linear
// interpolant is (1 - weight) * v[index] + weight * v[index + 1], with
// index + 1 < time.size() and weight in [0, 1]. O(log n). Throws
// std::out_of_range if t lies outside [time.front(), time.back()] or fewer
// than two times are given.
struct TimeInterval {
  std::size_t index = 0;
  double weight = 0.0;
};
TimeInterval locate_time(const std::vector<double>& time, double t);

// z of interface k' at surface elevation eta over still-water depth `depth`.
inline double sigma_to_z(double sigma, double eta, double depth) { return eta + sigma * (depth + eta); }
inline double z_to_sigma(double z, double eta, double depth) { return (z - eta) / (depth + eta); }

// The layer (0 = bed) in which sigma lies; clamps to [0, K-1].
std::size_t layer_of_sigma(const std::vector<double>& sigma_interfaces, double sigma);

// Exact time integral of the piecewise-linear interpolant of a series given
// at `time`, from time[0] to t: the displacement that is consistent with
// sample()'s interpolation of the velocity. `series(i)` returns value i.
// O(n) per call; for a call every time step use CumulativeIntegral.
template <class Series>
double integrate_linear(const std::vector<double>& time, Series series, double t);

// The same integral with the trapezoid sums precomputed once: at(t) is
// O(log n) and equals integrate_linear(time, series, t) (to rounding).
class CumulativeIntegral {
 public:
  CumulativeIntegral() = default;
  template <class Series>
  CumulativeIntegral(std::vector<double> time, Series series);
  double at(double t) const;  // throws std::out_of_range outside [time.front(), time.back()]
  double value_at(double t) const;  // the interpolated series itself at t
  // The slope of the interpolated series at t, d(value_at)/dt: constant on
  // each interval, that of the later interval at a record time.
  double rate_at(double t) const;

 private:
  std::vector<double> time_, values_, cumulative_;
};

}  // namespace hycoast::boundary

#include "hycoast/boundary_file_inl.hpp"
