#include "hycoast/propagator/model_setup.hpp"

#include <algorithm>

namespace hycoast::propagator {

double Bathymetry::bed_at(double position) const {
  if (x.empty()) return 0.0;
  if (position <= x.front()) return z.front();
  if (position >= x.back()) return z.back();
  const auto upper = std::upper_bound(x.begin(), x.end(), position);
  const std::size_t i = static_cast<std::size_t>(upper - x.begin());
  const double weight = (position - x[i - 1]) / (x[i] - x[i - 1]);
  return z[i - 1] + weight * (z[i] - z[i - 1]);
}

std::vector<double> equal_layers(int count) {
  return std::vector<double>(static_cast<std::size_t>(count), 1.0 / count);
}

}  // namespace hycoast::propagator
