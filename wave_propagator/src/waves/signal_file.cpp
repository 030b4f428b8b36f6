#include "signal_file.hpp"

#include <algorithm>
#include <cmath>

#include "hycoast/case_file.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/waves/series_files.hpp"

namespace hycoast::waves {

std::string resolve_signal_path(const CaseTable& table, const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  const std::string& name = table.file_name();
  const auto slash = name.find_last_of('/');
  return (slash == std::string::npos ? std::string(".") : name.substr(0, slash)) + "/" + path;
}

UniformRecord read_signal_file(const std::string& path) {
  std::vector<double> time, eta;
  if (is_netcdf_file(path)) {
    const auto gauges = read_netcdf_series(path, "eta");
    if (gauges.size() != 1) {
      throw InputError(input_message(path, "eta", "expected a record of one station, got " + std::to_string(gauges.size()) + " stations"));
    }
    time = gauges[0].series.time;
    eta = gauges[0].series.value;
  } else {
    auto series = read_text_series(path, "eta");
    time = std::move(series.time);
    eta = std::move(series.value);
  }
  if (time.size() < 8) {
    throw InputError(input_message(path, "", "expected at least 8 samples of (t, eta), got " + std::to_string(time.size())));
  }
  std::vector<double> steps(time.size() - 1);
  for (std::size_t i = 0; i + 1 < time.size(); ++i) steps[i] = time[i + 1] - time[i];
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double dt = steps[steps.size() / 2];
  UniformRecord record;
  record.t0 = time.front();
  record.dt = dt;
  const auto count = static_cast<std::size_t>(std::floor((time.back() - time.front()) / dt * (1.0 + 1e-9))) + 1;
  record.eta.resize(count);
  std::size_t j = 0;
  for (std::size_t i = 0; i < count; ++i) {  // linear resampling (exact where already uniform)
    const double t = std::min(time.front() + static_cast<double>(i) * dt, time.back());
    while (j + 2 < time.size() && time[j + 1] <= t) ++j;
    const double w = (t - time[j]) / (time[j + 1] - time[j]);
    record.eta[i] = (1.0 - w) * eta[j] + w * eta[j + 1];
  }
  return record;
}

}  // namespace hycoast::waves
