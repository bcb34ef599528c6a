// GPU fluid stages against the reference: random valid states, awkward sizes (not
// multiples of the 128-thread block), every variant of tau and force; then whole steps.
// Verification build (RBC_VERIFY): 0 ULP required. Fast build: the deviation is measured,
// printed, and bounded (see kFastRelTol).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "core/lbm/d3q19.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#include "reference/lbm_solver.hpp"
#include "verification/gpu/gpu_test_util.hpp"
#include "verification/gpu/ulp.hpp"
#include "verification/lbm/channel.hpp"

using namespace rbc;
using test::kExact;

namespace {

// Fast build: FMA contraction changes each rounded operation by <= 0.5 ulp; ~300 operations
// per node per step and a dissipative update keep the relative deviation near 1e-15 per
// step (measured: docs/gpu.md). 1e-12 bounds 1,000 steps with margin.
constexpr double kFastRelTol = 1e-12;

enum class Variant { plain, tau_field, uniform_force, force_field };
const char* name(Variant v) {
  switch (v) {
    case Variant::plain: return "uniform tau, no force";
    case Variant::tau_field: return "tau field";
    case Variant::uniform_force: return "uniform force";
    case Variant::force_field: return "force field + tau field";
  }
  return "";
}

void configure(FluidSolver& s, Variant v, const Grid& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> T(0.55, 1.6), F(-1e-4, 1e-4);
  std::vector<double> tau(g.nodes()), force(3 * g.nodes());
  for (double& t : tau) t = T(rng);
  for (double& f : force) f = F(rng);
  if (v == Variant::tau_field || v == Variant::force_field) s.set_tau_field(tau);
  if (v == Variant::uniform_force) s.set_uniform_force({2e-5, -1e-5, 3e-5});
  if (v == Variant::force_field) s.set_force_field(force);
}

void expect_agree(const test::Deviation& d, const std::string& what) {
  if (kExact) {
    EXPECT_EQ(d.max_ulp, 0u) << what << ": " << d.differing << " values differ, max " << d.max_ulp << " ULP";
  } else {
    EXPECT_LE(d.max_rel, kFastRelTol) << what << " (max " << d.max_ulp << " ULP)";
  }
}

}  // namespace

TEST(GpuLbm, OneStepEveryVariantAwkwardSizes) {
  RBC_REQUIRE_GPU();
  const Grid sizes[] = {{17, 11, 13}, {5, 7, 3}, {33, 9, 2}, {1, 4, 1}, {130, 3, 2}, {129, 2, 3}};
  for (bool trt : {false, true})
  for (const Grid& g : sizes)
    for (Variant v : {Variant::plain, Variant::tau_field, Variant::uniform_force, Variant::force_field}) {
      reference::LbmSolver ref(g, 0.9);
      auto gpu = gpu::make_lbm_solver(g, 0.9);
      const auto f0 = test::random_state(g, 17u + g.nx);
      for (FluidSolver* s : {static_cast<FluidSolver*>(&ref), gpu.get()}) {
        if (trt) s->set_collision({lbm::CollisionModel::trt, 3.0 / 16.0});
        s->set_populations(f0);
        configure(*s, v, g, 3);
        s->step({0.013, -0.007});
      }
      std::vector<double> a, b, ra, ua, rb, ub;
      gpu->get_populations(a);
      ref.get_populations(b);
      const std::string what = std::string(trt ? "TRT " : "BGK ") + std::to_string(g.nx) + "x" +
                               std::to_string(g.ny) + "x" + std::to_string(g.nz) + " " + name(v);
      expect_agree(test::compare(a, b), what + " populations");
      gpu->macroscopic(ra, ua);
      ref.macroscopic(rb, ub);
      expect_agree(test::compare(ra, rb), what + " rho");
      expect_agree(test::compare(ua, ub), what + " u");
      const WallExchange ea = gpu->last_wall_exchange(), eb = ref.last_wall_exchange();
      expect_agree(test::compare({ea.top.x, ea.top.y, ea.top.z, ea.bottom.x, ea.bottom.y, ea.bottom.z},
                                 {eb.top.x, eb.top.y, eb.top.z, eb.bottom.x, eb.bottom.y, eb.bottom.z}),
                   what + " wall exchange");
    }
}

