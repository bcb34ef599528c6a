#include "core/lbm/host_fluid_solver.hpp"

#include <stdexcept>

#include "core/lbm/d3q19.hpp"
#include "core/lbm/bgk_collision.hpp"

namespace rbc {

void HostFluidSolver::expect_macroscopic_every_step(bool on) {
  fuse_macroscopic_ = on;
  macroscopic_fresh_ = false;
  rho_.assign(on ? N_ : 0, 0.0);
  u_.assign(on ? 3 * N_ : 0, 0.0);
}
void HostFluidSolver::set_uniform_tau(double tau0) {
  tau0_ = tau0;
  tau_.clear();
}
void HostFluidSolver::set_tau_field(const std::vector<double>& tau) {
  if (tau.size() != N_) throw std::invalid_argument("tau field size != nodes");
  tau_ = tau;
}
void HostFluidSolver::set_no_force() {
  macroscopic_fresh_ = false;
  force_mode_ = ForceMode::none;
  F_.clear();
}
void HostFluidSolver::set_uniform_force(Vec3 F) {
  macroscopic_fresh_ = false;
  force_mode_ = ForceMode::uniform;
  F_uniform_ = F;
  F_.clear();
}
void HostFluidSolver::set_force_field(const std::vector<double>& F) {
  if (F.size() != 3 * N_) throw std::invalid_argument("force field size != 3*nodes");
  macroscopic_fresh_ = false;
  force_mode_ = ForceMode::field;
  F_ = F;
}

void HostFluidSolver::macroscopic(std::vector<double>& rho, std::vector<double>& u) const {
  if (macroscopic_fresh_) {
    rho = rho_;
    u = u_;
    return;
  }
  constexpr int Q = d3q19::Q;
  const double* f_all = populations();
  rho.assign(N_, 0.0);
  u.assign(3 * N_, 0.0);
#pragma omp parallel for schedule(static) if (N_ >= 4096)
  for (std::size_t n = 0; n < N_; ++n) {
    double f[Q];
    for (int i = 0; i < Q; ++i) f[i] = f_all[i * N_ + n];
    const Vec3 F = force_at(n);
    const auto m = lbm::moments_post_collision<double>(f, F.x, F.y, F.z);
    rho[n] = m.rho;
    u[n] = m.ux, u[N_ + n] = m.uy, u[2 * N_ + n] = m.uz;
  }
}

}  // namespace rbc
