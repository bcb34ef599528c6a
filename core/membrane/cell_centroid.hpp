#pragma once
// Node mean of one cell, the reference point of the volume, stresslet and shape sums
// (reference::cell_centroid, the GPU observables). Host and device, fixed ascending order.
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::membrane {

// Arithmetic mean of the nn nodes x[0 .. nn) (fixed-order sum).
RBC_HD_INLINE Vec3 cell_centroid(const Vec3* x, int nn) {
  Vec3 s{};
  for (int i = 0; i < nn; ++i) s += x[i];
  return (1.0 / nn) * s;
}

}  // namespace rbc::membrane
