// Inline template definitions for boundary_file.hpp.
#pragma once

#include <algorithm>
#include <stdexcept>

namespace hycoast::boundary {

template <class Series>
double integrate_linear(const std::vector<double>& time, Series series, double t) {
  if (time.empty() || t <= time.front()) return 0.0;
  double total = 0.0;
  std::size_t i = 1;
  for (; i < time.size() && time[i] <= t; ++i) {
    total += 0.5 * (series(i - 1) + series(i)) * (time[i] - time[i - 1]);
  }
  if (i == time.size()) {
    if (t > time.back()) throw std::out_of_range("integrate_linear: t beyond the last record");
    return total;
  }
  // Partial interval [time[i-1], t] of the linear interpolant.
  const double dt = time[i] - time[i - 1];
  const double frac = (t - time[i - 1]) / dt;
  const double at_t = series(i - 1) + frac * (series(i) - series(i - 1));
  total += 0.5 * (series(i - 1) + at_t) * (t - time[i - 1]);
  return total;
}

}  // namespace hycoast::boundary
