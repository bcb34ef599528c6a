// Peskin's 4-point cosine delta (paper eq. delta_f): the project's own sin/cos polynomials
// against libm, the weights against a long-double evaluation, and the moment identities.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/ibm/delta_cosine4.hpp"
#include "verification/ibm/ibm_test_util.hpp"
#include "verification/ibm/stencil_sums.hpp"

using namespace rbc;
using test::kEps;
using test::ulp_distance;

// fdlibm's kernels are < 1 ulp from the exact value, and glibc's sin/cos are < 1 ulp too, so
// the two may differ by up to 2 ulp (same argument).
TEST(IbmTrig, KernelsWithinTwoUlpOfLibm) {
  double max_s = 0, max_c = 0;
  const int n = 200001;
  for (int i = 0; i < n; ++i) {
    const double x = -M_PI / 4 + (M_PI / 2) * i / (n - 1);
    max_s = std::fmax(max_s, ulp_distance(ibm::sin_pio4(x), std::sin(x)));
    max_c = std::fmax(max_c, ulp_distance(ibm::cos_pio4(x), std::cos(x)));
  }
  std::printf("[ibm] sin_pio4 vs std::sin: max %.0f ulp; cos_pio4 vs std::cos: max %.0f ulp\n", max_s, max_c);
  EXPECT_LE(max_s, 2);
  EXPECT_LE(max_c, 2);
}

// cos(pi t/4) on [-2, 2]. For |t| <= 1 both sides evaluate cos at the same rounded argument:
// 2 ulp as above. For |t| > 1 ours evaluates sin(pi (2-|t|)/4), a different rounded argument:
// the rounding of pi/4 * t (<= 1.1e-16 absolute, |sin| <= 1) plus both kernels' 1 ulp of
// |cos| <= 0.71 bound the difference by 2^-52 absolute.
TEST(IbmTrig, CosQuarterPiOverSupport) {
  double max_ulp = 0, max_abs = 0;
  const int n = 400001;
  for (int i = 0; i < n; ++i) {
    const double t = -2.0 + 4.0 * i / (n - 1);
    const double ours = ibm::cos_quarter_pi(t), ref = std::cos(ibm::kPio4 * t);
    if (std::fabs(t) <= 1) max_ulp = std::fmax(max_ulp, ulp_distance(ours, ref));
    else max_abs = std::fmax(max_abs, std::fabs(ours - ref));
  }
  std::printf("[ibm] cos_quarter_pi vs std::cos: |t|<=1 max %.0f ulp; 1<|t|<=2 max %.2e abs\n", max_ulp, max_abs);
  EXPECT_LE(max_ulp, 2);
  EXPECT_LE(max_abs, kEps);
}

// phi against 0.5 cos^2(pi r/4) in long double (64-bit mantissa, i.e. exact at double level).
// Budget, relative: argument pi/4 * |r| 1 ulp (product) + 0.35 ulp (pi/4 rounded), the kernel
// 1 ulp, squaring doubles that and adds 0.5 ulp: <= 5 ulp. Also against the paper's own form
// (1 + cos(pi r/2))/4 in double, whose absolute error is about eps/2: 2^-52 absolute.
TEST(IbmDelta, WeightMatchesPaperFormula) {
  double max_ulp = 0, max_abs = 0;
  const int n = 400001;
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int i = 0; i < n; ++i) {
    const double r = -2.0 + 4.0 * i / (n - 1);
    const double ours = ibm::phi_cosine4(r);
    // reference reduced like ours (2 - |r| is exact) so that it stays accurate near |r| = 2
    const long double a = std::fabs(r);
    const long double c = a <= 1 ? cosl(pi / 4 * a) : sinl(pi / 4 * (2 - a));
    const double ref = static_cast<double>(0.5L * c * c);
    if (std::fabs(r) < 2) max_ulp = std::fmax(max_ulp, ulp_distance(ours, ref));
    max_abs = std::fmax(max_abs, std::fabs(ours - (1 + std::cos(M_PI * r / 2)) / 4));
  }
  std::printf("[ibm] phi vs long double: max %.0f ulp; vs (1+cos(pi r/2))/4 in double: max %.2e abs\n",
              max_ulp, max_abs);
  EXPECT_LE(max_ulp, 5);
  EXPECT_LE(max_abs, kEps);
  EXPECT_EQ(ibm::phi_cosine4(2.0), 0.0);
  EXPECT_EQ(ibm::phi_cosine4(-2.0), 0.0);
  EXPECT_EQ(ibm::phi_cosine4(2.5), 0.0);
  EXPECT_EQ(ibm::phi_cosine4(0.0), 0.5);
}

