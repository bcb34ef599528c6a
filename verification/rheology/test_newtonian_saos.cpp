// Newtonian check: "a cell-free SAOS run's wall stress has the
// amplitude and phase of the Stokes-layer theory".
//
// A cell-free oscillatory scene goes through the real run contract (rbc::run::run_scene with the
// reference solver, into a temporary run directory); its timeseries.csv (wall_stress vs
// gamma_dot) is analysed with the rheology analysis (rbc::analysis::analyze_oscillatory, docs/method/04) and the
// amplitude and delta are compared with analytic::StokesLayer{Re, f_in, H}.wall_stress().
//
// Tolerance budget (each term says where it comes from):
//  * LBM discretisation: the convergence study of docs/method/01-lattice-boltzmann.md sec. 1.4
//    (LbmStokesLayer.ConvergesAtSecondOrderInAmplitudeAndPhase) measures, for this very case
//    (Re = 1, f_in = 0.5, H = 4 a0, tau = 0.8) at a0 = 8, a wall-stress amplitude error of
//    1.161e-4 (relative) and a phase error of 1.063e-4 rad; times a safety factor 3 (that study
//    starts from the exact field and fits periods 3-5 by least squares; here the run starts at
//    rest and the window is chosen by the analysis).
//  * Analysis window: whole periods of f_in on a uniform grid, so the DFT is exact
//    (DftPhase.WholePeriodsExactRecovery, <= 1e-12); samples_per_period = 128 divides the
//    1280 steps per period, so the sampling is uniform and the resampling bound (reported as
//    resample_bound; delta errs by <= 4x it, the amplitude by <= 8x, chapter 04 sec. 4.2 step 4)
//    is zero; it is added anyway.
//  * Transient: detected with tolerance kTransientTol = 1e-6 (every period in the window has
//    its amplitude within 1e-6 of the steady one); 2x that is added. A window of only the last
//    5 periods must agree to that level (the transient is not in the window).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/analysis/complex_viscosity.hpp"
#include "core/analysis/csv_table.hpp"
#include "core/analysis/rheology_analysis.hpp"
#include "core/analytic/stokes_layer.hpp"
#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "reference/lbm_solver.hpp"

namespace fs = std::filesystem;
using namespace rbc;