// 1,000 steps of an oscillatory scene with a non-uniform tau field, compared after
// every step (populations and the wall exchange); BGK, then TRT (Lambda held fixed over the field).
TEST(GpuLbm, ThousandOscillatoryStepsWithTauFieldStepByStep) {
  RBC_REQUIRE_GPU();
  for (bool trt : {false, true}) {
  SCOPED_TRACE(trt ? "TRT" : "BGK");
  const Grid g{17, 11, 13};
  reference::LbmSolver ref(g, 1.0);
  auto gpu = gpu::make_lbm_solver(g, 1.0);
  const auto f0 = test::random_state(g, 99);
  for (FluidSolver* s : {static_cast<FluidSolver*>(&ref), gpu.get()}) {
    if (trt) s->set_collision({lbm::CollisionModel::trt, 3.0 / 16.0});
    s->set_populations(f0);
    configure(*s, Variant::tau_field, g, 5);
  }
  std::vector<double> a, b;
  std::uint64_t worst = 0;
  double worst_rel = 0;
  for (int n = 0; n < 1000; ++n) {
    const double gd = std::cos(2 * M_PI * (n + 0.5) / 250.0);
    ref.step({0.02 * gd, -0.02 * gd});
    gpu->step({0.02 * gd, -0.02 * gd});
    gpu->get_populations(a);
    ref.get_populations(b);
    const auto d = test::compare(a, b);
    worst = std::max(worst, d.max_ulp);
    worst_rel = std::max(worst_rel, d.max_rel);
    const WallExchange ea = gpu->last_wall_exchange(), eb = ref.last_wall_exchange();
    if (kExact) {
      ASSERT_EQ(d.max_ulp, 0u) << "step " << n << ": " << d.differing << " values differ";
      ASSERT_EQ(ea.top.z, eb.top.z) << "step " << n;
      ASSERT_EQ(ea.bottom.z, eb.bottom.z) << "step " << n;
    }
  }
  std::printf("  [%s] 1000 steps 17x11x13, %s, tau field, oscillatory walls: max %llu ULP, max rel %.3e\n",
              gpu::build_policy().c_str(), trt ? "TRT" : "BGK", static_cast<unsigned long long>(worst), worst_rel);
  if (!kExact) EXPECT_LE(worst_rel, kFastRelTol);
  }
}

// 1,000 steps of the random state on the FP64 reference and on a GPU solver storing in the given
// precision, with a uniform force (F, 0, -F) where F != 0; prints and checks the bounds below.
static void thousand_steps_within_float_rounding(gpu::Storage storage, const char* what, double F) {
  const Grid g{17, 11, 13};
  reference::LbmSolver ref(g, 1.0);
  auto gpu = gpu::make_lbm_solver(g, 1.0, storage);
  if (F != 0.0) {
    ref.set_uniform_force({F, 0.0, -F});
    gpu->set_uniform_force({F, 0.0, -F});
  }
  const auto f0 = test::random_state(g, 7);
  ref.set_populations(f0);
  gpu->set_populations(f0);
  for (int n = 0; n < 1000; ++n) {
    ref.step({0.02, -0.02});
    gpu->step({0.02, -0.02});
  }
  std::vector<double> ra, ua, rb, ub;
  gpu->macroscopic(ra, ua);
  ref.macroscopic(rb, ub);
  const auto du = test::compare(ua, ub), dr = test::compare(ra, rb);
  std::printf("  %s after 1000 steps (F = %g): rho max rel %.3e, u max rel (to max|u|) %.3e\n", what, F, dr.max_rel,
              du.max_rel);
  EXPECT_LT(dr.max_rel, std::sqrt(1000.0) * 6e-8 * 10) << what;
  EXPECT_LT(du.max_rel, 1e-3) << what;  // u ~ 0.02 carries the float rounding of f ~ 0.05: ~1e-6/0.02 per step
}

