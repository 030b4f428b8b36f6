// Reading a measured elevation record for the "file" incident signal (private
// to the waves library).
#pragma once

#include <string>
#include <vector>

namespace hycoast {
class CaseTable;
}

namespace hycoast::waves {

// A record on a uniform time axis: eta[i] at t0 + i dt.
struct UniformRecord {
  double t0 = 0.0, dt = 0.0;
  std::vector<double> eta;
};

// Reads FILE: NetCDF (by its signature) with 1-D variables `time` [s] and `eta`
// [m] (or eta(time, station) with one station), otherwise text with two
// columns t [s], eta [m] separated by commas, semicolons or blanks, an optional
// header line and '#' comments. Times must increase strictly; a non-uniform axis
// is resampled linearly at its median interval. Errors name the file and the
// line and column, or the variable.
UniformRecord read_signal_file(const std::string& path);

// `path` resolved against the directory of the case file holding `table`.
std::string resolve_signal_path(const CaseTable& table, const std::string& path);

}  // namespace hycoast::waves
