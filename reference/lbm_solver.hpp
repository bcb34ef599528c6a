#pragma once
// The reference lattice-Boltzmann solver: D3Q19, BGK or TRT with Guo forcing
// (core/lbm/collision.hpp), per-node tau, periodic x and z, moving-wall half-way bounce-back at
// y = +-H/2 (paper sec. II.B; docs/method/01-lattice-boltzmann.md). The state is the
// post-collision populations f*; one step pulls each node's 19 incoming populations from its
// upstream neighbours and collides them, node by node, in plain loops. OpenMP over the nodes:
// every node is computed on its own and the wall sums run in a fixed order, so the result does
// not depend on the thread count. The fast CPU backend (cpu/fast_lbm_solver.hpp) is derived
// from this one and gives the same bits.
#include <vector>

#include "core/lbm/fluid_solver.hpp"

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
  void pull(int x, int y, int z, const WallSpeeds& walls, double f[19]) const;
  void collide(double f[19], std::size_t n) const;
  Vec3 force_at(std::size_t n) const;
  WallExchange wall_exchange(const WallSpeeds& walls) const;

  Grid g_;
  std::size_t N_;
  std::vector<double> f_, f_next_;  // post-collision populations, f[i * N + n]
  double tau0_;
  std::vector<double> tau_;         // empty: uniform tau0_
  lbm::Collision collision_;
  ForceMode force_mode_ = ForceMode::none;
  Vec3 F_uniform_;
  std::vector<double> F_;           // SoA force field when force_mode_ == field
  bool fuse_macroscopic_ = false;   // step() also writes rho_, u_ (expect_macroscopic_every_step)
  bool macroscopic_fresh_ = false;  // rho_, u_ belong to the current populations and force
  std::vector<double> rho_, u_;
  WallExchange exchange_;
};

}  // namespace rbc::reference
