// Boundary data for the format tests: a linear (Airy) progressive wave over a
// flat bed, sampled at a few stations and sigma layers, so that every field
// the schema holds has a physically consistent value.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "hycoast/boundary_file.hpp"

namespace hycoast::test {

struct WaveFixture {
  double depth = 0.5;      // m
  double height = 0.05;    // m
  double period = 2.0;     // s
  double gravity = 9.81;   // m s-2
  double dt = 0.05;        // s
  std::size_t stations = 3, layers = 4, records = 200;
  bool has_v = false;

  // Wavenumber from the linear dispersion relation w^2 = g k tanh(k d) (Newton).
  double wavenumber() const {
    const double omega = 2.0 * M_PI / period;
    double k = omega * omega / gravity;
    for (int i = 0; i < 50; ++i) {
      const double f = gravity * k * std::tanh(k * depth) - omega * omega;
      const double df = gravity * std::tanh(k * depth) + gravity * k * depth / std::pow(std::cosh(k * depth), 2);
      k -= f / df;
    }
    return k;
  }

  boundary::BoundaryData make() const {
    using namespace boundary;
    BoundaryData d;
    Header& h = d.header;
    for (std::size_t s = 0; s < stations; ++s) {
      h.stations.push_back(Station{"P" + std::to_string(s + 1), 10.0 + 0.1 * s, 0.05 * s, depth});
    }
    for (std::size_t k = 0; k <= layers; ++k) h.sigma_interfaces.push_back(-1.0 + double(k) / double(layers));
    h.has_v = has_v;
    h.bed_x = {0.0, 5.0, 20.0};
    h.bed_z = {-depth, -depth, -depth};
    Provenance& p = h.provenance;
    p.title = "format test: linear wave";
    p.summary = "Airy wave, H = 0.05 m, T = 2 s, d = 0.5 m";
    p.history = "2026-12-12T06:00:00Z test_boundary_roundtrip";
    p.source = "hycoast format tests";
    p.case_text = "[waves]\nheight = 0.05\nperiod = 2.0\n# \"quoted\" and unicode: \xc3\xa9\n";
    p.gravity = gravity;
    p.hybridization_x = 10.0;
    p.flat_extension_length = 6.0;
    p.sponge_length = 4.0;
    p.output_interval = dt;
    p.incident_only = true;
    p.date_created = "2026-12-12T06:00:00Z";
    const double k = wavenumber(), omega = 2.0 * M_PI / period, a = 0.5 * height;
    for (std::size_t n = 0; n < records; ++n) {
      const double t = n * dt;
      d.time.push_back(t);
      for (std::size_t s = 0; s < stations; ++s) {
        const double phase = omega * t - k * h.stations[s].x;
        const double eta = a * std::cos(phase);
        d.eta.push_back(eta);
        // Airy velocities at the (still-water-referenced) height z, evaluated at the moving sigma levels.
        auto u_at = [&](double z) { return a * omega * std::cosh(k * (z + depth)) / std::sinh(k * depth) * std::cos(phase); };
        auto w_at = [&](double z) { return a * omega * std::sinh(k * (z + depth)) / std::sinh(k * depth) * std::sin(phase); };
        for (std::size_t l = 0; l < layers; ++l) {
          const double zc = sigma_to_z(0.5 * (h.sigma_interfaces[l] + h.sigma_interfaces[l + 1]), eta, depth);
          d.u.push_back(u_at(zc));
          if (has_v) d.v.push_back(0.1 * u_at(zc));
        }
        for (std::size_t kk = 0; kk <= layers; ++kk) {
          const double z = sigma_to_z(h.sigma_interfaces[kk], eta, depth);
          d.w.push_back(w_at(z));
          d.z_interface.push_back(z);
        }
      }
    }
    return d;
  }
};

// A fresh path in the test's working directory, removed on destruction.
struct TempPath {
  std::string path;
  explicit TempPath(const std::string& stem)
      : path(stem + "." + std::to_string(::getpid()) + ".nc") { std::remove(path.c_str()); }
  ~TempPath() { std::remove(path.c_str()); }
};

}  // namespace hycoast::test
