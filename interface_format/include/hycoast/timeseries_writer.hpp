// CF-1.10 "timeSeries" NetCDF writer for gauge output of both stages
// (surface elevation, velocity and pressure at fixed points). Atomic: written
// to a partial name and renamed on close().
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace hycoast {

struct TimeseriesVariable {
  std::string name;           // NetCDF variable name, e.g. "eta"
  std::string long_name;      // e.g. "surface elevation above still water level"
  std::string standard_name;  // CF standard name, or "" when none applies
  std::string units;          // UDUNITS string, e.g. "m", "m s-1", "Pa"
};

struct TimeseriesStation {
  std::string name;  // cf_role = timeseries_id
  double x = 0.0;    // m
  double z = 0.0;    // m (vertical position of a point probe; 0 for a surface gauge)
};

class TimeseriesWriter {
 public:
  // `attributes` become global attributes (title, summary, history, source, ...);
  // Conventions and featureType are set by the writer, date_created too unless
  // `attributes` gives it. Time units as in boundary_file.hpp (kTimeUnits).
  // Throws std::invalid_argument for no station, no variable, duplicated or
  // empty names, or a variable without units. NaN values are written as
  // they are (a dry probe); append() requires strictly increasing times.
  TimeseriesWriter(const std::string& path, const std::vector<TimeseriesStation>& stations,
                   const std::vector<TimeseriesVariable>& variables,
                   const std::map<std::string, std::string>& attributes);
  ~TimeseriesWriter();
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  // values[v * station_count + s]: variable v at station s, at `time` (s).
  void append(double time, const std::vector<double>& values);
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// SHA-256 of a byte string, as 64 lowercase hex digits (case-file provenance).
std::string sha256_hex(const std::string& bytes);

// Current UTC time as ISO 8601 ("2026-12-12T06:30:00Z").
std::string utc_now_iso8601();

}  // namespace hycoast
