#pragma once
// Spreading as a gather (eq. delta_f, f(x_n) = sum_m F_m D(x_n - X_m)): the force on one lattice
// node from its contributions, given as stencil slots s = 64 m + k, with the weights D[s] and
// the marker forces F[m]. The sum is in fixed point (core/ibm/fixed_point_force.hpp), so it
// does not depend on the order of the slots; the fast CPU gather (cpu/gather_spreading.cpp) and
// the GPU's sorted gather (gpu/ibm_kernels.cuh) both call it.
#include <cstddef>

#include "core/ibm/fixed_point_force.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

template <class Slot>
RBC_HD_INLINE Vec3 gather_node_force(const Slot* slots, std::size_t begin, std::size_t end, const double* D,
                                     const Vec3* F, const FixedScale& scale) {
  FixedForce acc;
  for (std::size_t j = begin; j < end; ++j) {
    const Slot s = slots[j];
    add_fixed(acc, quantized_contribution(D[s], F[s / kStencilNodes], scale));
  }
  return dequantize(acc, scale);
}

}  // namespace rbc::ibm
