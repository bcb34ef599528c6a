#pragma once
// Node mean of one cell, the reference point of the volume, stresslet and shape sums
// (reference::cell_centroid, the GPU observables). Host and device, in the per-cell sum order
// of core/lane_sum.hpp.
#include "core/lane_sum.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::membrane {

// Arithmetic mean of the nn nodes x[0 .. nn).
RBC_HD_INLINE Vec3 cell_centroid(const Vec3* x, int nn) {
  return (1.0 / nn) * lane_sum<Vec3>(nn, [x](int i) { return x[i]; });
}

}  // namespace rbc::membrane
