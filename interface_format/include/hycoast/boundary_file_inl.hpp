// Inline template definitions for boundary_file.hpp.
#pragma once

#include <algorithm>
#include <stdexcept>

namespace hycoast::boundary {

// Trapezoid integral over [t0, t] of the line through (t0, v0) and (t1, v1),
// t0 <= t <= t1: the one formula behind integrate_linear and CumulativeIntegral.
inline double partial_trapezoid(double t0, double v0, double t1, double v1, double t) {
  const double at_t = v0 + (t - t0) / (t1 - t0) * (v1 - v0);
  return 0.5 * (v0 + at_t) * (t - t0);
}

template <class Series>
double integrate_linear(const std::vector<double>& time, Series series, double t) {
  if (time.empty() || t <= time.front()) return 0.0;
  double total = 0.0;
  std::size_t i = 1;
  for (; i < time.size() && time[i] <= t; ++i) {
    total += partial_trapezoid(time[i - 1], series(i - 1), time[i], series(i), time[i]);
  }
  if (i == time.size()) {
    if (t > time.back()) throw std::out_of_range("integrate_linear: t beyond the last record");
    return total;
  }
  return total + partial_trapezoid(time[i - 1], series(i - 1), time[i], series(i), t);
}

template <class Series>
CumulativeIntegral::CumulativeIntegral(std::vector<double> time, Series series)
    : time_(std::move(time)) {
  values_.resize(time_.size());
  cumulative_.assign(time_.size(), 0.0);
  for (std::size_t i = 0; i < time_.size(); ++i) values_[i] = series(i);
  for (std::size_t i = 1; i < time_.size(); ++i) {
    cumulative_[i] = cumulative_[i - 1] +
                     partial_trapezoid(time_[i - 1], values_[i - 1], time_[i], values_[i], time_[i]);
  }
}

}  // namespace hycoast::boundary
