#pragma once
// Retracted coupling points (scene key cells.retraction = r_d, in lattice spacings; decision 55).
// A regularised delta makes a closed surface act as if it were larger by about c = 0.5-0.65 dx
// (docs/accuracy.md sections 4 and 8). Breugem (2012, J. Comput. Phys. 231, 4469, sec. 2.3)
// moves a rigid particle's Lagrangian points inward by r_d so that the effective surface lies on
// the physical one. Here the membrane keeps its nodes X_m (the mechanics, the viscosity indicator
// and the observables' geometry use X); interpolation and spreading use
//   Y_m = X_m - r_d n_m,                        n_m: outward area-weighted nodal normal
//                                               (core/cells/observable_sums.hpp, NodalAreaNormal)
// and the node moves by its coupling point's displacement under the integrator Phi
// (core/ibm/node_update.hpp), with n_m frozen over the step:
//   X_m <- X_m + (Phi(Y_m) - Y_m).
// r_d = 0 is the paper's method: then the backends use X itself, and none of this runs.
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

RBC_HD_INLINE Vec3 coupling_point(Vec3 X, Vec3 n, double r_d) { return X - r_d * n; }

// X + (Y1 - Y0): the node carried by its coupling point's move from Y0 to Y1.
RBC_HD_INLINE Vec3 moved_with(Vec3 X, Vec3 Y0, Vec3 Y1) { return X + (Y1 - Y0); }

}  // namespace rbc::ibm
