#include "hycoast/progress.hpp"

#include <cstdio>

namespace hycoast {

Progress::Progress(std::string label, double start_time, double end_time, bool quiet,
                   double interval_s)
    : label_(std::move(label)),
      start_time_(start_time),
      end_time_(end_time),
      quiet_(quiet),
      interval_s_(interval_s),
      wall_start_(std::chrono::steady_clock::now()),
      last_report_(wall_start_) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

void Progress::report_if_due(double sim_time) {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_report_).count() < interval_s_) return;
  last_report_ = now;
  const double wall = std::chrono::duration<double>(now - wall_start_).count();
  const double done = (sim_time - start_time_) / (end_time_ - start_time_);
  const double eta = done > 0.0 ? wall * (1.0 - done) / done : 0.0;
  std::fprintf(stderr, "[%s] t = %.3f / %.3f s (%5.1f%%)  wall %.1f s  ETA %.1f s\n",
               label_.c_str(), sim_time, end_time_, 100.0 * done, wall, eta);
}

}  // namespace hycoast
