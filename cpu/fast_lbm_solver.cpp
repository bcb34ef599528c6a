#include "cpu/fast_lbm_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>

#include "core/lbm/bgk_collision.hpp"
#include "core/lbm/d3q19.hpp"
#include "core/lbm/moving_wall.hpp"
#include "core/lbm/wall_exchange.hpp"
#include "cpu/row_collision.hpp"
#include "cpu/simd_pack.hpp"

namespace rbc::cpu {

using namespace rbc::d3q19;

FastLbmSolver::FastLbmSolver(const Grid& g, double tau0)
    : HostFluidSolver(g, tau0), f_(Q * g.nodes()), f_next_(Q * g.nodes()),
      row_exchange_(2 * static_cast<std::size_t>(g.nz)) {
  fill_rest_populations(N_, f_.data());  // fluid at rest
}

void FastLbmSolver::set_populations(const std::vector<double>& f) {
  if (f.size() != Q * N_) throw std::invalid_argument("population array size != 19*nodes");
  macroscopic_fresh_ = false;
  f_.assign(f.begin(), f.end());
}
void FastLbmSolver::get_populations(std::vector<double>& f) const { f.assign(f_.begin(), f_.end()); }
void FastLbmSolver::set_rest_state() {
  macroscopic_fresh_ = false;
  fill_rest_populations(N_, f_.data());
}

// Software prefetch distance in rows: the upstream rows of the row two ahead are requested
// while this one is streamed (19 read streams are more than the hardware prefetcher follows).
// A prefetch is a hint and never faults, also past the end of the array.
constexpr int kPrefetchRows = 2;

// Pull (f_i(x) <- f*_i(x - c_i)): directions with c_ix = 0 are read in place from the upstream
// row; shifted (periodic in x) and wall-bounced directions go through the row buffer fin.
// Then collide the row (cpu/row_collision.cpp).
template <bool kForce>
void FastLbmSolver::stream_collide_row(int y, int z, const WallSpeeds& walls, double* fin) {
  const int nx = g_.nx, ny = g_.ny, nz = g_.nz;
  const std::size_t row = g_.index(0, y, z);
  RowCollision r{};
  for (int i = 0; i < Q; ++i) {
    double* dst = fin + static_cast<std::size_t>(i) * nx;
    r.fin[i] = dst;
    const int ys = y - c(i, 1);
    if (ys < 0 || ys >= ny) {  // upstream node beyond a wall: moving-wall bounce-back
      const double uw = ys >= ny ? walls.top : walls.bottom;
      const double* fo = &f_[opp(i) * N_ + row];
      for (int x = 0; x < nx; ++x) dst[x] = lbm::bounce_back_moving(i, fo[x], 0.0, 0.0, uw);
      continue;
    }
    const int zs = (z - c(i, 2) + nz) % nz;
    const double* src = &f_[i * N_ + g_.index(0, ys, zs)];
    for (int k = 0; k < nx; k += 8) __builtin_prefetch(src + kPrefetchRows * nx + k);
    const int cx = c(i, 0);
    if (cx == 0) {  // no shift: the collision reads the upstream row in place
      r.fin[i] = src;
    } else if (cx == 1) {  // x - 1, periodic
      dst[0] = src[nx - 1];
      std::copy(src, src + nx - 1, dst + 1);
    } else {               // x + 1, periodic
      std::copy(src + 1, src + nx, dst);
      dst[nx - 1] = src[0];
    }
  }
  // Uniform tau and force come from row buffers, so every node reads its tau and F the same way.
  double* tau_buf = fin + static_cast<std::size_t>(Q) * nx;  // row buffers after the 19 rows
  double* F_buf = tau_buf + nx;
  const double* tau_row = tau_buf;
  if (tau_.empty())
    std::fill(tau_buf, tau_buf + nx, tau0_);
  else
    tau_row = tau_.data() + row;
  const double *Fx_row = F_buf, *Fy_row = F_buf + nx, *Fz_row = F_buf + 2 * nx;
  if (kForce && force_mode_ == ForceMode::field) {
    Fx_row = F_.data() + row;
    Fy_row = F_.data() + N_ + row;
    Fz_row = F_.data() + 2 * N_ + row;
  } else if (kForce) {
    std::fill(F_buf, F_buf + nx, F_uniform_.x);
    std::fill(F_buf + nx, F_buf + 2 * nx, F_uniform_.y);
    std::fill(F_buf + 2 * nx, F_buf + 3 * nx, F_uniform_.z);
  }
  r.fout = F_buf + 3 * nx;
  r.nx = nx;
  r.tau = tau_row;
  r.Fx = Fx_row;
  r.Fy = Fy_row;
  r.Fz = Fz_row;
  r.out = f_next_.data() + row;
  r.N = N_;
  r.trt = collision_.trt();
  r.Lambda = collision_.Lambda;
  if (fuse_macroscopic_) {
    r.rho = rho_.data() + row;
    r.ux = u_.data() + row;
    r.uy = u_.data() + N_ + row;
    r.uz = u_.data() + 2 * N_ + row;
  }
  collide_row(r, kForce);
}

void FastLbmSolver::step(const WallSpeeds& walls) {
  const int nx = g_.nx, ny = g_.ny, nz = g_.nz;
  // Momentum exchange of this step's wall links, one partial per wall row, summed below in a
  // fixed order, so the threads that computed the partials do not matter.
#pragma omp parallel for schedule(static) if (g_.nodes() >= 4096)
  for (int z = 0; z < nz; ++z) {
    for (int wall = 0; wall < 2; ++wall) {
      const int y = wall == 0 ? ny - 1 : 0;
      const int dir = wall == 0 ? +1 : -1;
      const double uw = wall == 0 ? walls.top : walls.bottom;
      Vec3 acc;
      for (int x = 0; x < nx; ++x) {
        double fp[Q];
        const std::size_t n = g_.index(x, y, z);
        for (int i = 0; i < Q; ++i) fp[i] = f_[i * N_ + n];
        const lbm::Momentum m = lbm::wall_link_momentum(fp, dir, 0.0, 0.0, uw);
        acc += Vec3{m.x, m.y, m.z};
      }
      row_exchange_[2 * static_cast<std::size_t>(z) + wall] = acc;
    }
  }
  exchange_ = lbm::sum_wall_rows(row_exchange_);

  const bool force = force_mode_ != ForceMode::none;
#pragma omp parallel if (g_.nodes() >= 4096)
  {
    std::vector<double> fin(static_cast<std::size_t>(2 * Q + 4) * nx);  // 19 in + tau + F + 19 out
#pragma omp for schedule(static)
    for (int r = 0; r < ny * nz; ++r) {
      const int y = r % ny, z = r / ny;
      if (force)
        stream_collide_row<true>(y, z, walls, fin.data());
      else
        stream_collide_row<false>(y, z, walls, fin.data());
    }
    stream_fence();  // each thread orders its non-temporal stores before the region's barrier
  }
  f_.swap(f_next_);
  macroscopic_fresh_ = fuse_macroscopic_;
}

}  // namespace rbc::cpu
