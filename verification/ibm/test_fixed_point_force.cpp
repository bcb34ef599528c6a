// Fixed-point spreading (core/ibm/fixed_point_force.hpp, decision 38): the scale's headroom,
// exact order-free sums, the error bound of the spread field against an exact sum, the
// worst-case pile-up of markers, and non-finite forces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "core/ibm/fixed_point_force.hpp"
#include "core/ibm/marker_bins.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "reference/ibm_spreading.hpp"
#include "verification/ibm/ibm_test_util.hpp"

using namespace rbc;
using namespace rbc::ibm;

namespace {

// Exact per-node sums of the double products D F_m,a (long double: 64-bit mantissa; the test's
// own rounding is counted in the bound below), and the number of contributions per node.
struct Exact {
  std::vector<long double> f;
  std::vector<int> count;
};

Exact exact_spread(const Grid& g, const std::vector<Vec3>& X, const std::vector<Vec3>& F) {
  const std::size_t N = g.nodes();
  Exact e{std::vector<long double>(3 * N, 0.0L), std::vector<int>(N, 0)};
  for (std::size_t m = 0; m < X.size(); ++m) {
    const MarkerStencil st = spreading_stencil(X[m], g.ny, WallSpreading::adjoint);  // as ForceSpreader
    for (int k = 0; k < kStencilNodes; ++k) {
      const StencilNode s = stencil_node(st, g, k);
      e.f[s.node] += s.D * F[m].x;
      e.f[N + s.node] += s.D * F[m].y;
      e.f[2 * N + s.node] += s.D * F[m].z;
      e.count[s.node] += 1;
    }
  }
  return e;
}

// Per node: |f - exact| <= c 2^-(e+1) (one rounding per contribution) + |exact| 2^-53 (the
// conversion back) + c Fmax 2^-63 (the long double sum's own rounding). Returns the largest
// error over Fmax.
double check_against_exact(const Grid& g, const std::vector<Vec3>& X, const std::vector<Vec3>& F, double Fmax) {
  reference::ForceSpreader sp(g);
  std::vector<double> f(3 * g.nodes());
  sp.spread(X, F, f);
  const Exact e = exact_spread(g, X, F);
  const double q = std::ldexp(0.5, -sp.last_scale().e);
  const std::size_t N = g.nodes();
  double worst = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const int c = e.count[i % N];
    const double err = static_cast<double>(std::fabs(static_cast<long double>(f[i]) - e.f[i]));
    const double bound = c * q + std::fabs(static_cast<double>(e.f[i])) * std::ldexp(1.0, -53) + c * Fmax * std::ldexp(1.0, -63);
    EXPECT_LE(err, bound) << "entry " << i;
    worst = std::max(worst, err / Fmax);
  }
  return worst;
}

}  // namespace

// The scale is the largest e with 2^e Fmax W < 2^62 (the headroom of the header comment).
TEST(FixedPoint, ScaleIsTheLargestWithHeadroom) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(-300, 300);
  for (int i = 0; i < 2000; ++i) {
    const double Fmax = std::pow(10.0, U(rng)), C = 1 + (i % 977);
    const FixedScale s = fixed_scale(Fmax, C);
    ASSERT_TRUE(s.finite);
    ASSERT_LT(std::ldexp(Fmax * C, s.e), 0x1p62) << Fmax << " " << C;
    ASSERT_GE(std::ldexp(Fmax * C, s.e + 1), 0x1p62) << Fmax << " " << C;
  }
  EXPECT_EQ(fixed_scale(0.0, 5).e, 62);
  EXPECT_FALSE(fixed_scale(HUGE_VAL, 1).finite);
  EXPECT_FALSE(fixed_scale(std::nan(""), 1).finite);
}

// The host's inline rounding is llrint's (nearest, ties to even) on ties, halves, near-integers
// and the whole range up to 2^62; and a scale by multiply equals ldexp.
TEST(FixedPoint, RoundingAndScalingMatchLibm) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> xs = {0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.49999999999999994, -0.49999999999999994,
                            0x1p52 + 1, -0x1p52 - 1, 0x1p51 + 0.5, 0x1p61, -0x1p62, 0.0, -0.0};
  for (int i = 0; i < 100000; ++i) xs.push_back(std::ldexp(U(rng), i % 63));
  for (int i = 0; i < 1000; ++i) xs.push_back(std::floor(std::ldexp(U(rng), 40)) + 0.5);
  for (double x : xs) ASSERT_EQ(round_half_even(x), std::llrint(x)) << x;
  for (int e : {-900, -60, 0, 17, 62, 400, 1000}) {
    FixedScale s;
    s.e = e, s.pow2 = true, s.up = std::ldexp(1.0, e), s.down = std::ldexp(1.0, -e);
    FixedScale t = s;
    t.pow2 = false;
    for (int i = 0; i < 1000; ++i) {
      const double v = std::ldexp(U(rng), 60 - e - (i % 70));
      ASSERT_EQ(quantize(v, s), quantize(v, t)) << v << " e " << e;
      const std::uint64_t q = quantize(v, s) * 977u;
      ASSERT_EQ(dequantize(q, s), dequantize(q, t)) << e;
    }
  }
}

