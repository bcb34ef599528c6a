#pragma once
// Collision of one lattice row (nodes x = 0..nx-1 of a (y, z) row) after streaming: calls the
// core BGK or TRT collision with Guo forcing on packs of 4 nodes and on the tail one by one. Compiled twice
// (GCC target_clones: AVX-512 x86-64-v4 and baseline x86-64) and chosen at run time; both clones execute
// the same IEEE operations in the same order (no FMA contraction), so the bits do not depend
// on which one runs (verification/cpu/test_simd_pack.cpp).
#include <cstddef>

namespace rbc::cpu {

struct RowCollision {
  const double* fin[19];  // streamed populations of direction i: fin[i][x], x = 0..nx-1
  double* fout;           // 19 * nx buffer for the collided row (cached), fout[i * nx + x]
  int nx;
  const double* tau;                // nx relaxation times
  const double *Fx, *Fy, *Fz;       // nx force components (used when force = true)
  double* out;                      // f_next + row offset; population i at out[i * N + x],
                                    // written from fout with whole-row non-temporal stores
  std::size_t N;                    // nodes of the lattice (SoA stride)
  bool trt;                         // TRT (core/lbm/trt_collision.hpp) instead of BGK
  double Lambda;                    // TRT's magic parameter
  // Optional (null: skipped): rho and u of the collided row, nx each, from
  // lbm::moments_post_collision, the function FluidSolver::macroscopic uses (same bits).
  double *rho, *ux, *uy, *uz;
};

void collide_row(const RowCollision& r, bool force);

}  // namespace rbc::cpu
