// The per-cell summation order (core/lane_sum.hpp, decision 33): the order as stated, written
// out independently, and the rounding-error bound of a sum in that order.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>
#include <vector>

#include "core/lane_sum.hpp"
#include "core/vec3.hpp"

using namespace rbc;

namespace {
const int kSizes[] = {0, 1, 5, 255, 256, 257, 2562, 5120, 10242};  // incl. the RBC meshes' nn, ne

std::vector<double> mixed_terms(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = u(rng) * std::exp(8 * u(rng));  // magnitudes over 7 decades: order matters
  return x;
}

// The order as the header states it: per-lane ascending sums, then p[k] += p[k + h], h = L/2..1.
double stated_order(const std::vector<double>& x) {
  std::vector<double> p(kSumLanes, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) p[i % kSumLanes] += x[i];
  for (int h = kSumLanes / 2; h >= 1; h /= 2)
    for (int k = 0; k < h; ++k) p[k] += p[k + h];
  return p[0];
}
}  // namespace

TEST(LaneSum, EqualsTheStatedOrderBitForBit) {
  for (int n : kSizes) {
    const std::vector<double> x = mixed_terms(n, 7 + n);
    EXPECT_EQ(lane_sum<double>(n, [&x](int i) { return x[i]; }), stated_order(x)) << "n = " << n;
  }
}

TEST(LaneSum, Vec3SumsAreThreeIndependentLaneSums) {
  const int n = 2562;
  const std::vector<double> a = mixed_terms(n, 1), b = mixed_terms(n, 2), c = mixed_terms(n, 3);
  const Vec3 s = lane_sum<Vec3>(n, [&](int i) { return Vec3{a[i], b[i], c[i]}; });
  EXPECT_EQ(s.x, stated_order(a));
  EXPECT_EQ(s.y, stated_order(b));
  EXPECT_EQ(s.z, stated_order(c));
}

// Each term passes through at most ceil(n / L) + log2(L) additions, so the rounding error is at
// most that many units of eps/2 times sum |x_i| (Higham 2002, Accuracy and Stability of Numerical
// Algorithms, sec. 4.2). The exact value comes from long double (64-bit mantissa) here.
TEST(LaneSum, ErrorWithinTheBoundOfItsDepth) {
  for (int n : kSizes) {
    if (n == 0) continue;
    const std::vector<double> x = mixed_terms(n, 11 + n);
    long double exact = 0, abs_sum = 0;
    for (double v : x) exact += v, abs_sum += std::fabs(v);
    const double depth = std::ceil(static_cast<double>(n) / kSumLanes) + std::log2(kSumLanes);
    const double bound = depth * 0.5 * DBL_EPSILON * static_cast<double>(abs_sum) * 1.01;  // 1% for long double's own rounding
    EXPECT_LE(std::fabs(static_cast<double>(lane_sum<double>(n, [&x](int i) { return x[i]; }) - exact)), bound)
        << "n = " << n;
  }
}