// Integer sums are exact: any order of the same contributions gives the same bits.
TEST(FixedPoint, SumsAreOrderFree) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> v(5000);
  for (double& a : v) a = U(rng) * std::pow(10.0, 6 * U(rng));
  double Fmax = 0;
  for (double a : v) Fmax = std::max(Fmax, std::fabs(a));
  const FixedScale s = fixed_scale(Fmax, static_cast<double>(v.size()));
  auto sum = [&s](const std::vector<double>& w) {
    std::uint64_t t = 0;
    for (double a : w) t += quantize(a, s);
    return dequantize(t, s);
  };
  const double forward = sum(v);
  std::vector<double> w = v;
  std::reverse(w.begin(), w.end());
  EXPECT_EQ(sum(w), forward);
  for (int k = 0; k < 5; ++k) {
    std::shuffle(w.begin(), w.end(), rng);
    EXPECT_EQ(sum(w), forward);
  }
  // Double sums of the same values differ with the order (so the test can tell).
  double d1 = 0, d2 = 0;
  for (double a : v) d1 += a;
  for (double a : w) d2 += a;
  std::printf("[fixed] 5000 terms: fixed-point sum %.17g in every order; double sums %.17g, %.17g\n", forward, d1, d2);
}

// The split accumulator (two 32-bit words, the GPU tile's shared memory): adds of the same
// contributions in any order, with the carry taken from lo's value before each add as an atomic
// returns it, give the 64-bit sum exactly. Values near +-2^62 and lo words near 2^32 make
// carries and borrows in almost every add (so a dropped carry would show).
TEST(FixedPoint, SplitWordSumsEqualTheirSixtyFourBitSum) {
  std::mt19937_64 rng(5);
  std::vector<std::uint64_t> q(20000);
  for (std::size_t i = 0; i < q.size(); ++i) {
    const std::int64_t mag = static_cast<std::int64_t>(rng() >> (2 + i % 60));  // 2^2 .. 2^62 scales
    const std::int64_t lo_heavy = static_cast<std::int64_t>(0xffffffffu - (rng() & 0xff));
    const std::int64_t v = (i % 3 == 0) ? lo_heavy : mag;
    q[i] = static_cast<std::uint64_t>(rng() & 1 ? v : -v);
  }
  std::uint64_t want = 0;
  for (std::uint64_t a : q) want += a;
  int carries = 0;
  for (int k = 0; k < 4; ++k) {
    SplitWords acc;
    for (std::uint64_t a : q) {
      const SplitWords w = split_words(a);
      const std::uint32_t before = acc.lo;  // what atomicAdd(lo, w.lo) returns
      acc.lo += w.lo;
      const std::uint32_t c = carry_out(before, w.lo);
      carries += static_cast<int>(c);
      acc.hi += w.hi + c;
    }
    EXPECT_EQ(join_words(acc.lo, acc.hi), want) << "order " << k;
    std::shuffle(q.begin(), q.end(), rng);
  }
  EXPECT_GT(carries, 4 * 5000) << "the test must exercise the carry";
  EXPECT_EQ(join_words(0xffffffffu, 0x7fffffffu), 0x7fffffffffffffffull);
  EXPECT_EQ(carry_out(0xffffffffu, 1u), 1u);
  EXPECT_EQ(carry_out(0xfffffffeu, 1u), 0u);
  EXPECT_EQ(carry_out(5u, 0u), 0u);
}

// The digit accumulator (four 32-bit sums of 16-bit digits, SharedAccumulator::digits16): any
// order, up to kDigitTermsMax - 1 terms, gives the 64-bit sum exactly. Three in four terms are -1
// (every digit 0xffff) and the others negative values of every scale, so each word passes 2^31
// (a signed or narrower word would wrap) and stays below 2^32.
TEST(FixedPoint, DigitSumsEqualTheirSixtyFourBitSum) {
  std::mt19937_64 rng(6);
  std::vector<std::uint64_t> q(static_cast<std::size_t>(kDigitTermsMax - 1));
  for (std::size_t i = 0; i < q.size(); ++i) {
    const std::int64_t mag = static_cast<std::int64_t>(rng() >> (2 + i % 60));
    q[i] = i % 4 == 0 ? static_cast<std::uint64_t>(-mag) : ~std::uint64_t{0};
  }
  std::uint64_t want = 0;
  for (std::uint64_t a : q) want += a;
  for (int k = 0; k < 3; ++k) {
    std::uint32_t w[kDigitWords] = {};
    std::uint64_t widest = 0;
    for (std::uint64_t a : q) {
      for (int d = 0; d < kDigitWords; ++d) {
        const std::uint64_t next = static_cast<std::uint64_t>(w[d]) + digit16(a, d);
        ASSERT_LT(next, std::uint64_t{1} << 32) << "a digit word wrapped";
        w[d] = static_cast<std::uint32_t>(next);
        widest = next > widest ? next : widest;
      }
    }
    EXPECT_EQ(join_digits(w[0], w[1], w[2], w[3]), want) << "order " << k;
    EXPECT_GT(widest, std::uint64_t{1} << 31) << "the words must pass 2^31";
    std::shuffle(q.begin(), q.end(), rng);
  }
  EXPECT_EQ(join_digits(0xffffu, 0xffffu, 0xffffu, 0xffffu), ~std::uint64_t{0});
  EXPECT_EQ(digit16(0x0123456789abcdefull, 0), 0xcdefu);
  EXPECT_EQ(digit16(0x0123456789abcdefull, 3), 0x0123u);
}

