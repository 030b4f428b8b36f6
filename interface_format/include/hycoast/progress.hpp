// Progress on stderr for long runs: simulated time, wall time and an ETA,
// printed at most once per `interval_s` of wall time.
#pragma once

#include <chrono>
#include <string>

namespace hycoast {

class Progress {
 public:
  // `label` is the program name; `end_time` the simulated time at which the run ends.
  Progress(std::string label, double start_time, double end_time, bool quiet = false,
           double interval_s = 2.0);

  // Call every step (cheap: it only reads the clock every 64 calls).
  void update(double sim_time) {
    if (quiet_ || (++calls_ & 63u) != 0u) return;
    report_if_due(sim_time);
  }
  // Wall seconds since construction.
  double elapsed() const;

 private:
  void report_if_due(double sim_time);
  std::string label_;
  double start_time_, end_time_;
  bool quiet_;
  double interval_s_;
  unsigned calls_ = 0;
  std::chrono::steady_clock::time_point wall_start_, last_report_;
};

}  // namespace hycoast
