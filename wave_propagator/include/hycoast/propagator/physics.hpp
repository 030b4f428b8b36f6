// Pointwise physics of the multi-layer non-hydrostatic shallow-water model:
// small inline formulas shared by the CPU loops (and any device kernel), one
// formula in one place. Notation follows Zijlema, Stelling & Smit (2011, "ZSS11")
// and Stelling & Duinmeijer (2003, "SD03"); z is positive upward, z = 0 is the
// still water level, the bed lies at z = -depth.
#pragma once

#include <algorithm>
#include <cmath>

#include "hycoast/host_device.hpp"

namespace hycoast::propagator {

// Water depth at a velocity face by upwinding the surface elevation (SD03 eq. 9):
// the upstream eta over the higher of the two beds, so that a face next to a dry
// cell only opens once the water stands above that cell's bed. With no flow the
// higher surface is taken (SD03 sec. 2.2), which keeps still water still.
HYCOAST_HOST_DEVICE inline double upwind_face_depth(double eta_left, double eta_right,
                                                    double bed_left, double bed_right,
                                                    double depth_averaged_velocity) {
  const double bed = std::max(bed_left, bed_right);
  const double eta = depth_averaged_velocity > 0.0   ? eta_left
                     : depth_averaged_velocity < 0.0 ? eta_right
                                                     : std::max(eta_left, eta_right);
  return std::max(eta - bed, 0.0);
}

// Dimensionless bottom friction coefficient c_f of tau_b = rho c_f U |U|:
// Manning c_f = g n^2 / h^(1/3), Chezy c_f = g / C^2.
HYCOAST_HOST_DEVICE inline double manning_friction_coefficient(double gravity, double manning_n,
                                                               double depth) {
  return gravity * manning_n * manning_n / std::cbrt(depth);
}
HYCOAST_HOST_DEVICE inline double chezy_friction_coefficient(double gravity, double chezy) {
  return gravity / (chezy * chezy);
}

// Implicit (unconditionally stable) application of the quadratic friction term
// du/dt = -c_f U |U| / h to a layer velocity u, with the depth-averaged velocity U
// of the column (ZSS11 eq. 5: the bottom stress acts on the depth-averaged flow;
// without vertical mixing it decelerates every layer alike). Linearised in U:
// u_new = u / (1 + dt c_f |U| / h).
HYCOAST_HOST_DEVICE inline double apply_friction(double velocity, double depth_averaged_velocity,
                                                 double friction_coefficient, double depth,
                                                 double time_step) {
  return velocity / (1.0 + time_step * friction_coefficient * std::abs(depth_averaged_velocity) / depth);
}

// Smagorinsky (1963) horizontal eddy viscosity in 1DH: nu = (C_s dx)^2 sqrt(2) |du/dx|.
HYCOAST_HOST_DEVICE inline double smagorinsky_viscosity(double smagorinsky_constant, double cell_size,
                                                        double velocity_gradient) {
  const double length = smagorinsky_constant * cell_size;
  return length * length * std::sqrt(2.0) * std::abs(velocity_gradient);
}

// The steepest surface of a wave that is not breaking: the limiting Stokes
// wave has a crest angle of 120 degrees (Stokes 1880), a surface slope of
// tan 30 deg = 0.577 (the HFA's alpha = 0.6 is the same bound on a front moving
// at sqrt(g h): deta/dt = -sqrt(g h) deta/dx).
constexpr double kLimitingWaveSlope = 0.57735026918962576;  // tan(pi/6)

// Hydrostatic front approximation (Smit, Zijlema & Stelling 2013, eqs. 13-14): a
// cell starts breaking when the surface rises faster than alpha sqrt(g h), and
// keeps breaking while it rises faster than beta sqrt(g h) (beta < alpha). A
// breaking cell carries no non-hydrostatic pressure, so the front turns into a
// hydrostatic bore whose dissipation the momentum-conservative scheme gets right.
// A cell is also hydrostatic while its surface, to a wet neighbour, is steeper
// than the limiting wave's (`surface_slope`, the steeper of its two faces): a
// bore's one-cell step or grid-scale roughness left behind it, which the layer
// model cannot resolve. There the layer continuity's u dz/dx term at the
// surface gives the cell a vertical velocity w ~ u deta/dx, the Keller-box
// pressure that w needs (q ~ h dw / dt) pushes the water out of the cell, which
// raises u and w again: a gain per step of order h |deta/dx| / dx, whatever the
// time step (cases/solitary_runup, H/d = 0.3 on a 1:19.85 beach: in a one-cell
// pit behind the bore q rose from 3 to 29 m2 s-2 in four steps, and the run
// overflowed while the adaptive step shrank to 1e-143 s).
HYCOAST_HOST_DEVICE inline bool hydrostatic_front(double surface_rise_rate, double surface_slope,
                                                  double gravity, double depth, bool was_breaking,
                                                  bool neighbour_breaking, double alpha,
                                                  double beta) {
  if (std::abs(surface_slope) > kLimitingWaveSlope) return true;
  const double celerity = std::sqrt(gravity * depth);
  if (surface_rise_rate > alpha * celerity) return true;
  return (was_breaking || neighbour_breaking) && surface_rise_rate > beta * celerity;
}

// Weakly reflective (Riemann-invariant) wave boundary, linearised (ZSS11 sec. 2.3;
// Verboom & Slob 1984): the incoming invariant u + sqrt(g/d) eta is prescribed
// by the signal, the outgoing one leaves freely:
//   u_b = u_in + sqrt(g/d) (eta_in - eta_b).
HYCOAST_HOST_DEVICE inline double weakly_reflective_velocity(double incident_velocity,
                                                             double incident_elevation,
                                                             double elevation, double gravity,
                                                             double still_depth) {
  return incident_velocity + std::sqrt(gravity / still_depth) * (incident_elevation - elevation);
}

// Sponge layer: relaxation rate sigma(x) = sigma_max s^2 over the sponge, s in
// [0, 1] the relative position into it; the quadratic start keeps the rate
// smooth where the sponge begins so it reflects little itself.
HYCOAST_HOST_DEVICE inline double sponge_rate(double relative_position, double max_rate) {
  const double s = std::clamp(relative_position, 0.0, 1.0);
  return max_rate * s * s;
}
// Relaxation towards rest at `rate`, applied implicitly: field / (1 + dt sigma),
// stable for any rate.
HYCOAST_HOST_DEVICE inline double relaxation_factor(double rate, double time_step) {
  return 1.0 / (1.0 + time_step * rate);
}
// The maximum rate for a sponge of `width` in still-water depth `depth`: a
// long wave crossing it (time width / sqrt(g d)) with the mean rate sigma_max/3
// of the quadratic profile decays by exp(-4) each way, exp(-8) = 3e-4 in amplitude
// after the round trip: sigma_max = 12 sqrt(g d) / width.
HYCOAST_HOST_DEVICE inline double sponge_max_rate(double width, double depth, double gravity) {
  return 12.0 * std::sqrt(gravity * depth) / width;
}

}  // namespace hycoast::propagator
