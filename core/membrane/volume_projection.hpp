#pragma once
// The volume projection's Newton iteration (Freund 2007; core/membrane/volume_constraint.hpp),
// one cell at a time: x = x_start + s d, d = dV/dx at the start, and s solves V(s) = V0 by
//   s <- s - (V - V0) / (dV/ds),   dV/ds = sum_i g_i . d_i,   g = dV/dx at x_start + s d,
// until |V/V0 - 1| <= kVolumeTolerance or kVolumeMaxNewton steps. The loop test, the step and
// the constants are written once here for the reference's host loop
// (reference/membrane_volume.cpp) and the GPU's one-block-per-cell kernel (gpu/gpu_membrane.cu).
#include <cmath>

#include "core/platform.hpp"

namespace rbc::membrane {

// Relative volume tolerance: a few ulp above the round-off of V (a sum over ~10^3-10^4 elements).
inline constexpr double kVolumeTolerance = 1e-14;
// Newton converges quadratically from |V/V0 - 1| ~ 1e-6 per step; 20 is a guard, not a budget.
inline constexpr int kVolumeMaxNewton = 20;

RBC_HD_INLINE bool volume_projection_continues(double V, double V0, double rel_tol, int iterations, int max_iter) {
  using std::fabs;
  return fabs(V / V0 - 1.0) > rel_tol && iterations < max_iter;
}

RBC_HD_INLINE double volume_newton_step(double s, double V, double V0, double dVds) { return s - (V - V0) / dVds; }

}  // namespace rbc::membrane
