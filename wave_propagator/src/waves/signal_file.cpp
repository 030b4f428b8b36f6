#include "signal_file.hpp"


#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "hycoast/case_file.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/waves/netcdf_series.hpp"

namespace hycoast::waves {

namespace {

bool is_netcdf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  in.read(magic, 4);
  return (magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F') ||
         (magic[1] == 'H' && magic[2] == 'D' && magic[3] == 'F');
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string current;
  for (char ch : line) {
    if (ch == ',' || ch == ';' || ch == ' ' || ch == '\t' || ch == '\r') {
      if (!current.empty()) fields.push_back(current), current.clear();
    } else {
      current += ch;
    }
  }
  if (!current.empty()) fields.push_back(current);
  return fields;
}

bool parse_number(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && std::isfinite(value);
}

void read_text(const std::string& path, std::vector<double>& time, std::vector<double>& eta) {
  std::ifstream in(path);
  if (!in) throw InputError(input_message(path, "", "cannot open the wave signal file"));
  std::string line;
  long number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto fields = split_fields(line);
    const std::string where = "line " + std::to_string(number);
    double t = 0.0, e = 0.0;
    const bool t_ok = !fields.empty() && parse_number(fields[0], t);
    if (!t_ok && header_allowed) {  // one header line (column names) is allowed
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (fields.size() < 2) {
      throw InputError(input_message(path, where, "expected two columns t [s], eta [m], got " +
                                                      std::to_string(fields.size())));
    }
    if (!t_ok) throw InputError(input_message(path, where + " column 1 (t)", "expected a number in seconds, got '" + fields[0] + "'"));
    if (!parse_number(fields[1], e)) throw InputError(input_message(path, where + " column 2 (eta)", "expected a number in metres, got '" + fields[1] + "'"));
    if (!time.empty() && t <= time.back()) {
      throw InputError(input_message(path, where + " column 1 (t)", "expected strictly increasing times, got " + fields[0] + " after " + std::to_string(time.back())));
    }
    time.push_back(t);
    eta.push_back(e);
  }
}

}  // namespace

std::string resolve_signal_path(const CaseTable& table, const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  const std::string& name = table.file_name();
  const auto slash = name.find_last_of('/');
  return (slash == std::string::npos ? std::string(".") : name.substr(0, slash)) + "/" + path;
}

UniformRecord read_signal_file(const std::string& path) {
  std::vector<double> time, eta;
  if (is_netcdf(path)) {
    const auto gauges = read_netcdf_series(path, "eta");
    if (gauges.size() != 1) {
      throw InputError(input_message(path, "eta", "expected a record of one station, got " + std::to_string(gauges.size()) + " stations"));
    }
    time = gauges[0].series.time;
    eta = gauges[0].series.value;
  } else {
    read_text(path, time, eta);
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
