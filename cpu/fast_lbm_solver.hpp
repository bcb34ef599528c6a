#pragma once
// The fast CPU lattice-Boltzmann solver, DERIVED from the reference (reference/lbm_solver.hpp):
// the same arithmetic on the same core/ functions in the same order, so the same bits
// (verification/cpu/test_fast_lbm.cpp), laid out for speed: rows streamed into buffers with
// software prefetch, the collision on SIMD packs of 4 nodes in two target clones
// (cpu/row_collision.cpp), non-temporal stores, cache-line-aligned lattices. x86-64 only.
// docs/performance.md measures it; docs/method/01-lattice-boltzmann.md explains the method.
#include <vector>

#include "core/lbm/host_fluid_solver.hpp"
#include "cpu/cache_line_allocator.hpp"

namespace rbc::cpu {

// The settings and their setters are the reference's (core/lbm/host_fluid_solver.hpp).
class FastLbmSolver final : public HostFluidSolver {
 public:
  explicit FastLbmSolver(const Grid& g, double tau0 = 1.0);
  std::string backend() const override { return "cpu"; }

  void set_populations(const std::vector<double>& f) override;
  void get_populations(std::vector<double>& f) const override;
  void set_rest_state() override;

  void step(const WallSpeeds& walls) override;

 private:
  const double* populations() const override { return f_.data(); }
  template <bool kForce>
  void stream_collide_row(int y, int z, const WallSpeeds& walls, double* fin);

  std::vector<double, CacheLineAllocator<double>> f_, f_next_;  // post-collision populations, SoA
  std::vector<Vec3> row_exchange_;  // per wall row (z, wall): momentum given to the fluid
};

}  // namespace rbc::cpu
