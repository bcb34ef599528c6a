// The fast CPU solver (cpu/fast_lbm_solver.hpp) is derived from the reference
// (reference/lbm_solver.hpp): same core/ functions, same order of operations, so the same bits.
// Checked as the GPU is (verification/gpu/test_gpu_lbm.cpp): random valid states on sizes that
// are not multiples of the 4-node packs, every tau and force variant, BGK and TRT, the fused
// macroscopic fields, 1 and 2 OpenMP threads, many steps with oscillating walls. 0 ULP.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "cpu/fast_lbm_solver.hpp"
#include "reference/lbm_solver.hpp"
#include "verification/lbm/channel.hpp"

using namespace rbc;

namespace {

enum class Variant { plain, tau_field, uniform_force, force_field };

void configure(FluidSolver& s, Variant v, const Grid& g, bool trt) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> T(0.55, 1.6), F(-1e-4, 1e-4);
  std::vector<double> tau(g.nodes()), force(3 * g.nodes());
  for (double& t : tau) t = T(rng);
  for (double& f : force) f = F(rng);
  if (trt) s.set_collision({lbm::CollisionModel::trt, 3.0 / 16.0});
  if (v == Variant::tau_field || v == Variant::force_field) s.set_tau_field(tau);
  if (v == Variant::uniform_force) s.set_uniform_force({2e-5, -1e-5, 3e-5});
  if (v == Variant::force_field) s.set_force_field(force);
}

// Number of entries whose bits differ (0 ULP means none).
std::size_t differing(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return a.size() + b.size();
  std::size_t d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::memcmp(&a[i], &b[i], sizeof(double)) != 0;
  return d;
}

}  // namespace

TEST(FastCpu, EqualsReferenceBitForBitEveryVariant) {
  const Grid sizes[] = {{17, 11, 13}, {5, 7, 3}, {33, 9, 2}, {1, 4, 1}, {130, 3, 2}, {7, 2, 5}};
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    for (bool trt : {false, true})
      for (bool fused : {false, true})
        for (const Grid& g : sizes)
          for (Variant v : {Variant::plain, Variant::tau_field, Variant::uniform_force, Variant::force_field}) {
            reference::LbmSolver ref(g, 0.9);
            cpu::FastLbmSolver fast(g, 0.9);
            const auto f0 = test::random_state(g, 17u + g.nx);
            for (FluidSolver* s : {static_cast<FluidSolver*>(&ref), static_cast<FluidSolver*>(&fast)}) {
              s->set_populations(f0);
              configure(*s, v, g, trt);
              s->expect_macroscopic_every_step(fused);
            }
            const std::string what = std::to_string(g.nx) + "x" + std::to_string(g.ny) + "x" + std::to_string(g.nz) +
                                     (trt ? " TRT" : " BGK") + (fused ? " fused" : "") + " variant " +
                                     std::to_string(static_cast<int>(v)) + ", threads " + std::to_string(threads);
            for (int n = 0; n < 12; ++n) {
              const double gd = std::cos(2 * M_PI * (n + 0.5) / 10.0);
              ref.step({0.02 * gd, -0.013 * gd});
              fast.step({0.02 * gd, -0.013 * gd});
              const WallExchange ea = fast.last_wall_exchange(), eb = ref.last_wall_exchange();
              ASSERT_EQ(differing({ea.top.x, ea.top.y, ea.top.z, ea.bottom.x, ea.bottom.y, ea.bottom.z},
                                  {eb.top.x, eb.top.y, eb.top.z, eb.bottom.x, eb.bottom.y, eb.bottom.z}),
                        0u)
                  << what << " wall exchange, step " << n;
            }
            std::vector<double> a, b, ra, ua, rb, ub;
            fast.get_populations(a);
            ref.get_populations(b);
            ASSERT_EQ(differing(a, b), 0u) << what << " populations";
            fast.macroscopic(ra, ua);
            ref.macroscopic(rb, ub);
            ASSERT_EQ(differing(ra, rb), 0u) << what << " rho";
            ASSERT_EQ(differing(ua, ub), 0u) << what << " u";
          }
  }
  omp_set_num_threads(omp_get_num_procs());
}

TEST(FastCpu, NamesItsBackend) {
  cpu::FastLbmSolver fast(Grid{4, 4, 4});
  reference::LbmSolver ref(Grid{4, 4, 4});
  EXPECT_EQ(fast.backend(), "cpu");
  EXPECT_EQ(ref.backend(), "reference");
}

// The rest state each host solver fills in place (fill_rest_populations, FluidSolver::set_rest_state)
// is the equilibrium_populations(rho = 1, u = 0) it replaced, bit for bit: after construction and
// after set_rest_state on a solver that has stepped away from it.
TEST(FastCpu, RestStateInPlaceIsTheEquilibriumAtRest) {
  const Grid g{5, 6, 7};
  std::vector<double> rho(g.nodes(), 1.0), u(3 * g.nodes(), 0.0);
  const std::vector<double> expected = equilibrium_populations(g, rho, u);
  cpu::FastLbmSolver fast(g, 0.9);
  reference::LbmSolver ref(g, 0.9);
  for (FluidSolver* s : {static_cast<FluidSolver*>(&fast), static_cast<FluidSolver*>(&ref)}) {
    std::vector<double> f;
    s->get_populations(f);
    EXPECT_EQ(std::memcmp(f.data(), expected.data(), f.size() * sizeof(double)), 0) << s->backend() << ", constructed";
    s->set_populations(test::random_state(g, 3));
    s->step({0.01, -0.01});
    s->set_rest_state();
    s->get_populations(f);
    ASSERT_EQ(f.size(), expected.size());
    EXPECT_EQ(std::memcmp(f.data(), expected.data(), f.size() * sizeof(double)), 0) << s->backend() << ", reset";
    // and the moments are those of the new state, not the stepped one's (19 weights summed: round-off)
    std::vector<double> r, v;
    s->macroscopic(r, v);
    for (double x : r) ASSERT_NEAR(x, 1.0, 1e-15) << s->backend();
    for (double x : v) ASSERT_NEAR(x, 0.0, 1e-15) << s->backend();
  }
}