namespace {

// docs/method/01-lattice-boltzmann.md sec. 1.4, convergence table, row a0 = 8 (|tau_w| and phi_w).
constexpr double kLbmAmpErrA08 = 1.161e-4;    // relative
constexpr double kLbmPhaseErrA08 = 1.063e-4;  // rad
constexpr double kSafety = 3.0;
constexpr double kTransientTol = 1e-6;

struct Case {
  std::string name;
  double H, Re, f_in, t_end;
};

struct Outcome {
  analysis::RheologyResult res, late;  // full window after the transient; its last 5 periods
  run::RunResult run;                  // the run summary's own least-squares fit (last periods)
  std::complex<double> theory;
  double Ma = 0;
  double tol_amp = 0, tol_phase = 0;
};

std::string scene_text(const Case& c) {
  char b[640];
  std::snprintf(b, sizeof b,
                "name = \"%s\"\n"
                "[domain]\na0_nodes = 8\nH = %.17g\nLx = 0.125\nLz = 0.125\n"  // 1 x (8 H) x 1 lattice
                "[fluid]\nRe = %.17g\ntau0 = 0.8\n"
                "[shear]\nmode = \"oscillatory\"\nf_in = %.17g\nt_end = %.17g\nsamples_per_period = 128\n"
                "[output]\nvtk = false\n",
                c.name.c_str(), c.H, c.Re, c.f_in, c.t_end);
  return b;
}

Outcome run_and_analyse(const Case& c) {
  const fs::path dir = fs::temp_directory_path() / ("rbcrheo_newtonian_" + c.name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const scene::Scene s = scene::load_scene_text(scene_text(c), c.name);
  const LatticeUnits u = derive_units(s);
  reference::LbmSolver solver(u.grid, u.tau0);
  run::initialise_at_rest(solver);
  Outcome o;
  o.run = run::run_scene(s, u, solver, run::RunOptions{dir.string(), 1, false});
  o.Ma = u.Ma_wall;

  // The run directory as external tools see it.
  EXPECT_TRUE(fs::exists(dir / "scene.toml"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  const auto table = analysis::CsvTable::read((dir / "timeseries.csv").string());
  const auto& t = table.column("t");
  const analysis::Signal in{t, table.column("gamma_dot"), "gamma_dot"};
  const analysis::Signal out{t, table.column("wall_stress"), "wall_stress"};
  analysis::AnalysisOptions opt;
  opt.f_in = s.f_in;
  opt.tolerance = kTransientTol;
  o.res = analysis::analyze_oscillatory(in, out, {}, opt);
  // The last 5 periods of the same window (same grid points).
  analysis::AnalysisOptions late = opt;
  late.periods = 5;
  late.start = o.res.window_start + static_cast<double>(o.res.periods_used - late.periods) / s.f_in;
  o.late = analysis::analyze_oscillatory(in, out, {}, late);
  fs::remove_all(dir);

  o.theory = analytic::StokesLayer{s.Re, s.f_in, s.H}.wall_stress();
  const double rb = std::isfinite(o.res.resample_bound) ? o.res.resample_bound : 0.0;
  o.tol_amp = kSafety * kLbmAmpErrA08 + 8 * rb + 2 * kTransientTol;
  o.tol_phase = kSafety * kLbmPhaseErrA08 + 4 * rb + 2 * kTransientTol;

  const double A = o.res.amplitude, d = o.res.delta, At = std::abs(o.theory), dt = std::arg(o.theory);
  std::printf("  Newtonian check '%s': Re=%g f_in=%g H=%g a0, a0=8 nodes, tau0=0.8 (%lldx%dx%d lattice)\n",
              c.name.c_str(), s.Re, s.f_in, s.H, static_cast<long long>(u.grid.nx), u.grid.ny, u.grid.nz);
  std::printf("  delta_S/a0 = %.4g, delta_S/H = %.4g; window t = %.6g .. %.6g: %zu periods x %zu samples "
              "(transient ends at t = %.6g, deviation %.2e), resample_bound %.2e\n",
              u.stokes_layer_a0, u.stokes_layer_a0 / s.H, o.res.window_start, o.res.window_end, o.res.periods_used,
              o.res.samples_per_period, o.res.transient_end, o.res.transient_deviation, o.res.resample_bound);
  std::printf("  %-32s %14s %14s %11s %11s\n", "", "measured", "Stokes theory", "error", "tolerance");
  std::printf("  %-32s %14.8f %14.8f %11.3e %11.3e\n", "|tau_w|/(mu0 gamma_dot0)", A, At, A / At - 1, o.tol_amp);
  std::printf("  %-32s %14.8f %14.8f %11.3e %11.3e\n", "delta [rad]", d, dt, d - dt, o.tol_phase);
  std::printf("  %-32s %14.8f %14.8f\n", "delta/pi", o.res.delta_over_pi, dt / M_PI);
  std::printf("  run summary fit (last %d periods, least squares): |tau_w| %.8f, delta %.8f\n", o.run.fit_periods,
              o.run.amplitude, o.run.delta);
  std::printf("  |dA|/A, |d delta| vs the window: last 5 periods %.1e, %.1e; run summary fit %.1e, %.1e\n",
              std::fabs(o.late.amplitude / A - 1), std::fabs(o.late.delta - d), std::fabs(o.run.amplitude / A - 1),
              std::fabs(o.run.delta - d));
  return o;
}

bool has_warning(const analysis::RheologyResult& r, const std::string& s) {
  for (const auto& w : r.warnings)
    if (w.find(s) != std::string::npos) return true;
  return false;
}

// Checks common to both cases: window, theory agreement, transient gone, estimators agree.
void check_common(const Outcome& o, double f_in) {
  const auto& r = o.res;
  // Paper sec. II.C: >= 10 periods and >= 100 samples per period, no warning about either.
  EXPECT_GE(r.periods_used, 10u);
  EXPECT_GE(r.samples_per_period, 100u);
  EXPECT_TRUE(r.transient_found);
  EXPECT_LE(r.transient_deviation, kTransientTol);
  EXPECT_NEAR(r.f_peak, f_in, 1e-12 * f_in);      // input peak at bin M (whole periods)
  EXPECT_NEAR(r.f_peak_out, f_in, 1e-12 * f_in);  // the stress responds at f_in
  EXPECT_FALSE(has_warning(r, "samples per period"));
  EXPECT_FALSE(has_warning(r, "whole periods in the window"));
  EXPECT_FALSE(has_warning(r, "peak of"));
  // Amplitude and phase of the Stokes layer.
  EXPECT_LE(std::fabs(r.amplitude / std::abs(o.theory) - 1), o.tol_amp);
  EXPECT_LE(std::fabs(analysis::wrap_phase(r.delta - std::arg(o.theory))), o.tol_phase);
  // Linear response: harmonics 2-5 at most the BGK compressibility level Ma^2 (units.hpp).
  ASSERT_EQ(r.harmonics.size(), 4u);
  for (const auto& h : r.harmonics) EXPECT_LE(h.amplitude_ratio, o.Ma * o.Ma) << "harmonic " << h.order;
  // The transient is not in the window: its last 5 periods give the same answer.
  EXPECT_LE(std::fabs(o.late.amplitude / r.amplitude - 1), 2 * kTransientTol);
  EXPECT_LE(std::fabs(o.late.delta - r.delta), 2 * kTransientTol);
  // Two independent estimators of the same periodic state: the run summary's least-squares
  // fit on the raw samples (core/run) and the DFT of the analysis (core/analysis).
  ASSERT_TRUE(o.run.has_fit);
  EXPECT_LE(std::fabs(o.run.amplitude / r.amplitude - 1), 2 * kTransientTol);
  EXPECT_LE(std::fabs(o.run.delta - r.delta), 2 * kTransientTol);
  EXPECT_NEAR(o.run.amplitude_theory, std::abs(o.theory), 1e-14);
  EXPECT_NEAR(o.run.delta_theory, std::arg(o.theory), 1e-14);
  // The derived quantities follow the chapter-04 conventions.
  EXPECT_NEAR(r.eta_prime, r.amplitude * std::cos(r.delta), 1e-12);
  EXPECT_NEAR(r.eta_double_prime, -r.amplitude * std::sin(r.delta), 1e-12);
}

}  // namespace

// Thin Stokes layer: the case of the convergence study (delta_S = 0.80 a0 against H/2 = 2 a0).
TEST(NewtonianSaos, ThinStokesLayerWallStressAmplitudeAndPhase) {
  // 15 periods: the transient (slowest odd mode exp(-(2 pi/H)^2 t/Re), a factor e^-4.9 per
  // period) is below 1e-6 after ~3 periods, leaving >= 10 whole periods for the window.
  const Case c{"thin_layer", 4.0, 1.0, 0.5, 30.0};
  const Outcome o = run_and_analyse(c);
  check_common(o, c.f_in);
  // The wall stress of a thin Stokes layer leads gamma_dot (theory: delta -> pi/4 as the layer
  // thins, approached from above, arg coth((1+i) b) > 0; here 0.254 pi) ...
  EXPECT_GT(std::arg(o.theory), 0.0);
  EXPECT_GT(o.res.delta, 0.0);
  // ... so the analysis warns that delta is outside the paper's [-pi/2, 0] (the paper's range
  // is for suspensions' mu_sp, not for this Newtonian wall stress; chapter 04 sec. 4.1 note).
  EXPECT_TRUE(has_warning(o.res, "outside [-1/2, 0]"));
  // eta'' < 0 here: a leading stress, not viscoelastic storage.
  EXPECT_LT(o.res.eta_double_prime, 0.0);
}

// Slow oscillation: delta_S = 1/sqrt(pi Re f_in) = 3.99 a0 = 4 H >> H, so the flow is nearly
// the quasi-steady Couette flow: amplitude -> 1, delta -> 0. With a = 2 pi Re f_in (H/2)^2,
// (kH/2)^2 = i a and x coth x = 1 + x^2/3 - x^4/45 + ..., so |theory| = 1 + 7a^2/90 + O(a^3)
// and arg = a/3 + O(a^3). The same tolerances hold: every LBM error term of the study is
// O((dx/delta_S)^2) or O(omega dt) and both are smaller here than in the thin-layer case at the
// same a0 and tau (Couette flow itself is exact, LbmCouette.SteadyProfileAndWallStressExact).
TEST(NewtonianSaos, SlowOscillationTendsToQuasiSteadyCouette) {
  // H = 1 a0 (8 rows): 32000 steps per period; 10.5 periods (the transient decays by
  // exp(-(2 pi/H)^2/(Re f_in)) ~ e^-1974 per period, so 10 whole periods remain).
  const Case c{"slow", 1.0, 1.0, 0.02, 10.5 / 0.02};
  const Outcome o = run_and_analyse(c);
  check_common(o, c.f_in);
  const double a = 2 * M_PI * c.Re * c.f_in * (c.H / 2) * (c.H / 2);
  const double At = std::abs(o.theory), dt = std::arg(o.theory);
  // The theory is in its slow limit (expansion good to O(a^3) = 3e-5 of the values).
  EXPECT_NEAR(At, 1 + 7 * a * a / 90, a * a * a);
  EXPECT_NEAR(dt, a / 3, a * a * a);
  // Measured: amplitude -> 1 and delta -> 0 within the theory's own distance from them.
  EXPECT_LE(std::fabs(o.res.amplitude - 1), (At - 1) + o.tol_amp);
  EXPECT_GT(o.res.delta, 0.0);  // still leads, by the theory's a/3
  EXPECT_LE(o.res.delta, dt + o.tol_phase);
}
