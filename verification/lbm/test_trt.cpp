// The two-relaxation-time collision (core/lbm/trt_collision.hpp).
// - With Lambda = (tau - 1/2)^2, tau- = tau+ and TRT is BGK: equal to round-off.
// - Force-driven Poiseuille flow between half-way bounce-back walls: the steady TRT solution is
//   the parabola plus a uniform slip g (16 Lambda - 3)/(24 nu), a function of Lambda alone
//   (Ginzburg & d'Humieres 2003, PRE 68, 066614; d'Humieres & Ginzburg 2009, Comput. Math. Appl.
//   58, 823). BGK is the case Lambda = (tau - 1/2)^2 (test_poiseuille.cpp). At Lambda = 3/16 the
//   slip is zero at every tau: the wall sits half-way whatever the viscosity.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/lbm/collision.hpp"
#include "verification/lbm/channel.hpp"

using namespace rbc;

TEST(LbmTrt, EqualsBgkWhenTauMinusEqualsTauPlus) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0.01, 0.1), T(0.51, 3.0), G(-1e-3, 1e-3);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    double a[d3q19::Q], b[d3q19::Q];
    for (int i = 0; i < d3q19::Q; ++i) a[i] = b[i] = U(rng);
    const double tau = T(rng), Fx = G(rng), Fy = G(rng), Fz = G(rng);
    const double Lambda = (tau - 0.5) * (tau - 0.5);
    ASSERT_NEAR(lbm::trt_tau_minus(tau, Lambda), tau, 1e-15 * tau);
    lbm::collide_bgk<true, double>(a, tau, Fx, Fy, Fz);
    lbm::collide_trt<true, double>(b, tau, Lambda, Fx, Fy, Fz);
    for (int i = 0; i < d3q19::Q; ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
  }
  // Different operation order (f^+-, split source prefactors) on populations of O(0.1) with
  // relaxation factors up to 2: a few ULP of 0.1 (1.4e-17 each).
  std::printf("  TRT at tau- = tau+ against BGK: max |difference| = %.2e\n", worst);
  EXPECT_LT(worst, 1e-16);
}

// Sum f* = rho and sum c f* = sum c f + F for any Lambda (the moments TRT shares with BGK).
TEST(LbmTrt, ConservesMassAndAddsTheForceToTheMomentum) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> U(0.01, 0.1), T(0.51, 3.0), L(0.01, 2.0), G(-1e-3, 1e-3);
  for (int trial = 0; trial < 100; ++trial) {
    double f[d3q19::Q];
    for (double& v : f) v = U(rng);
    const double F[3] = {G(rng), G(rng), G(rng)};
    double m0 = 0, j0[3] = {0, 0, 0};
    for (int i = 0; i < d3q19::Q; ++i) {
      m0 += f[i];
      for (int a = 0; a < 3; ++a) j0[a] += d3q19::c(i, a) * f[i];
    }
    lbm::collide_trt<true, double>(f, T(rng), L(rng), F[0], F[1], F[2]);
    double m1 = 0, j1[3] = {0, 0, 0};
    for (int i = 0; i < d3q19::Q; ++i) {
      m1 += f[i];
      for (int a = 0; a < 3; ++a) j1[a] += d3q19::c(i, a) * f[i];
    }
    EXPECT_NEAR(m1, m0, 1e-15);  // 19 terms of O(0.1): round-off
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(j1[a] - j0[a], F[a], 1e-16);
  }
}


TEST(LbmTrt, PoiseuilleSlipDependsOnLambdaAloneAndVanishesAtThreeSixteenths) {
  const int ny = 10;
  const double g = 1e-6;
  for (double Lambda : {3.0 / 16.0, 1.0 / 12.0, 0.25})
    for (double tau : {0.6, 1.0, 2.5}) {
      const double nu = (tau - 0.5) / 3;
      const double umax = g * ny * ny / (8 * nu);
      const double slip = g * (16 * Lambda - 3) / (24 * nu);
      const auto uz = test::poiseuille_profile(ny, tau, g, {lbm::CollisionModel::trt, Lambda});
      for (int y = 0; y < ny; ++y) {
        const double yy = (y + 0.5) - 0.5 * ny;
        const double exact = g / (2 * nu) * (0.25 * ny * ny - yy * yy);
        // e^-40 start-up residue and round-off (~1e-13 umax), as in test_poiseuille.cpp.
        EXPECT_NEAR(uz[y] - exact, slip, 1e-10 * umax) << "Lambda " << Lambda << " tau " << tau << " y " << y;
      }
    }
}

