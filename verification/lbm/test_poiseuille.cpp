// Force-driven Poiseuille flow between static walls. The exact steady solution of D3Q19 BGK
// with Guo forcing and half-way bounce-back is the continuum parabola plus a uniform slip
//   u_LBM - u_exact = g (16 tau^2 - 16 tau + 1) / (4 (2 tau - 1))  = g (16 Lambda - 3)/(24 nu),
// Lambda = (tau - 1/2)^2: zero at Lambda = 3/16 as in He et al. (1997), J. Stat. Phys. 87, 115,
// and Ginzburg & d'Humières (2003), PRE 68, 066614. Derived symbolically for this code's
// velocity set and forcing in docs/derivations/poiseuille_bounce_back.py.
#include <gtest/gtest.h>

#include <cmath>

#include "verification/lbm/channel.hpp"

using namespace rbc;

namespace {
double slip_theory(double tau, double g) { return g * (16 * tau * tau - 16 * tau + 1) / (4 * (2 * tau - 1)); }

}  // namespace

TEST(LbmPoiseuille, SlipMatchesTheTauDependentClosedForm) {
  const int ny = 10;
  const double g = 1e-6;
  for (double tau : {0.55, 0.8, 0.5 + std::sqrt(3.0 / 16.0), 1.0, 1.5, 2.5}) {
    const double nu = (tau - 0.5) / 3;
    const auto uz = test::poiseuille_profile(ny, tau, g);
    const double umax = g * ny * ny / (8 * nu);
    for (int y = 0; y < ny; ++y) {
      const double yy = (y + 0.5) - 0.5 * ny;
      const double exact = g / (2 * nu) * (0.25 * ny * ny - yy * yy);
      // e^-40 start-up residue (4e-18 umax) and round-off (~1e-13 umax) are below 1e-10 umax.
      EXPECT_NEAR(uz[y] - exact, slip_theory(tau, g), 1e-10 * umax) << "tau " << tau << " y " << y;
    }
  }
}

// At fixed tau the slip is O(g) while u_max = g ny^2/(8 nu): the relative error falls as
// ny^-2 (second order). Observed order from ny = 8, 16, 32.
TEST(LbmPoiseuille, SecondOrderConvergence) {
  const double tau = 1.0;
  std::vector<double> err;
  for (int ny : {8, 16, 32}) {
    const double g = 1e-4 / (ny * ny);  // keep u_max (and the Mach number) fixed
    const double nu = (tau - 0.5) / 3;
    const auto uz = test::poiseuille_profile(ny, tau, g);
    double e = 0, umax = g * ny * ny / (8 * nu);
    for (int y = 0; y < ny; ++y) {
      const double yy = (y + 0.5) - 0.5 * ny;
      e = std::max(e, std::fabs(uz[y] - g / (2 * nu) * (0.25 * ny * ny - yy * yy)));
    }
    err.push_back(e / umax);
  }
  for (std::size_t k = 1; k < err.size(); ++k) {
    const double order = std::log2(err[k - 1] / err[k]);
    std::printf("  Poiseuille tau=1: ny %d -> %d  error %.3e -> %.3e  order %.3f\n", 8 << (k - 1), 8 << k, err[k - 1],
                err[k], order);
    EXPECT_NEAR(order, 2.0, 0.02);  // exact slip is O(1)/ny^2: order 2 up to round-off
  }
}
