#include "core/lbm/fluid_solver.hpp"

#include <algorithm>

#include "core/lbm/equilibrium.hpp"

namespace rbc {

void fill_rest_populations(std::size_t N, double* f) {
  for (int i = 0; i < d3q19::Q; ++i) std::fill(f + i * N, f + (i + 1) * N, lbm::equilibrium(i, 1.0, 0.0, 0.0, 0.0));
}

void FluidSolver::set_rest_state() {
  const Grid& g = grid();
  std::vector<double> rho(g.nodes(), 1.0), u(3 * g.nodes(), 0.0);
  set_populations(equilibrium_populations(g, rho, u));
}

std::vector<double> equilibrium_populations(const Grid& g, const std::vector<double>& rho,
                                            const std::vector<double>& u) {
  const std::size_t N = g.nodes();
  std::vector<double> f(d3q19::Q * N);
  for (std::size_t n = 0; n < N; ++n)
    for (int i = 0; i < d3q19::Q; ++i)
      f[i * N + n] = lbm::equilibrium(i, rho[n], u[n], u[N + n], u[2 * N + n]);
  return f;
}

}  // namespace rbc
