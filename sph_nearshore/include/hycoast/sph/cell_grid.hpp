// Cell-linked list: square cells of the kernel support 2h, so the neighbours
// of a particle lie in its own cell and the eight around it. Cells are
// numbered x-fastest; the three cells of one row are contiguous in `sorted`,
// so a neighbour walk is three contiguous ranges. One padding cell on every
// side means the walk never tests an edge.
#pragma once

#include "hycoast/sph/host_device.hpp"
#include "hycoast/sph/precision.hpp"

namespace hycoast::sph {

struct CellGridView {
  position_t origin_x = 0, origin_z = 0;  // lower-left corner of cell (0, 0), padding included
  real inverse_cell_size = 0;
  int nx = 0, nz = 0;
  const int* cell_start = nullptr;  // nx*nz + 1 offsets into sorted
  const int* sorted = nullptr;      // particle indices, cell by cell

  HOST_DEVICE int clamp(int v, int lo, int hi) const { return v < lo ? lo : (v > hi ? hi : v); }
  // Cells of a point, clamped into the interior so probes at the edge are safe.
  HOST_DEVICE int cell_x(position_t x) const {
    return clamp(int((x - origin_x) * inverse_cell_size), 1, nx - 2);
  }
  HOST_DEVICE int cell_z(position_t z) const {
    return clamp(int((z - origin_z) * inverse_cell_size), 1, nz - 2);
  }

  // Calls visit(j) for every particle j in the 3x3 cells around (x, z), in a
  // fixed order (determinism: sums are always taken in this order).
  template <class Visitor>
  HOST_DEVICE void for_each_neighbour(position_t x, position_t z, Visitor& visit) const {
    const int cx = cell_x(x);
    const int cz = cell_z(z);
    for (int row = cz - 1; row <= cz + 1; ++row) {
      const int begin = cell_start[row * nx + cx - 1];
      const int end = cell_start[row * nx + cx + 2];
      for (int k = begin; k < end; ++k) visit(sorted[k]);
    }
  }
};

}  // namespace hycoast::sph
