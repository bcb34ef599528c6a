// Validation of the coupled solver on an initially spherical capsule in steady shear:
// Taylor deformation D and inclination theta against small-deformation theory (Barthes-Biesel
// & Rallison 1981, J. Fluid Mech. 113, 251: D = (25/4) mu gamma_dot a / E_s = (25/12) Ca0 with
// E_s = 3 Gs, theta -> pi/4 as Ca -> 0). The quick case runs at a0 = 4; the a0 = 8 comparisons
// with the boundary-integral literature (Ramanujan & Pozrikidis 1998) are the long cases, and
// the full study is docs/accuracy.md (scripts/capsule_sweep.py).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "verification/coupling/reference_run.hpp"

using namespace rbc;

namespace {

struct Steady {
  double D, theta_over_pi;
};

// The fluid and box of capsule_shear.toml, or of the Stokes-limit cases
// (data/validation/capsule_stokes_limit.cases: Re = 0.05, box 10 x 12 x 10 a0).
struct FluidBox {
  double tau0 = 1.0, Re = 0.2, H = 8.0, Lx = 6.0, Lz = 8.0;
};

// capsule_shear.toml with the given resolution, law and Ca0; D and theta at the end of t_end.
Steady run_capsule(int a0, int level, const std::string& law, double Ca0, double t_end, FluidBox f = {}) {
  char text[640];
  std::snprintf(text, sizeof text, R"(
[domain]
a0_nodes = %d
H = %g
Lx = %g
Lz = %g
[fluid]
Re = %g
tau0 = %g
[shear]
mode = "steady"
t_end = %g
sample_interval = 0.5
[cells]
count = 1
shape = "sphere"
mesh_level = %d
law = "%s"
C = 1.0
Ca0 = %g
lambda = 1.0
kb = 0.0
[output]
vtk = false
)",
                a0, f.H, f.Lx, f.Lz, f.Re, f.tau0, t_end, level, law.c_str(), Ca0);
  const std::string dir = testing::TempDir() + "capsule_validation_" + std::to_string(a0) + "_" + law + "_tau" +
                          std::to_string(f.tau0);
  const run::RunResult r = test::run_reference_scene(text, "capsule", dir);
  return {r.last.taylor_D, r.last.theta / M_PI};
}

}  // namespace

// a0 = 4, level 2, Ca0 = 0.05, 3 units of strain (D within 1e-4 of its strain-6 value,
// data/validation/capsule_resolution.csv). Tolerance from the resolution study there: the
// immersed boundary widens the capsule by O(dx), and at a0 = 4 D exceeds the small-deformation
// value by 17.8% (11.4% at a0 = 6, 9.5% at 8). The window [+10%, +26%] fails if that bias
// changes by more than ~40% or changes sign; the inclination must lie within 0.02 pi of the
// measured 0.215 pi and below the pi/4 small-Ca limit (theta decreases with Ca).
TEST(CapsuleValidation, SmallCaDeformationAtCoarseResolution) {
  const double Ca0 = 0.05, D_theory = 25.0 / 12.0 * Ca0;
  const Steady st = run_capsule(4, 2, "neo-hookean", Ca0, 3.0);
  std::printf("a0 = 4, level 2: D = %.5f (theory %.5f, %+.1f%%), theta/pi = %.4f\n", st.D, D_theory,
              100 * (st.D / D_theory - 1), st.theta_over_pi);
  EXPECT_GT(st.D / D_theory - 1, 0.10);
  EXPECT_LT(st.D / D_theory - 1, 0.26);
  EXPECT_NEAR(st.theta_over_pi, 0.215, 0.02);
  EXPECT_LT(st.theta_over_pi, 0.25);
}

// a0 = 8, level 4 against Ramanujan & Pozrikidis 1998 (neo-Hookean, Ca_Es = 0.1, i.e.
// Ca0 = 0.3; D = 0.384 from the digitized curve, data/validation/capsule_bi_literature.csv,
// read to about +-0.005). Bound: the measured resolution bias at a0 = 8 (+7 to +11% over
// Ca0 = 0.025-0.3, docs/accuracy.md) plus the reading error: 10%.
TEST(CapsuleValidationLong, NeoHookeanCa03AgainstBoundaryIntegral) {
  const Steady st = run_capsule(8, 4, "neo-hookean", 0.3, 8.0);
  std::printf("a0 = 8, level 4, Ca0 = 0.3: D = %.5f vs 0.384 (%+.1f%%), theta/pi = %.4f\n", st.D,
              100 * (st.D / 0.384 - 1), st.theta_over_pi);
  EXPECT_NEAR(st.D / 0.384, 1.0, 0.10);
}

// tau0 = 2 instead of 1 (docs/accuracy.md, section 7): the immersed boundary's offset depends on
// the relaxation time, and at tau0 = 2 it nearly vanishes for D. a0 = 6, level 3, Ca0 = 0.05,
// 3 units of strain: measured D = 0.10588 at strain 3 (+1.6% against the small-deformation
// value) and 0.10442 over strain (5, 6] (+0.2%; data/validation/capsule_tau2_resolution.csv),
// against +12.4% at tau0 = 1 (capsule_resolution.csv). Bound: the validation target of docs/accuracy.md, 5%; fails if
// the cancellation is lost.
TEST(CapsuleValidation, RelaxationTimeTwoRemovesMostOfTheOffset) {
  const double Ca0 = 0.05, D_theory = 25.0 / 12.0 * Ca0;
  const Steady st = run_capsule(6, 3, "neo-hookean", Ca0, 3.0, FluidBox{2.0});
  std::printf("a0 = 6, level 3, tau0 = 2: D = %.5f (theory %.5f, %+.1f%%), theta/pi = %.4f\n", st.D, D_theory,
              100 * (st.D / D_theory - 1), st.theta_over_pi);
  EXPECT_NEAR(st.D / D_theory, 1.0, 0.05);
  EXPECT_LT(st.theta_over_pi, 0.25);
}

// a0 = 8, level 4, tau0 = 2 in the Stokes-limit set-up (Re = 0.05, box 10 x 12 x 10 a0) against
// Ramanujan & Pozrikidis 1998 at Ca0 = 0.15 (Ca_Es = 0.05; D = 0.261, digitized to +-0.005,
// data/validation/capsule_bi_literature.csv). Measured +3.3% over strain (5, 6]
// (data/validation/capsule_tau2_rp98.csv, 6 min on one core). Bound: the validation target of docs/accuracy.md, 5%.
TEST(CapsuleValidationLong, RelaxationTimeTwoStokesLimitAgainstBoundaryIntegral) {
  const Steady st = run_capsule(8, 4, "neo-hookean", 0.15, 6.0, FluidBox{2.0, 0.05, 12.0, 10.0, 10.0});
  std::printf("a0 = 8, level 4, tau0 = 2, Re = 0.05, large box, Ca0 = 0.15: D = %.5f vs 0.261 (%+.1f%%)\n", st.D,
              100 * (st.D / 0.261 - 1));
  EXPECT_NEAR(st.D / 0.261, 1.0, 0.05);
}
