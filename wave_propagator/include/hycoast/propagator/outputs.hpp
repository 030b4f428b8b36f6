// Outputs of a propagator run, sampled at a fixed interval: the solver's
// adaptive steps rarely land on output times, so each output keeps the sampled
// values of the previous step and interpolates linearly in time (second-order
// accurate, like the scheme).
//   GaugeOutput       CF timeSeries NetCDF of eta and depth-averaged u at gauges
//   BoundaryOutput    the boundary file (interface_format) at hybridization points
//   StatisticsOutput  zero-crossing H, T and setup along the flume over a window (CSV)
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hycoast/boundary_file.hpp"
#include "hycoast/propagator/solver.hpp"

namespace hycoast {
class TimeseriesWriter;
}

namespace hycoast::propagator {

// Linear interpolation along the flume of cell-centred and face values.
double eta_at(const Solver& solver, double x);
double depth_averaged_u_at(const Solver& solver, double x);
double layer_u_at(const Solver& solver, double x, int layer);
double w_at(const Solver& solver, double x, int interface);

class SampledOutput {
 public:
  // Records at start, start + interval, ... up to `end` (s).
  SampledOutput(double interval, double start, double end);
  virtual ~SampledOutput();
  // Call once before the first step, then after every step.
  virtual void begin(const Solver& solver);
  virtual void after_step(const Solver& solver);
  // Completes the file (atomic rename); without it no file appears.
  virtual void finish() = 0;

 protected:
  virtual void sample(const Solver& solver, std::vector<double>& values) const = 0;
  virtual void emit(double time, const std::vector<double>& values) = 0;

 private:
  double interval_, start_, end_;
  long next_ = 0;  // index of the next output time start + next * interval
  double previous_time_ = 0.0;
  std::vector<double> previous_, current_, blended_;
};

class GaugeOutput final : public SampledOutput {
 public:
  GaugeOutput(const std::string& path, const std::vector<double>& gauge_x, double interval, double end,
              const std::map<std::string, std::string>& attributes);
  ~GaugeOutput() override;
  void finish() override;

 protected:
  void sample(const Solver& solver, std::vector<double>& values) const override;
  void emit(double time, const std::vector<double>& values) override;

 private:
  std::vector<double> x_;
  std::unique_ptr<TimeseriesWriter> writer_;
};

class BoundaryOutput final : public SampledOutput {
 public:
  // `header` carries the stations, the original bed profile and the provenance;
  // its sigma_interfaces are filled from the solver's layers.
  BoundaryOutput(const std::string& path, boundary::Header header, const Solver& solver, double interval,
                 double end);
  ~BoundaryOutput() override;
  void finish() override;
  std::size_t records() const;

 protected:
  void sample(const Solver& solver, std::vector<double>& values) const override;
  void emit(double time, const std::vector<double>& values) override;

 private:
  boundary::Header header_;
  std::unique_ptr<boundary::BoundaryWriter> writer_;
  boundary::Record record_;
};

class StatisticsOutput final : public SampledOutput {
 public:
  StatisticsOutput(const std::string& path, const Solver& solver, double interval, double start, double end,
                   const std::string& title);
  void finish() override;

 protected:
  void sample(const Solver& solver, std::vector<double>& values) const override;
  void emit(double time, const std::vector<double>& values) override;

 private:
  std::string path_, title_;
  double interval_, first_time_ = -1.0;
  std::vector<double> x_, bed_;
  std::vector<std::vector<double>> series_;  // [cell][sample]
};

// Snapshots of the flume for ParaView: one VTK XML unstructured grid per
// snapshot (DIRECTORY/STEM_NNNNN.vtu: a quad per layer between neighbouring
// cell centres, points on the layer interfaces at (x, 0, z)), with cell data u
// (the layer velocity at the face between the two columns) and point data w,
// the non-hydrostatic pressure q and eta; and DIRECTORY/STEM.pvd, the time
// collection, written by finish(). A snapshot is taken at the first step at or
// after each multiple of the interval (no interpolation: the state of a step).
class SnapshotOutput final : public SampledOutput {
 public:
  SnapshotOutput(std::string directory, std::string stem, double interval, double end);
  void begin(const Solver& solver) override;
  void after_step(const Solver& solver) override;
  void finish() override;

 protected:
  void sample(const Solver&, std::vector<double>&) const override {}
  void emit(double, const std::vector<double>&) override {}

 private:
  void write(const Solver& solver);
  std::string directory_, stem_;
  double interval_, end_;
  long next_ = 0;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace hycoast::propagator
