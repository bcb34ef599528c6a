#pragma once
// The collision operator a scene chooses (fluid.collision, docs/method/01-lattice-boltzmann.md):
// BGK, the paper's (core/lbm/bgk_collision.hpp), or TRT (core/lbm/trt_collision.hpp) with its
// magic parameter Lambda. Both backends call collide<kForce, kTrt> below, with kTrt fixed per
// launch or per row, so neither pays a branch per node.
#include "core/lbm/bgk_collision.hpp"
#include "core/lbm/collision_model.hpp"
#include "core/lbm/trt_collision.hpp"

namespace rbc::lbm {

template <bool kForce, bool kTrt, class T>
RBC_HD_INLINE NodeMoments<T> collide(T f[d3q19::Q], T tau, double Lambda, T Fx, T Fy, T Fz) {
  if constexpr (kTrt)
    return collide_trt<kForce>(f, tau, Lambda, Fx, Fy, Fz);
  else
    return collide_bgk<kForce>(f, tau, Fx, Fy, Fz);
}

}  // namespace rbc::lbm
