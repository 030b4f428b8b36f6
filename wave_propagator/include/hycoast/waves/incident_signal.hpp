// Incident wave signals at the wave boundary of the flume (stage one).
//
// An IncidentSignal gives the surface elevation eta_in(t) at the boundary
// (x = 0, still water level z = 0, bed at z = -depth) and the horizontal
// velocity of the theory behind it, so that the propagator's weakly reflective
// boundary and its layer velocities share one definition of the incoming waves.
//
// Kinds (the `type` key of the case file's [wave] table, required):
//   "regular"           linear (Airy) wave: height, period, [phase]
//   "stokes2"           second-order Stokes wave (Dean & Dalrymple 1991, ch. 11):
//                       height, period, [phase]
//   "jonswap"           random-phase sum of linear components from a JONSWAP
//                       spectrum (Hasselmann et al. 1973): hm0, tp, [gamma = 3.3],
//                       [f_min = 0.5/tp], [f_max = 3/tp], [components = 400], [seed = 1]
//   "pierson_moskowitz" the same with gamma = 1 (Pierson & Moskowitz 1964 shape)
//   "file"              a measured record, CSV (t [s], eta [m]) or NetCDF
//                       (variables `time`, `eta`): path (relative to the case
//                       file); linear transfer per Fourier component for the
//                       velocity. The file's times are simulation times; the
//                       record's mean is removed; the signal is 0 outside the
//                       record and the ramp starts at its first sample.
//   "solitary"          KdV/Boussinesq solitary wave: height, [t0 | x0]
// and for all: [ramp_periods] (half-cosine ramp over that many
// characteristic periods; default 2 for periodic signals, 0 for solitary).
//
// Phase convention: the first harmonic is eta = a sin(omega t + phase), so a
// signal starts from still water at t = 0 (phase in radians, default 0).
//
// Velocities are "flux consistent": for the linear-superposition signals
// (regular, jonswap, pierson_moskowitz, file) the profile is Wheeler-stretched
// over the actual depth and scaled by d/(d+eta), so that the depth integral of
// u over [-d, eta] equals the linear flux q = integral of u over [-d, 0]; the
// boundary then injects no net volume over a wave period (the Stokes drift is
// returned, as in a closed flume). The Stokes wave carries the uniform return
// current -M/d of Stokes' second definition of celerity (zero mean mass flux).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "hycoast/linear_dispersion.hpp"

namespace hycoast {
class CaseTable;
}

namespace hycoast::waves {

// Layer-mean incident velocities in terrain-following layers of fixed relative
// thickness, for a multi-layer model's wave boundary: made once for the layer
// interfaces, evaluated every time step (no allocation, thread-safe).
class LayerVelocities {
 public:
  virtual ~LayerVelocities();
  std::size_t layer_count() const { return layer_count_; }
  // layer_mean_u[k], k = 0 (bed) .. layer_count() - 1 (surface), m/s: the
  // integral of horizontal_velocity over the layer in [-d, eta_in(t)] divided
  // by its thickness; ramp included. Their thickness-weighted sum is the
  // depth-averaged velocity.
  virtual void evaluate(double t, double* layer_mean_u) const = 0;

 protected:
  explicit LayerVelocities(std::size_t layer_count) : layer_count_(layer_count) {}

 private:
  std::size_t layer_count_;
};

class IncidentSignal {
 public:
  virtual ~IncidentSignal();
  // eta_in(t) at the wave boundary, m, ramp included.
  virtual double elevation(double t) const = 0;
  // u_in at elevation z (-depth .. eta_in(t)), m/s, from the signal's theory, ramp included.
  virtual double horizontal_velocity(double t, double z) const = 0;
  // (1/(d + eta)) * integral of u over [-d, eta], m/s, ramp included.
  virtual double depth_averaged_velocity(double t) const = 0;
  // T (regular, Stokes), Tp (spectra, file: peak of the smoothed periodogram);
  // for a solitary wave the time during which eta exceeds 1% of its height.
  virtual double characteristic_period() const = 0;
  // One line for logs and file attributes, e.g. "regular H=0.02 m T=2.02 s ramp 2 T".
  virtual std::string describe() const = 0;
  // The still-water depth at the boundary the signal was made for, m.
  virtual double still_water_depth() const = 0;
  // Layer means for the interfaces `sigma_interfaces` (increasing from -1 at the
  // bed to 0 at the surface; K+1 values for K layers); std::invalid_argument
  // otherwise. This default integrates horizontal_velocity by 3-point
  // Gauss-Legendre per layer; the linear signals override it with the exact
  // integrals of their profiles, precomputed per layer (with Wheeler stretching
  // a sigma layer keeps its stretched position, so the depth structure of every
  // component is a constant: one cosine per component per time step).
  virtual std::unique_ptr<LayerVelocities> layer_velocities(const std::vector<double>& sigma_interfaces) const;
};

// Builds the signal described by the [wave] table of a case file, for a still-water
// depth `depth` (m) at the boundary and gravity `gravity` (m s-2). Errors (unknown
// type, missing or out-of-range keys, unreadable file, bad column or variable) are
// InputError naming the file and the key, column or variable.
std::unique_ptr<IncidentSignal> make_incident_signal(const hycoast::CaseTable& wave, double depth,
                                                     double gravity);

// The linear dispersion relation, shared with the SPH stage
// (hycoast/linear_dispersion.hpp).
using ::hycoast::linear_wavenumber;

// Half-cosine ramp: 0 for t <= 0, 0.5 (1 - cos(pi t / duration)) up to `duration`, then 1.
// Zero value and zero slope at t = 0; duration <= 0 means no ramp.
double half_cosine_ramp(double t, double duration);

}  // namespace hycoast::waves
