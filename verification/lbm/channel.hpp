#pragma once
// Test helpers: a wall-bounded channel run directly on the reference solver.
#include <cmath>
#include <random>
#include <vector>

#include "core/lbm/d3q19.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "reference/lbm_solver.hpp"

namespace rbc::test {

// Equilibrium state with velocity u_z(y) given per row.
inline std::vector<double> shear_state(const Grid& g, const std::vector<double>& uz_of_y) {
  std::vector<double> rho(g.nodes(), 1.0), u(3 * g.nodes(), 0.0);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) u[2 * g.nodes() + g.index(x, y, z)] = uz_of_y[y];
  return equilibrium_populations(g, rho, u);
}

// Random valid state: equilibrium at random rho ~ 1 +- 0.05, |u| <= 0.05, plus noise.
inline std::vector<double> random_state(const Grid& g, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  const std::size_t N = g.nodes();
  std::vector<double> rho(N), u(3 * N);
  for (std::size_t n = 0; n < N; ++n) {
    rho[n] = 1 + 0.05 * U(rng);
    for (int a = 0; a < 3; ++a) u[a * N + n] = 0.05 * U(rng);
  }
  auto f = equilibrium_populations(g, rho, u);
  for (double& v : f) v *= 1 + 0.01 * U(rng);
  return f;
}

// Mean z-velocity of row y.
inline double row_uz(const std::vector<double>& u, const Grid& g, int y) {
  double s = 0;
  for (int z = 0; z < g.nz; ++z)
    for (int x = 0; x < g.nx; ++x) s += u[2 * g.nodes() + g.index(x, y, z)];
  return s / (g.nx * g.nz);
}

// Steady force-driven channel between static walls (one column, ny rows), from rest: 40
// diffusive times, so the start-up (exp(-nu (pi/ny)^2 t)) is below e^-40. BGK unless c says TRT.
inline std::vector<double> poiseuille_profile(int ny, double tau, double g, const lbm::Collision& c = {}) {
  const Grid grid{1, ny, 1};
  reference::LbmSolver s(grid, tau);
  s.set_collision(c);
  s.set_populations(shear_state(grid, std::vector<double>(ny, 0.0)));
  s.set_uniform_force({0, 0, g});
  const double nu = (tau - 0.5) / 3;
  const int steps = static_cast<int>(40 / (nu * (M_PI / ny) * (M_PI / ny)));
  for (int n = 0; n < steps; ++n) s.step({0, 0});
  std::vector<double> rho, u;
  s.macroscopic(rho, u);
  std::vector<double> uz(ny);
  for (int y = 0; y < ny; ++y) uz[y] = row_uz(u, grid, y);
  return uz;
}

}  // namespace rbc::test
