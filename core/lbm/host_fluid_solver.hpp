#pragma once
// What the two host lattice-Boltzmann solvers keep besides their populations, with
// FluidSolver's setters written once: the relaxation times (uniform tau0 or a per-node field,
// docs/method/04-viscosity-contrast.md), the collision (BGK or TRT), the body force (none,
// uniform, or a per-node field for Guo forcing) and the macroscopic fields that a step can fill
// on the way (expect_macroscopic_every_step). The reference (reference/lbm_solver.hpp) and the
// fast CPU backend (cpu/fast_lbm_solver.hpp) derive from it; each owns its populations.
#include <cstddef>
#include <vector>

#include "core/lbm/fluid_solver.hpp"

namespace rbc {

class HostFluidSolver : public FluidSolver {
 public:
  const Grid& grid() const override { return g_; }
  void set_uniform_tau(double tau0) override;
  void set_tau_field(const std::vector<double>& tau) override;
  void set_collision(const lbm::Collision& c) override { collision_ = c; }
  void set_no_force() override;
  void set_uniform_force(Vec3 F) override;
  void set_force_field(const std::vector<double>& F) override;
  WallExchange last_wall_exchange() const override { return exchange_; }
  void expect_macroscopic_every_step(bool on) override;
  // rho and u at the current time from the stored f*: rho u = sum c_i f*_i - F/2
  // (lbm::moments_post_collision), or the fields the last step filled.
  void macroscopic(std::vector<double>& rho, std::vector<double>& u) const override;

 protected:
  HostFluidSolver(const Grid& g, double tau0) : g_(g), N_(g.nodes()), tau0_(tau0) {}
  virtual const double* populations() const = 0;  // f*[i * N + n], the current state
  Vec3 force_at(std::size_t n) const {  // the body force on node n
    if (force_mode_ == ForceMode::uniform) return F_uniform_;
    if (force_mode_ == ForceMode::field) return {F_[n], F_[N_ + n], F_[2 * N_ + n]};
    return {0, 0, 0};
  }

  Grid g_;
  std::size_t N_;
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

}  // namespace rbc
