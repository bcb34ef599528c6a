#pragma once
// Host check of IBM marker positions before a stage runs (both backends): the delta stencil
// must fit between the walls (ny >= 4), and a marker must be finite and at most one lattice
// spacing beyond a wall (|Y - ny/2| <= ny/2 + 1), where the single-reflection ghost rule of
// core/ibm/marker_stencil.hpp still holds.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/lbm/grid.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

// The marker test itself (host and device): finite (v - v == 0 fails for inf and NaN) and
// |Y - ny/2| <= ny/2 + 1.
RBC_HD_INLINE bool marker_in_channel(Vec3 p, int ny) {
  const double half = 0.5 * ny, limit = half + 1.0;
  return p.x - p.x == 0.0 && p.y - p.y == 0.0 && p.z - p.z == 0.0 && fabs(p.y - half) <= limit;
}

[[noreturn]] inline void throw_marker_outside(std::size_t m, double y, int ny) {
  throw std::domain_error("IBM marker " + std::to_string(m) + " at Y = " + std::to_string(y) +
                          " is not finite or lies more than one lattice spacing beyond a wall "
                          "(walls at Y = 0 and Y = " + std::to_string(ny) + ")");
}

// Throws std::invalid_argument if g.ny < 4, std::domain_error naming the first bad marker.
inline void check_markers_in_channel(const Grid& g, const std::vector<Vec3>& X) {
  if (g.ny < 4) throw std::invalid_argument("IBM needs ny >= 4 (the delta stencil is 4 nodes wide)");
  for (std::size_t m = 0; m < X.size(); ++m)
    if (!marker_in_channel(X[m], g.ny)) throw_marker_outside(m, X[m].y, g.ny);
}

}  // namespace rbc::ibm
