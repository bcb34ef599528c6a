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

#include "core/lbm/host_fluid_solver.hpp"

namespace rbc::reference {

// The settings (tau, collision, force) and their setters: core/lbm/host_fluid_solver.hpp.
class LbmSolver final : public HostFluidSolver {
 public:
  explicit LbmSolver(const Grid& g, double tau0 = 1.0);
  std::string backend() const override { return "reference"; }
  void set_populations(const std::vector<double>& f) override;
  void get_populations(std::vector<double>& f) const override;
  void set_rest_state() override;
  void step(const WallSpeeds& walls) override;

 private:
  const double* populations() const override { return f_.data(); }
  void pull(int x, int y, int z, const WallSpeeds& walls, double f[19]) const;
  void collide(double f[19], std::size_t n) const;
  WallExchange wall_exchange(const WallSpeeds& walls) const;

  std::vector<double> f_, f_next_;  // post-collision populations, f[i * N + n]
};

}  // namespace rbc::reference