// The stencil holds exactly the nodes with |x_i - X| < 2, and the weights obey the discrete
// identities of the cosine kernel (exact in real arithmetic):
//   sum w = 1, sum_even w = sum_odd w = 1/2, sum w^2 = 3/8,
//   first moment sum r_k w_k = m(s) = 1/2 - s - (cos(pi s/2) - sin(pi s/2))/2  (NOT zero).
// Round-off budget: each w_k carries <= 5 ulp (above) of w_k <= 1/2, plus 3 additions of a
// sum <= 1: (5 + 3) eps/2 = 4 eps for sums; the moment's r_k <= 2 doubles that: 8 eps.
TEST(IbmDelta, StencilMomentIdentities) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-40, 40);
  double e0 = 0, e_even = 0, e2 = 0, e1 = 0, max_m = 0, s_at_max = 0;
  for (int i = 0; i < 200000; ++i) {
    const double X = i < 1000 ? 0.5 * (i - 500) : (i < 2000 ? (i - 1500) / 64.0 : U(rng));
    const ibm::Stencil1D st = ibm::stencil_cosine4(X);
    ASSERT_GE(st.s, 0.0);
    ASSERT_LE(st.s, 1.0);
    // nodes first-1 and first+4 lie outside the support
    ASSERT_GE(X - (st.first - 1 + 0.5), 2.0);
    ASSERT_GE((st.first + 4 + 0.5) - X, 2.0);
    for (int k = 0; k < 4; ++k) ASSERT_LT(std::fabs((st.first + k + 0.5) - X), 2.0 + 1e-12);
    const test::StencilSums sums = test::stencil_sums(st, X);
    const double s0 = sums.s0, s_even = sums.even, s2 = sums.s2, s1 = sums.s1;
    e0 = std::fmax(e0, std::fabs(s0 - 1));
    e_even = std::fmax(e_even, std::fabs(s_even - 0.5));
    e2 = std::fmax(e2, std::fabs(s2 - 0.375));
    e1 = std::fmax(e1, std::fabs(s1 - ibm::first_moment_cosine4(st.s)));
    if (std::fabs(s1) > max_m) {
      max_m = std::fabs(s1);
      s_at_max = st.s;
    }
    if (st.s == 0.0 || st.s == 0.5) ASSERT_LE(std::fabs(s1), 8 * kEps) << "X " << X;
  }
  std::printf("[ibm] sum w - 1: %.2e; even - 1/2: %.2e; sum w^2 - 3/8: %.2e; moment vs closed form: %.2e\n",
              e0, e_even, e2, e1);
  std::printf("[ibm] first moment of the cosine kernel: max |m| = %.5f at s = %.4f (zero at s = 0, 1/2)\n",
              max_m, s_at_max);
  EXPECT_LE(e0, 4 * kEps);
  EXPECT_LE(e_even, 4 * kEps);
  EXPECT_LE(e2, 4 * kEps);
  EXPECT_LE(e1, 8 * kEps);
  EXPECT_NEAR(max_m, 0.0211, 1e-4);  // the closed form's extremum, s = 0.2129 or 0.7871
}
