// Reading an SPH case file (TOML) and generating its particles.
//
// Sections: [simulation] dp, duration; [physics]; [domain] x_min, x_max,
// wall_top, left_wall, right_wall, top; [seabed] one of z / points / file /
// boundary_file (+ x_shift); [[structure]] polygon; [[fluid]] x_min, x_max,
// z_min, z_max; [[piston]]; [[damping]]; [output]; [[gauge]].
// Coordinates: x along the flume, z positive upward, SI units.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hycoast/case_file.hpp"
#include "hycoast/sph/solver.hpp"

namespace hycoast::sph {

// Piecewise-linear bed z_b(x), held constant beyond its end points.
struct BedProfile {
  std::vector<double> x, z;
  double at(double position) const;
};

enum class GaugeType { kElevation, kVelocity, kPressure };

struct GaugeSpec {
  std::string name;
  GaugeType type = GaugeType::kElevation;
  double x = 0, z = 0;  // z unused for elevation gauges
};

// Builds the particles of a scene: boundary layers on a lattice of spacing dp
// following the bed, walls, structures and bodies; fluid columns following the
// bed; hydrostatic initial density.
class SceneBuilder {
 public:
  // lattice_x0: x where the particle lattice starts (the left inner wall face).
  SceneBuilder(double dp, int layers, BedProfile bed, double lattice_x0);

  double particle_spacing() const { return dp_; }
  int boundary_layers() const { return layers_; }
  const BedProfile& bed() const { return bed_; }

  // Rest positions of a vertical paddle of `boundary_layers()` columns behind
  // (on the -x side of) the face at x_face, from just above the bed to z_top.
  std::vector<std::array<double, 2>> paddle_columns(double x_face, double z_top) const;
  // A body moving as `motion` (PrescribedMotion) made of these rest positions.
  void add_body(std::string name, const std::vector<std::array<double, 2>>& rest,
                std::unique_ptr<PrescribedMotion> motion);
  // The bed must exist under [x0, x1] (walls, bodies and their travel).
  void require_bed(double x0, double x1);
  // A vertical wall whose fluid-side face is at x_face, with the bed under it;
  // side -1: the wall lies left of the face (a left wall), +1: right.
  void add_wall(double x_face, double z_top, int side);
  // A closed polygon of boundary particles (hollow: `boundary_layers()` deep).
  void add_structure(const std::vector<std::array<double, 2>>& polygon);
  // Fluid columns following the bed, from max(bed, z_min) up to z_max.
  void add_fluid(double x_min, double x_max, double z_min, double z_max);

  // Lays the bed, removes fluid overlapping boundaries, sets hydrostatic
  // densities and hands the scene over; fluid above z_top is lost.
  Scene finish(const PhysicsOptions& physics, double z_top);
  double deepest_water() const { return deepest_water_; }

 private:
  struct Fluid {
    double x, z, surface;
  };
  double dp_;
  int layers_;
  BedProfile bed_;
  double lattice_x0_ = 0;  // fluid and bed columns at lattice_x0_ + (i + 1/2) dp
  double bed_from_ = 1e300, bed_to_ = -1e300;
  std::vector<double> wall_columns_;
  // Fluid-facing surfaces of the fixed boundary (x0, z0, x1, z1), for the mDBC
  // ghost nodes: the mirror of a particle across its nearest surface point.
  std::vector<std::array<double, 4>> surfaces_;
  std::vector<std::array<double, 2>> fixed_;
  struct PendingBody {
    std::string name;
    std::vector<std::array<double, 2>> rest;
    std::unique_ptr<PrescribedMotion> motion;
  };
  std::vector<PendingBody> bodies_;
  std::vector<std::vector<std::array<double, 2>>> structures_;
  std::vector<Fluid> fluid_;
  double deepest_water_ = 0;
};

struct CaseSetup {
  std::string case_path, case_text, title;
  Scene scene;
  BedProfile bed;
  double duration = 0;           // s
  double snapshot_interval = 0;  // s (0: no snapshots)
  double gauge_interval = 0;     // s
  std::vector<GaugeSpec> gauges;
  ComputeBackend backend = ComputeBackend::kCpu;  // [simulation] backend = "cpu" | "cuda"
};

// Reads and checks the case file; every problem is an InputError naming the
// file, the key and what was expected.
CaseSetup load_case(const std::string& path);
CaseSetup load_case(const CaseFile& file);

// The one place where bodies with prescribed motion are created from a case
// file ([[piston]] here; the coupling adds [moving_boundary]).
void create_prescribed_bodies(const CaseTable& root, const CaseFile& file, SceneBuilder& builder,
                              double wall_top);

PhysicsOptions read_physics(const CaseTable& table);

}  // namespace hycoast::sph
