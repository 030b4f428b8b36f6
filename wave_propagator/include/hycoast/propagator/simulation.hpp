// Runs a propagator case end to end: the full flume (gauges, statistics,
// boundary files of points with incident_only = false) and, for every
// incident-only hybridization point, a run of the modified domain (the
// paper's step 1: real bed up to the point, flat bed, sponge) writing that
// point's boundary file with the bed profile of the ORIGINAL domain.
#pragma once

#include <string>
#include <vector>

#include "hycoast/propagator/case_settings.hpp"

namespace hycoast::propagator {

struct RunOptions {
  std::string output_directory;  // overrides [output] directory when not empty
  bool quiet = false;            // no progress lines
  std::string command_line;      // recorded in the files' history
};

struct RunSummary {
  struct Domain {
    std::string name;  // "full flume" or "incident-only NAME"
    int cells = 0;
  };
  std::vector<Domain> domains;       // one per run, in the order they ran
  int runs() const { return static_cast<int>(domains.size()); }
  int layers = 0;
  long steps = 0;                    // all runs
  long cell_layer_steps = 0;         // sum over runs of cells x layers x steps
  double simulated = 0.0;            // s per run
  double wall = 0.0;                 // s, all runs
  std::string effects;
  std::string line() const;          // the one-line summary printed at the end
};

RunSummary run_case(const CaseSettings& settings, const RunOptions& options);

}  // namespace hycoast::propagator
