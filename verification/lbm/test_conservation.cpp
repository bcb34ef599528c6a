// Mass and momentum budget of one step, and independence of the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include "core/lbm/d3q19.hpp"
#include "verification/lbm/channel.hpp"

using namespace rbc;
using namespace rbc::d3q19;

namespace {
struct Totals {
  double mass = 0, px = 0, py = 0, pz = 0;
};
// Raw moments of the stored post-collision populations, summed in index order.
Totals totals(const std::vector<double>& f, const Grid& g) {
  Totals t;
  const std::size_t N = g.nodes();
  for (int i = 0; i < Q; ++i)
    for (std::size_t n = 0; n < N; ++n) {
      t.mass += f[i * N + n];
      t.px += c(i, 0) * f[i * N + n];
      t.py += c(i, 1) * f[i * N + n];
      t.pz += c(i, 2) * f[i * N + n];
    }
  return t;
}
}  // namespace

// Streaming conserves mass and momentum except through the wall links, whose momentum the
// exchange reports; the Guo collision adds exactly F per node to the raw momentum
// (sum c f* = sum c f + F). So P*(n+1) = P*(n) + exchange + N F, mass unchanged.
// The same holds for TRT: its odd relaxation and source add F/(2 tau-) + F - F/(2 tau-) = F.
TEST(LbmConservation, MassAndMomentumBudgetPerStep) {
  for (bool trt : {false, true}) {
  SCOPED_TRACE(trt ? "TRT" : "BGK");
  const Grid g{7, 9, 5};
  reference::LbmSolver s(g, 0.8);
  if (trt) s.set_collision({lbm::CollisionModel::trt, 0.1});
  s.set_populations(test::random_state(g, 11));
  const Vec3 F{1e-5, -2e-5, 3e-5};
  s.set_uniform_force(F);
  std::vector<double> f;
  for (int step = 0; step < 20; ++step) {
    s.get_populations(f);
    const Totals a = totals(f, g);
    s.step({0.01, -0.02});
    s.get_populations(f);
    const Totals b = totals(f, g);
    const WallExchange e = s.last_wall_exchange();
    const double Nn = static_cast<double>(g.nodes());
    // Totals of ~19*315 O(0.05) terms: round-off ~ 6e3 * 1e-16 * 1 ~ 1e-12.
    EXPECT_NEAR(b.mass, a.mass, 1e-11);
    EXPECT_NEAR(b.px - a.px, e.top.x + e.bottom.x + Nn * F.x, 1e-12);
    EXPECT_NEAR(b.py - a.py, e.top.y + e.bottom.y + Nn * F.y, 1e-12);
    EXPECT_NEAR(b.pz - a.pz, e.top.z + e.bottom.z + Nn * F.z, 1e-12);
  }
  }
}

TEST(LbmConservation, ClosedBoxWithoutForceKeepsMassExactly) {
  const Grid g{6, 8, 4};
  reference::LbmSolver s(g, 1.3);
  s.set_populations(test::random_state(g, 5));
  std::vector<double> f;
  s.get_populations(f);
  const double m0 = totals(f, g).mass;
  for (int step = 0; step < 200; ++step) s.step({0.0, 0.0});
  s.get_populations(f);
  EXPECT_NEAR(totals(f, g).mass, m0, 1e-11);  // round-off accumulates ~ sqrt(200) * 1e-13
}

// principle 3, docs/decisions.md: every node is computed independently and sums run in fixed order, so
// 1 and 2 threads give the same bits, with a non-uniform tau field and a force field.
TEST(LbmDeterminism, BitwiseIndependentOfThreadCount) {
  for (bool trt : {false, true}) {
  SCOPED_TRACE(trt ? "TRT" : "BGK");
  const Grid g{17, 11, 13};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.6, 1.4), V(-1e-4, 1e-4);
  std::vector<double> tau(g.nodes()), F(3 * g.nodes());
  for (double& t : tau) t = U(rng);
  for (double& v : F) v = V(rng);
  std::vector<double> f1, f2;
  WallExchange e1{}, e2{};
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    reference::LbmSolver s(g);
    if (trt) s.set_collision({lbm::CollisionModel::trt, 3.0 / 16.0});
    s.set_populations(test::random_state(g, 9));
    s.set_tau_field(tau);
    s.set_force_field(F);
    for (int n = 0; n < 30; ++n) s.step({0.01 * std::cos(0.1 * n), -0.01 * std::cos(0.1 * n)});
    (threads == 1 ? f1 : f2).clear();
    s.get_populations(threads == 1 ? f1 : f2);
    (threads == 1 ? e1 : e2) = s.last_wall_exchange();
  }
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(f1.size(), f2.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < f1.size(); ++k) differ += f1[k] != f2[k];
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(e1.top.z, e2.top.z);
  EXPECT_EQ(e1.bottom.z, e2.bottom.z);
}
}
