#pragma once
// The force the membranes give the walls directly under the adjoint wall rule
// (core/ibm/marker_stencil.hpp: WallSpreading, docs/method/03-immersed-boundary.md, section 3.3):
//   F_wall = sum_m s(X_m) F_m,   s = wall_share (2 x the ghost rows' y weights),
// per wall, summed over the markers in ascending order on the host (both backends: the GPU
// computes the per-marker products on the device and sums them here). The run driver subtracts
// it from the fluid's momentum exchange, so the wall stress is that of the whole suspension.
#include <cstddef>
#include <string>
#include <vector>

#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

// The scene key cells.wall_spreading ("adjoint" or "mirror", checked by the schema).
inline WallSpreading wall_spreading_of(const std::string& key) {
  return key == "mirror" ? WallSpreading::mirror : WallSpreading::adjoint;
}

// One marker's force on the top and bottom walls.
struct MarkerWallForce {
  Vec3 top, bottom;
};
RBC_HD_INLINE MarkerWallForce marker_wall_force(Vec3 X, Vec3 F, int ny, WallSpreading rule,
                                                DeltaKernel kernel = DeltaKernel::cosine4) {
  const WallShare s = wall_share(X, ny, rule, kernel);
  return {s.top * F, s.bottom * F};
}

// Sum of per-marker wall forces in ascending marker order.
inline WallExchange sum_wall_forces(const std::vector<MarkerWallForce>& f) {
  WallExchange w{};
  for (const MarkerWallForce& m : f) {
    w.top += m.top;
    w.bottom += m.bottom;
  }
  return w;
}

inline WallExchange direct_wall_force(const std::vector<Vec3>& X, const std::vector<Vec3>& F, int ny,
                                      WallSpreading rule, DeltaKernel kernel = DeltaKernel::cosine4) {
  WallExchange w{};
  if (rule != WallSpreading::adjoint) return w;
  for (std::size_t m = 0; m < X.size(); ++m) {
    const MarkerWallForce f = marker_wall_force(X[m], F[m], ny, rule, kernel);
    w.top += f.top;
    w.bottom += f.bottom;
  }
  return w;
}

}  // namespace rbc::ibm
