// Reading station time series (CF "timeSeries" gauge files of both stages, or a
// single measured record) from NetCDF, for the analysis tool and the "file"
// incident signal.
#pragma once

#include <string>
#include <vector>

#include "hycoast/waves/analysis.hpp"

namespace hycoast::waves {

struct StationSeries {
  std::string name;  // the cf_role = timeseries_id variable, or "station_N" when absent
  double x = 0.0;    // the station's x (m) when the file has a variable `x`, else NaN
  TimeSeries series;
};

// Reads `variable` (e.g. "eta") against the coordinate variable `time` [s]:
// variable(time), variable(time, station) or variable(station, time). Times must
// increase strictly; units, when present, must be "m" for eta and "s" or
// "seconds since ..." for time; fill values and NaN are errors. Every error is
// an InputError naming the file and the variable.
std::vector<StationSeries> read_netcdf_series(const std::string& path, const std::string& variable);

}  // namespace hycoast::waves
