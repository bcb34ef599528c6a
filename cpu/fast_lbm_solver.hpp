#pragma once
// The fast CPU lattice-Boltzmann solver, DERIVED from the reference (reference/lbm_solver.hpp):
// the same arithmetic on the same core/ functions in the same order, so the same bits
// (verification/cpu/test_fast_lbm.cpp), laid out for speed: rows streamed into buffers with
// software prefetch, the collision on SIMD packs of 4 nodes in two target clones
// (cpu/row_collision.cpp), non-temporal stores, cache-line-aligned lattices. x86-64 only.
// docs/performance.md measures it; docs/method/01-lattice-boltzmann.md explains the method.
#include <vector>

#include "core/lbm/fluid_solver.hpp"
#include "cpu/cache_line_allocator.hpp"

namespace rbc::cpu {

class FastLbmSolver final : public FluidSolver {
 public:
  explicit FastLbmSolver(const Grid& g, double tau0 = 1.0);

  std::string backend() const override { return "cpu"; }
  const Grid& grid() const override { return g_; }

  void set_uniform_tau(double tau0) override;
  void set_tau_field(const std::vector<double>& tau) override;
  void set_collision(const lbm::Collision& c) override { collision_ = c; }
  void set_no_force() override;
  void set_uniform_force(Vec3 F) override;
  void set_force_field(const std::vector<double>& F) override;

  void set_populations(const std::vector<double>& f) override;
  void get_populations(std::vector<double>& f) const override;

  void step(const WallSpeeds& walls) override;
  WallExchange last_wall_exchange() const override { return exchange_; }

  void macroscopic(std::vector<double>& rho, std::vector<double>& u) const override;
  void expect_macroscopic_every_step(bool on) override;

 private:
  template <bool kForce>
  void stream_collide_row(int y, int z, const WallSpeeds& walls, double* fin);

  Grid g_;
  std::size_t N_;
  std::vector<double, CacheLineAllocator<double>> f_, f_next_;  // post-collision populations, SoA
  double tau0_;
  std::vector<double> tau_;         // empty: uniform tau0_
  lbm::Collision collision_;
  ForceMode force_mode_ = ForceMode::none;
  Vec3 F_uniform_;
  std::vector<double> F_;           // SoA force field when force_mode_ == field
  std::vector<Vec3> row_exchange_;  // per wall row (z, wall): momentum given to the fluid
  bool fuse_macroscopic_ = false;   // step() also writes rho_, u_ (expect_macroscopic_every_step)
  bool macroscopic_fresh_ = false;  // rho_, u_ belong to the current populations and force
  std::vector<double> rho_, u_;
  WallExchange exchange_;
};

}  // namespace rbc::cpu