// FP32 storage (FP64 arithmetic) is a throughput variant, not an oracle: its deviation from
// the FP64 reference is measured and bounded by the float rounding of the stored
// populations (2^-24 relative per step, accumulated like a random walk over 1,000 steps).
TEST(GpuLbm, Fp32StorageDeviationIsBoundedByFloatRounding) {
  RBC_REQUIRE_GPU();
  thousand_steps_within_float_rounding(gpu::Storage::fp32, "FP32 storage", 0.0);
}

// FP32 arithmetic on the shifted populations (core/lbm/bgk_shifted.hpp, Storage::fp32_arithmetic),
// with and without a uniform Guo force: the bounds of FP32 storage above. On the host the float
// collision adds about 6e-7 of max|g| a step (ShiftedBgk.FloatKeepsTheDigitsOfTheDeviation), ten
// float roundings of the deviation: within the factor 10 those bounds leave.
TEST(GpuLbm, Fp32ArithmeticDeviationIsBoundedByFloatRounding) {
  RBC_REQUIRE_GPU();
  EXPECT_EQ(gpu::make_lbm_solver(Grid{8, 6, 5}, 1.0, gpu::Storage::fp32_arithmetic)->backend(), "gpu-fp32-arithmetic");
  for (const double F : {0.0, 1e-5}) thousand_steps_within_float_rounding(gpu::Storage::fp32_arithmetic, "FP32 arithmetic", F);
}

TEST(GpuLbm, Fp32ArithmeticRefusesTrt) {
  RBC_REQUIRE_GPU();
  auto gpu = gpu::make_lbm_solver(Grid{8, 6, 5}, 1.0, gpu::Storage::fp32_arithmetic);
  EXPECT_THROW(gpu->set_collision({lbm::CollisionModel::trt, 3.0 / 16.0}), std::invalid_argument);
}

// FP32 storage keeps f_i - w_i (core/lbm/population_storage.hpp): the rest state goes up and
// comes back bit for bit (its deviation is 0), and any state comes back within one float
// rounding of its deviation, 2^-24 |f_i - w_i|, plus the double rounding of adding w_i back
// (2^-53 |f_i|): the bound is of the deviation, not of f_i itself.
TEST(GpuLbm, Fp32StorageKeepsTheDeviationFromRest) {
  RBC_REQUIRE_GPU();
  const Grid g{17, 11, 13};
  const std::size_t N = g.nodes();
  auto gpu = gpu::make_lbm_solver(g, 1.0, gpu::Storage::fp32);
  std::vector<double> rest(d3q19::Q * N), back;
  fill_rest_populations(N, rest.data());
  gpu->set_populations(rest);
  gpu->get_populations(back);
  EXPECT_EQ(back, rest) << "the rest state did not survive FP32 storage exactly";
  const auto f0 = test::random_state(g, 11);
  gpu->set_populations(f0);
  gpu->get_populations(back);
  ASSERT_EQ(back.size(), f0.size());
  double worst = 0;  // |back - f| / (2^-24 |f - w| + 2^-53 |f|)
  for (std::size_t k = 0; k < f0.size(); ++k) {
    const double dev = std::fabs(f0[k] - d3q19::w(static_cast<int>(k / N)));
    worst = std::max(worst, std::fabs(back[k] - f0[k]) / (std::ldexp(dev, -24) + std::ldexp(std::fabs(f0[k]), -53)));
  }
  std::printf("  FP32 storage round trip: max |f' - f| = %.3f of (2^-24 |f - w| + 2^-53 |f|)\n", worst);
  EXPECT_LE(worst, 1.0 + 1e-6);
}
