// Plane geometry of a case's closed polygons ([[structure]] polygons: a dike,
// a seawall, a block), for laying the scene and for the tests that check no
// fluid got inside one. x horizontal, z vertical, vertices in order.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace hycoast::sph {

using Polygon = std::vector<std::array<double, 2>>;

// Even-odd rule: is (x, z) inside the polygon (points on an edge may go either way)?
inline bool inside_polygon(const Polygon& poly, double x, double z) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const double xi = poly[i][0], zi = poly[i][1], xj = poly[j][0], zj = poly[j][1];
    if (((zi > z) != (zj > z)) && (x < (xj - xi) * (z - zi) / (zj - zi) + xi)) inside = !inside;
  }
  return inside;
}

// Distance from (x, z) to the nearest point of the polygon's edges.
inline double distance_to_polygon(const Polygon& poly, double x, double z) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const double ax = poly[j][0], az = poly[j][1], bx = poly[i][0], bz = poly[i][1];
    const double ex = bx - ax, ez = bz - az;
    const double len2 = ex * ex + ez * ez;
    double s = len2 > 0 ? ((x - ax) * ex + (z - az) * ez) / len2 : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    const double dx = x - (ax + s * ex), dz = z - (az + s * ez);
    best = std::min(best, std::sqrt(dx * dx + dz * dz));
  }
  return best;
}

}  // namespace hycoast::sph
