#include "reference/lbm_solver.hpp"

#include <stdexcept>

#include "core/lbm/collision.hpp"
#include "core/lbm/d3q19.hpp"
#include "core/lbm/moving_wall.hpp"
#include "core/lbm/wall_exchange.hpp"

namespace rbc::reference {

using namespace rbc::d3q19;

LbmSolver::LbmSolver(const Grid& g, double tau0) : HostFluidSolver(g, tau0), f_(Q * N_), f_next_(Q * N_) {
  fill_rest_populations(N_, f_.data());  // fluid at rest
}

// ---- one step: walls, then stream and collide every node ------------------------------------

// Ladd momentum exchange of this step's wall links (core/lbm/moving_wall.hpp), one partial sum
// per wall row in ascending x, the rows summed in a fixed order (core/lbm/wall_exchange.hpp).
WallExchange LbmSolver::wall_exchange(const WallSpeeds& walls) const {
  std::vector<Vec3> rows(2 * static_cast<std::size_t>(g_.nz));
  for (int z = 0; z < g_.nz; ++z)
    for (int wall = 0; wall < 2; ++wall) {
      const int y = wall == 0 ? g_.ny - 1 : 0, dir = wall == 0 ? +1 : -1;
      const double uw = wall == 0 ? walls.top : walls.bottom;
      for (int x = 0; x < g_.nx; ++x) {
        double f[Q];
        for (int i = 0; i < Q; ++i) f[i] = f_[i * N_ + g_.index(x, y, z)];
        const lbm::Momentum m = lbm::wall_link_momentum(f, dir, 0.0, 0.0, uw);
        rows[2 * static_cast<std::size_t>(z) + wall] += Vec3{m.x, m.y, m.z};
      }
    }
  return lbm::sum_wall_rows(rows);
}

// A coordinate one step beyond the box wraps to the other side (x and z are periodic).
inline int periodic(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }

// Streaming (pull): f_i(x, t+1) = f*_i(x - c_i, t), periodic in x and z; a population whose
// upstream node lies beyond a wall is the bounced-back one, with the wall's momentum.
void LbmSolver::pull(int x, int y, int z, const WallSpeeds& walls, double f[Q]) const {
  for (int i = 0; i < Q; ++i) {
    const int ys = y - c(i, 1);
    if (ys < 0 || ys >= g_.ny) {
      const double uw = ys >= g_.ny ? walls.top : walls.bottom;
      f[i] = lbm::bounce_back_moving(i, f_[opp(i) * N_ + g_.index(x, y, z)], 0.0, 0.0, uw);
    } else {
      f[i] = f_[i * N_ + g_.index(periodic(x - c(i, 0), g_.nx), ys, periodic(z - c(i, 2), g_.nz))];
    }
  }
}

// Collision with Guo forcing (paper eq. LB), BGK or TRT: core/lbm/collision.hpp.
void LbmSolver::collide(double f[Q], std::size_t n) const {
  const double tau = tau_.empty() ? tau0_ : tau_[n];
  const double L = collision_.Lambda;
  const Vec3 F = force_at(n);
  const bool force = force_mode_ != ForceMode::none, trt = collision_.trt();
  if (force && trt) lbm::collide<true, true>(f, tau, L, F.x, F.y, F.z);
  if (force && !trt) lbm::collide<true, false>(f, tau, L, F.x, F.y, F.z);
  if (!force && trt) lbm::collide<false, true>(f, tau, L, 0.0, 0.0, 0.0);
  if (!force && !trt) lbm::collide<false, false>(f, tau, L, 0.0, 0.0, 0.0);
}

void LbmSolver::step(const WallSpeeds& walls) {
  exchange_ = wall_exchange(walls);
#pragma omp parallel for collapse(2) schedule(static) if (N_ >= 4096)
  for (int z = 0; z < g_.nz; ++z)
    for (int y = 0; y < g_.ny; ++y)
      for (int x = 0; x < g_.nx; ++x) {
        const std::size_t n = g_.index(x, y, z);
        double f[Q];
        pull(x, y, z, walls, f);
        collide(f, n);
        for (int i = 0; i < Q; ++i) f_next_[i * N_ + n] = f[i];
        if (fuse_macroscopic_) {  // the fields macroscopic() returns, while f* is at hand
          const Vec3 F = force_at(n);
          const auto m = lbm::moments_post_collision<double>(f, F.x, F.y, F.z);
          rho_[n] = m.rho;
          u_[n] = m.ux, u_[N_ + n] = m.uy, u_[2 * N_ + n] = m.uz;
        }
      }
  f_.swap(f_next_);
  macroscopic_fresh_ = fuse_macroscopic_;
}

// ---- state (the settings: core/lbm/host_fluid_solver.cpp) ---------------------------------------------------------------------

void LbmSolver::set_populations(const std::vector<double>& f) {
  if (f.size() != Q * N_) throw std::invalid_argument("population array size != 19*nodes");
  macroscopic_fresh_ = false;
  f_ = f;
}
void LbmSolver::get_populations(std::vector<double>& f) const { f = f_; }
void LbmSolver::set_rest_state() {
  macroscopic_fresh_ = false;
  fill_rest_populations(N_, f_.data());
}

}  // namespace rbc::reference
