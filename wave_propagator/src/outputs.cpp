#include "hycoast/propagator/outputs.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "hycoast/atomic_output.hpp"
#include "hycoast/timeseries_writer.hpp"
#include "hycoast/waves/analysis.hpp"

namespace hycoast::propagator {

namespace {

// Index and weight of x between points at (i + offset) dx, i = 0..count-1 (clamped).
struct Bracket {
  int index;
  double weight;
};
Bracket bracket(double x, double dx, double offset, int count) {
  const double position = std::clamp(x / dx - offset, 0.0, static_cast<double>(count - 1));
  const int index = std::min(static_cast<int>(position), count - 2);
  return {index, position - index};
}

}  // namespace

double eta_at(const Solver& s, double x) {
  const Bracket b = bracket(x, s.cell_size(), 0.5, s.cell_count());
  return (1.0 - b.weight) * s.eta(b.index) + b.weight * s.eta(b.index + 1);
}
double depth_averaged_u_at(const Solver& s, double x) {
  const Bracket b = bracket(x, s.cell_size(), 0.0, s.cell_count() + 1);
  return (1.0 - b.weight) * s.depth_averaged_u(b.index) + b.weight * s.depth_averaged_u(b.index + 1);
}
double layer_u_at(const Solver& s, double x, int layer) {
  const Bracket b = bracket(x, s.cell_size(), 0.0, s.cell_count() + 1);
  return (1.0 - b.weight) * s.u(b.index, layer) + b.weight * s.u(b.index + 1, layer);
}
double w_at(const Solver& s, double x, int interface) {
  const Bracket b = bracket(x, s.cell_size(), 0.5, s.cell_count());
  return (1.0 - b.weight) * s.w(b.index, interface) + b.weight * s.w(b.index + 1, interface);
}

// ---------------------------------------------------------------------------
SampledOutput::SampledOutput(double interval, double start, double end)
    : interval_(interval), start_(start), end_(end) {}
SampledOutput::~SampledOutput() = default;

void SampledOutput::begin(const Solver& solver) {
  sample(solver, previous_);
  previous_time_ = solver.time();
  next_ = std::max(0L, static_cast<long>(std::ceil((previous_time_ - start_) / interval_ - 1e-9)));
  const double t = start_ + next_ * interval_;
  if (std::abs(t - previous_time_) <= 1e-9 * interval_ && t <= end_ * (1 + 1e-12)) {
    emit(t, previous_);
    ++next_;
  }
}

void SampledOutput::after_step(const Solver& solver) {
  const double now = solver.time();
  const double tolerance = 1e-9 * interval_;
  double t = start_ + next_ * interval_;
  if (t > now + tolerance || t > end_ + tolerance) {
    // No output time in this step: only remember the state (cheaply, by swap).
    sample(solver, current_);
    previous_.swap(current_);
    previous_time_ = now;
    return;
  }
  sample(solver, current_);
  blended_.resize(current_.size());
  while (t <= now + tolerance && t <= end_ + tolerance) {
    const double weight = std::clamp((t - previous_time_) / (now - previous_time_), 0.0, 1.0);
    for (std::size_t i = 0; i < current_.size(); ++i) {
      blended_[i] = (1.0 - weight) * previous_[i] + weight * current_[i];
    }
    emit(t, blended_);
    ++next_;
    t = start_ + next_ * interval_;
  }
  previous_.swap(current_);
  previous_time_ = now;
}

// ---------------------------------------------------------------------------
GaugeOutput::GaugeOutput(const std::string& path, const std::vector<double>& gauge_x, double interval,
                         double end, const std::map<std::string, std::string>& attributes)
    : SampledOutput(interval, 0.0, end), x_(gauge_x) {
  std::vector<TimeseriesStation> stations;
  for (std::size_t g = 0; g < x_.size(); ++g) {
    stations.push_back({"G" + std::to_string(g + 1), x_[g], 0.0});
  }
  const std::vector<TimeseriesVariable> variables{
      {"eta", "surface elevation above still water level", "sea_surface_height_above_mean_sea_level", "m"},
      {"u", "depth-averaged horizontal velocity", "", "m s-1"}};
  writer_ = std::make_unique<TimeseriesWriter>(path, stations, variables, attributes);
}
GaugeOutput::~GaugeOutput() = default;

void GaugeOutput::sample(const Solver& solver, std::vector<double>& values) const {
  const std::size_t n = x_.size();
  values.resize(2 * n);
  for (std::size_t g = 0; g < n; ++g) {
    values[g] = eta_at(solver, x_[g]);
    values[n + g] = depth_averaged_u_at(solver, x_[g]);
  }
}
void GaugeOutput::emit(double time, const std::vector<double>& values) { writer_->append(time, values); }
void GaugeOutput::finish() { writer_->close(); }

// ---------------------------------------------------------------------------
BoundaryOutput::BoundaryOutput(const std::string& path, boundary::Header header, const Solver& solver,
                               double interval, double end)
    : SampledOutput(interval, 0.0, end), header_(std::move(header)) {
  const int K = solver.layer_count();
  header_.sigma_interfaces.resize(K + 1);
  for (int k = 0; k <= K; ++k) header_.sigma_interfaces[k] = solver.interface_sigma(k) - 1.0;
  header_.sigma_interfaces[0] = -1.0;
  header_.sigma_interfaces[K] = 0.0;
  writer_ = std::make_unique<boundary::BoundaryWriter>(path, header_);
  const std::size_t S = header_.station_count();
  record_.eta.resize(S);
  record_.u.resize(S * K);
  record_.w.resize(S * (K + 1));
  record_.z_interface.resize(S * (K + 1));
}
BoundaryOutput::~BoundaryOutput() = default;

// Per station: eta, u_k (K), w_k' (K+1).
void BoundaryOutput::sample(const Solver& solver, std::vector<double>& values) const {
  const int K = solver.layer_count();
  const std::size_t per = 1 + K + (K + 1);
  values.resize(per * header_.station_count());
  for (std::size_t s = 0; s < header_.station_count(); ++s) {
    const double x = header_.stations[s].x;
    double* v = &values[s * per];
    v[0] = eta_at(solver, x);
    for (int k = 0; k < K; ++k) v[1 + k] = layer_u_at(solver, x, k);
    for (int k = 0; k <= K; ++k) v[1 + K + k] = w_at(solver, x, k);
  }
}

void BoundaryOutput::emit(double time, const std::vector<double>& values) {
  const int K = static_cast<int>(header_.layer_count());
  const std::size_t per = 1 + K + (K + 1);
  record_.time = time;
  for (std::size_t s = 0; s < header_.station_count(); ++s) {
    const double* v = &values[s * per];
    const double depth = header_.stations[s].depth;
    record_.eta[s] = v[0];
    for (int k = 0; k < K; ++k) record_.u[s * K + k] = v[1 + k];
    for (int k = 0; k <= K; ++k) {
      record_.w[s * (K + 1) + k] = v[1 + K + k];
      record_.z_interface[s * (K + 1) + k] = boundary::sigma_to_z(header_.sigma_interfaces[k], v[0], depth);
    }
  }
  writer_->append(record_);
}
void BoundaryOutput::finish() { writer_->close(); }
std::size_t BoundaryOutput::records() const { return writer_->records_written(); }

// ---------------------------------------------------------------------------
StatisticsOutput::StatisticsOutput(const std::string& path, const Solver& solver, double interval,
                                   double start, double end, const std::string& title)
    : SampledOutput(interval, start, end), path_(path), title_(title), interval_(interval) {
  for (int i = 0; i < solver.cell_count(); ++i) {
    x_.push_back(solver.cell_x(i));
    bed_.push_back(solver.bed(i));
  }
  series_.resize(x_.size());
}

void StatisticsOutput::sample(const Solver& solver, std::vector<double>& values) const {
  values.resize(solver.cell_count());
  for (int i = 0; i < solver.cell_count(); ++i) values[i] = solver.eta(i);
}

void StatisticsOutput::emit(double time, const std::vector<double>& values) {
  if (first_time_ < 0.0) first_time_ = time;
  for (std::size_t i = 0; i < values.size(); ++i) series_[i].push_back(values[i]);
}

void StatisticsOutput::finish() {
  AtomicOutput output(path_);
  {
    std::ofstream out(output.temp_path());
    if (!out) throw std::runtime_error(path_ + ": cannot write the statistics table");
    out << "# " << title_ << "\n"
        << "# zero down-crossing statistics of eta over t = [" << first_time_ << ", "
        << first_time_ + (series_.empty() || series_[0].empty() ? 0 : (series_[0].size() - 1) * interval_)
        << "] s, sampled every " << interval_ << " s; setup = mean eta (a dry cell counts its bed level as eta)\n"
        << "x_m,bed_z_m,wave_count,mean_height_m,significant_height_m,rms_height_m,max_height_m,"
           "mean_period_s,significant_period_s,setup_m\n";
    out.precision(8);
    for (std::size_t i = 0; i < x_.size(); ++i) {
      const auto& series = series_[i];
      waves::ZeroCrossingStatistics st;
      if (series.size() >= 2) {
        st = waves::zero_crossing_statistics(series.data(), series.size(), first_time_, interval_);
      }
      out << x_[i] << ',' << bed_[i] << ',' << st.wave_count << ',' << st.mean_height << ','
          << st.significant_height << ',' << st.rms_height << ',' << st.max_height << ',' << st.mean_period
          << ',' << st.significant_period << ',' << st.mean_level << '\n';
    }
    if (!out) throw std::runtime_error(path_ + ": write failed");
  }
  output.commit();
}

// ---------------------------------------------------------------------------
SnapshotOutput::SnapshotOutput(std::string directory, std::string stem, double interval, double end)
    : SampledOutput(interval, 0.0, end),
      directory_(std::move(directory)),
      stem_(std::move(stem)),
      interval_(interval),
      end_(end) {}

void SnapshotOutput::begin(const Solver& solver) {
  next_ = 0;
  after_step(solver);
}

void SnapshotOutput::after_step(const Solver& solver) {
  const double due = next_ * interval_;
  if (solver.time() + 1e-9 * interval_ < due || due > end_ + 1e-9 * interval_) return;
  write(solver);
  next_ = static_cast<long>(std::floor(solver.time() / interval_ + 1e-9)) + 1;
}

void SnapshotOutput::write(const Solver& s) {
  const int N = s.cell_count(), K = s.layer_count();
  std::ostringstream name;
  name << stem_ << "_" << std::setw(5) << std::setfill('0') << entries_.size() << ".vtu";
  AtomicOutput output((directory_.empty() ? std::string(".") : directory_) + "/" + name.str());
  {
    std::ofstream f(output.temp_path());
    if (!f) throw std::runtime_error(output.final_path() + ": cannot write the snapshot");
    f << std::setprecision(9);
    const long points = static_cast<long>(N) * (K + 1), cells = static_cast<long>(N - 1) * K;
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
         "format=\"ascii\">"
      << s.time() << "</DataArray></FieldData>\n"
      << "<Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << cells << "\">\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (int i = 0; i < N; ++i) {
      for (int k = 0; k <= K; ++k) {
        f << s.cell_x(i) << " 0 " << s.bed(i) + s.depth(i) * s.interface_sigma(k) << "\n";
      }
    }
    f << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (int i = 0; i + 1 < N; ++i) {
      for (int k = 0; k < K; ++k) {
        const long a = static_cast<long>(i) * (K + 1) + k, b = a + (K + 1);
        f << a << ' ' << b << ' ' << b + 1 << ' ' << a + 1 << "\n";
      }
    }
    f << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (long c = 1; c <= cells; ++c) f << 4 * c << "\n";
    f << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (long c = 0; c < cells; ++c) f << "9\n";  // VTK_QUAD
    f << "</DataArray>\n</Cells>\n<CellData Scalars=\"u\">\n"
      << "<DataArray type=\"Float64\" Name=\"u\" format=\"ascii\">\n";
    for (int i = 0; i + 1 < N; ++i) {
      for (int k = 0; k < K; ++k) f << s.u(i + 1, k) << "\n";
    }
    f << "</DataArray>\n</CellData>\n<PointData Scalars=\"w\">\n";
    const char* names[3] = {"w", "q", "eta"};
    for (int field = 0; field < 3; ++field) {
      f << "<DataArray type=\"Float64\" Name=\"" << names[field] << "\" format=\"ascii\">\n";
      for (int i = 0; i < N; ++i) {
        for (int k = 0; k <= K; ++k) {
          f << (field == 0 ? s.w(i, k) : field == 1 ? s.q(i, k) : s.eta(i)) << "\n";
        }
      }
      f << "</DataArray>\n";
    }
    f << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    if (!f) throw std::runtime_error(output.final_path() + ": write failed");
  }
  output.commit();
  entries_.emplace_back(s.time(), name.str());
}

void SnapshotOutput::finish() {
  AtomicOutput output((directory_.empty() ? std::string(".") : directory_) + "/" + stem_ + ".pvd");
  {
    std::ofstream f(output.temp_path());
    if (!f) throw std::runtime_error(output.final_path() + ": cannot write the collection");
    f << std::setprecision(10)
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<Collection>\n";
    for (const auto& [time, file] : entries_) {
      f << "<DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    }
    f << "</Collection>\n</VTKFile>\n";
    if (!f) throw std::runtime_error(output.final_path() + ": write failed");
  }
  output.commit();
}

}  // namespace hycoast::propagator
