#pragma once
// Reference lattice-Boltzmann solver (OpenMP): D3Q19 BGK or TRT + Guo forcing, per-node tau,
// periodic x and z, moving-wall bounce-back at y = +-H/2. Two lattices (f, f_next), pull
// streaming: each node gathers its 19 incoming populations, then collides (core/lbm/).
// The result does not depend on the thread count: every node is computed independently and
// the wall-exchange sums run in a fixed order (docs/method/01-lattice-boltzmann.md).
#include <vector>

#include "core/lbm/fluid_solver.hpp"
#include "reference/cache_line_allocator.hpp"

namespace rbc::reference {

class LbmSolver final : public FluidSolver {
 public:
  explicit LbmSolver(const Grid& g, double tau0 = 1.0);

  std::string backend() const override { return "reference"; }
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

}  // namespace rbc::reference
