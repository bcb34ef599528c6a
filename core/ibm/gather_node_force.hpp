#pragma once
// Spreading as a gather (eq. delta_f, f(x_n) = sum_m F_m D(x_n - X_m)): the force on one lattice
// node from its contributions, given as stencil slots s = 64 m + k in ascending order, with the
// weights D[s] and the marker forces F[m]. One fixed summation order on both backends
// (reference/ibm_spreading.cpp, gpu/ibm_kernels.cuh), so the field agrees bit for bit.
#include <cstddef>

#include "core/ibm/marker_stencil.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

// One contribution D F_m added to a node's force (eq. delta_f).
RBC_HD_INLINE void add_contribution(double D, Vec3 Fm, double& fx, double& fy, double& fz) {
  fx += D * Fm.x;
  fy += D * Fm.y;
  fz += D * Fm.z;
}

template <class Slot>
RBC_HD_INLINE Vec3 gather_node_force(const Slot* slots, std::size_t begin, std::size_t end, const double* D,
                                     const Vec3* F) {
  double fx = 0, fy = 0, fz = 0;
  for (std::size_t j = begin; j < end; ++j) {
    const Slot s = slots[j];
    add_contribution(D[s], F[s / kStencilNodes], fx, fy, fz);
  }
  return {fx, fy, fz};
}

}  // namespace rbc::ibm