// The same channel with a per-node tau field (viscosity contrast, Lambda fixed): two layers of
// different viscosity. At Lambda = 3/16 the walls stay half-way in each layer, and the profile is
// the exact piecewise parabola with the interface half-way between the last node of one layer
// and the first of the other. BGK at the same taus is not: its slip differs in each layer.
TEST(LbmTrt, TwoLayerPoiseuilleWithATauFieldIsExactAtThreeSixteenths) {
  for (bool trt : {true, false}) {
  const int ny = 12, h = 6;  // rows 0..5 at tau_a, rows 6..11 at tau_b; interface at y = 6
  const double tau_a = 0.8, tau_b = 2.0, g = 1e-6;
  const Grid grid{1, ny, 1};
  reference::LbmSolver s(grid, tau_a);
  if (trt) s.set_collision({lbm::CollisionModel::trt, 3.0 / 16.0});
  std::vector<double> tau(ny);
  for (int y = 0; y < ny; ++y) tau[y] = y < h ? tau_a : tau_b;
  s.set_tau_field(tau);
  s.set_populations(test::shear_state(grid, std::vector<double>(ny, 0.0)));
  s.set_uniform_force({0, 0, g});
  const double nu_a = (tau_a - 0.5) / 3, nu_b = (tau_b - 0.5) / 3;
  const int steps = static_cast<int>(60 / (nu_a * (M_PI / ny) * (M_PI / ny)));
  for (int n = 0; n < steps; ++n) s.step({0, 0});
  std::vector<double> rho, u;
  s.macroscopic(rho, u);
  // Continuum: walls at Y = 0 and Y = ny, interface at Y = h; nu u'' = -g in each layer,
  // u and nu u' continuous at h. u_a = A Y - g Y^2/(2 nu_a), u_b = B (ny - Y) - g (ny - Y)^2/(2 nu_b).
  const double L = ny, d = ny - h;
  // Continuity of u and of the stress nu u' at Y = h gives two linear equations for A, B.
  const double a11 = h, a12 = -d, r1 = g * h * h / (2 * nu_a) - g * d * d / (2 * nu_b);
  const double a21 = nu_a, a22 = nu_b, r2 = g * h + g * d;  // nu_a u_a'(h) = -nu_b u_b'(h) form
  const double det = a11 * a22 - a12 * a21;
  const double A = (r1 * a22 - a12 * r2) / det, B = (a11 * r2 - a21 * r1) / det;
  double umax = 0, worst = 0;
  for (int y = 0; y < ny; ++y) {
    const double Y = y + 0.5;
    const double exact = Y < h ? A * Y - g * Y * Y / (2 * nu_a) : B * (L - Y) - g * (L - Y) * (L - Y) / (2 * nu_b);
    umax = std::max(umax, std::fabs(exact));
    worst = std::max(worst, std::fabs(test::row_uz(u, grid, y) - exact));
  }
  std::printf("  two-layer Poiseuille, %s (tau %g | %g): max |u - exact| / u_max = %.3e\n", trt ? "TRT 3/16" : "BGK",
              tau_a, tau_b, worst / umax);
  if (trt)  // e^-60 start-up residue and round-off, as in test_poiseuille.cpp
    EXPECT_LT(worst, 1e-10 * umax) << "max |u - exact| = " << worst << ", u_max = " << umax;
  else      // BGK's slips g (16 (tau - 1/2)^2 - 3)/(24 nu), one per layer: a few per cent of u_max here
    EXPECT_GT(worst, 1e-3 * umax) << "BGK should show its tau-dependent slip";
  }
}