// entry_bound: the most entries one node receives, counted by brute force over markers piled
// max_per_bin deep in every bin of small and ordinary grids, never exceeds the bound.
TEST(FixedPoint, EntryBoundHoldsTheMostEntriesAtOneNode) {
  for (const Grid g : {Grid{1, 1, 1}, Grid{2, 3, 2}, Grid{3, 5, 7}, Grid{9, 8, 6}}) {
    std::vector<long long> hits(g.nodes(), 0);
    for (int fz = 0; fz < g.nz; ++fz)
      for (int fy = kBinRowLow; fy < g.ny; ++fy)
        for (int fx = 0; fx < g.nx; ++fx) {
          MarkerStencil st = marker_stencil(Vec3{fx + 1.75, fy + 1.75, fz + 1.75});  // first node (fx, fy, fz)
          ASSERT_EQ(st.y.first, fy);
          for (int k = 0; k < kStencilNodes; ++k) ++hits[stencil_node(st, g, k).node];
        }
    long long most = 0;
    for (long long h : hits) most = h > most ? h : most;
    EXPECT_LE(most, entry_bound(1, g)) << g.nx << "x" << g.ny << "x" << g.nz;
    EXPECT_GE(most, 1);
  }
}

// The spread field against exact sums, within the bound per node (bulk, walls and seams), and
// the error in units of Fmax (a double sum of ~15 terms of size ~0.1 Fmax rounds by ~1e-17 Fmax).
TEST(FixedPoint, SpreadFieldWithinBoundOfExactSum) {
  const Grid g{13, 10, 11};
  const auto X = test::random_markers(2000, {-20, -1, -20}, {33, 11, 31}, 31);
  const auto F = test::random_markers(2000, {-1, -1, -1}, {1, 1, 1}, 32);
  double Fmax = 0;
  for (const Vec3& f : F) Fmax = std::max(Fmax, max_abs_component(f));
  const double worst = check_against_exact(g, X, F, Fmax);
  std::printf("[fixed] 2000 markers on 13x10x11: max |f - exact| = %.2e Fmax\n", worst);
  EXPECT_LT(worst, 1e-14);  // far above what the bound allows here; guards the scale's choice
}

// Worst case for the headroom: 1000 markers at one point with equal forces of size Fmax, so
// every node sum is 1000 D Fmax, as large as the bound allows; no overflow, same bound.
TEST(FixedPoint, PileUpAtOnePointStaysWithinBound) {
  const Grid g{8, 8, 8};
  for (double Fm : {1.0, 3.7e-9, 2.5e7}) {
    const std::vector<Vec3> X(1000, Vec3{4.3, 3.9, 4.6});
    const std::vector<Vec3> F(1000, Vec3{Fm, -Fm, Fm});
    check_against_exact(g, X, F, Fm);
  }
}

// A NaN or inf force makes the whole call non-finite: every touched node is NaN, the others 0.
TEST(FixedPoint, NonFiniteForceGivesNaNAtTouchedNodes) {
  const Grid g{9, 8, 9};
  const std::vector<Vec3> X = {{2.2, 3.1, 2.7}, {6.6, 4.4, 6.1}};
  for (double bad : {std::nan(""), HUGE_VAL}) {
    const std::vector<Vec3> F = {{1, 0, 0}, {0, bad, 0}};
    reference::ForceSpreader sp(g);
    std::vector<double> f(3 * g.nodes());
    sp.spread(X, F, f);
    EXPECT_FALSE(sp.last_scale().finite);
    std::vector<char> touched(g.nodes(), 0);
    for (std::size_t n : sp.touched_nodes()) touched[n] = 1;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (touched[i % g.nodes()]) EXPECT_TRUE(std::isnan(f[i])) << i;
      else EXPECT_EQ(f[i], 0.0) << i;
    }
  }
}
