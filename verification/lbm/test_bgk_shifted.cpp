// BGK with Guo forcing on shifted populations g = f - w (core/lbm/bgk_shifted.hpp) against
// collide_bgk (core/lbm/bgk_collision.hpp), the form the reference uses: the same operator in
// double, and in float the digits of the deviation that FP32 storage keeps (docs/gpu.md,
// "Performance"; Lehmann et al. 2022, PRE 106, 015308, sec. II B).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/lbm/bgk_collision.hpp"
#include "core/lbm/bgk_shifted.hpp"
#include "core/lbm/d3q19.hpp"

using namespace rbc;
using namespace rbc::d3q19;

namespace {

// A state near rest, f_i = w_i (1 + eps r_i) with r_i in [-1, 1], and a force of eps^2 / 10.
struct State {
  double f[Q], F[3];
};
State random_state(std::mt19937& rng, double eps) {
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  State s{};
  for (int i = 0; i < Q; ++i) s.f[i] = w(i) * (1.0 + eps * r(rng));
  for (double& F : s.F) F = 0.1 * eps * eps * r(rng);
  return s;
}

constexpr double kTaus[] = {0.6, 1.0, 3.0};  // the paper's tau0 = 1, tau1 = 3 inside at lambda = 5

}  // namespace

// In double the two forms differ only in rounding: each output is a sum of ~20 terms no larger
// than w_0 = 1/3, so |g* - (f* - w)| <= 20 * 2^-53 / 3 ~ 7e-16; 2e-15 leaves a factor 3.
TEST(ShiftedBgk, DoubleIsCollideBgkOnTheDeviation) {
  std::mt19937 rng(11);
  double worst = 0;
  for (double tau : kTaus)
    for (int trial = 0; trial < 200; ++trial) {
      State s = random_state(rng, 1e-2);
      double g[Q];
      for (int i = 0; i < Q; ++i) g[i] = s.f[i] - w(i);
      const lbm::NodeMoments<double> m = lbm::collide_bgk<true>(s.f, tau, s.F[0], s.F[1], s.F[2]);
      const lbm::ShiftedMoments<double> ms = lbm::collide_bgk_shifted<true>(g, tau, s.F[0], s.F[1], s.F[2]);
      EXPECT_NEAR(ms.drho, m.rho - 1.0, 2e-15);
      EXPECT_NEAR(ms.ux, m.ux, 2e-15);
      EXPECT_NEAR(ms.uy, m.uy, 2e-15);
      EXPECT_NEAR(ms.uz, m.uz, 2e-15);
      for (int i = 0; i < Q; ++i) worst = std::max(worst, std::abs(g[i] - (s.f[i] - w(i))));
    }
  EXPECT_LT(worst, 2e-15);
}

// The rest state is a fixed point in any precision: g = 0 gives drho = 0, u = 0, g^eq = 0.
TEST(ShiftedBgk, RestStaysExactlyAtRestInFloat) {
  float g[Q] = {};
  const lbm::ShiftedMoments<float> m = lbm::collide_bgk_shifted<false>(g, 1.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_EQ(m.drho, 0.0f);
  EXPECT_EQ(m.ux, 0.0f);
  for (int i = 0; i < Q; ++i) EXPECT_EQ(g[i], 0.0f) << "direction " << i;
}

// In float, at the deviation of a sheared suspension (eps = 1e-3, docs/gpu.md "FP32 storage"),
// the error is a few float roundings of the deviation itself: each output is ~20 operations on
// terms no larger than max|g| (the equilibrium's and the source's parts are of its size), so
// |g*_float - g*_double| <= 20 * 2^-24 max|g| ~ 1.2e-6 max|g|; 64 * 2^-24 = 3.8e-6 leaves a
// factor 3. The unshifted form in float rounds f_i ~ w_i itself, 1/eps = 1000 times coarser,
// which is why the shift is needed: it must be at least 10 times worse here.
TEST(ShiftedBgk, FloatKeepsTheDigitsOfTheDeviation) {
  std::mt19937 rng(12);
  const double bound = 64.0 * std::ldexp(1.0, -24);
  double worst_shifted = 0, worst_unshifted = 0;
  for (double tau : kTaus)
    for (int trial = 0; trial < 200; ++trial) {
      const State s = random_state(rng, 1e-3);
      double gd[Q];
      float gf[Q], ff[Q];
      double scale = 0;
      for (int i = 0; i < Q; ++i) {
        gd[i] = s.f[i] - w(i);
        gf[i] = static_cast<float>(gd[i]);
        ff[i] = static_cast<float>(s.f[i]);
        scale = std::max(scale, std::abs(gd[i]));
      }
      const float Fx = static_cast<float>(s.F[0]), Fy = static_cast<float>(s.F[1]), Fz = static_cast<float>(s.F[2]);
      lbm::collide_bgk_shifted<true>(gd, tau, s.F[0], s.F[1], s.F[2]);
      lbm::collide_bgk_shifted<true>(gf, static_cast<float>(tau), Fx, Fy, Fz);
      lbm::collide_bgk<true>(ff, static_cast<float>(tau), Fx, Fy, Fz);
      for (int i = 0; i < Q; ++i) {
        worst_shifted = std::max(worst_shifted, std::abs(gf[i] - gd[i]) / scale);
        worst_unshifted = std::max(worst_unshifted, std::abs((static_cast<double>(ff[i]) - w(i)) - gd[i]) / scale);
      }
    }
  EXPECT_LT(worst_shifted, bound);
  EXPECT_GT(worst_unshifted, 10 * worst_shifted);
  std::printf("[shifted BGK] float error / max|g|: shifted %.2e, unshifted %.2e (bound %.2e)\n", worst_shifted,
              worst_unshifted, bound);
}
