#pragma once
// What a run computes from its rows after the time loop (core/run/run_driver.cpp), one step per
// file, each filling its part of RunResult and writing its file of the run directory:
//   velocity_profile.cpp   profile.csv and the wall stress against the Stokes layer (chapter 1)
//   wall_layer_output.cpp  phi_y.csv and the cell-depleted layer (core/cells/wall_layer.hpp)
//   rheology_output.cpp    eta', eta'' by the DFT analysis (paper app. D), the shear rate the cells see
//   quality_output.cpp     each observable's fluctuation (core/analysis/signal_quality.hpp)
#include <complex>
#include <string>
#include <vector>

#include "core/cells/wall_layer.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/run/checkpoint.hpp"
#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"

namespace rbc::run {

// The last whole periods (at most 10) of an oscillatory run, after at least half the run so
// the start-up transient has decayed (the DFT analysis of core/analysis refines this).
struct AnalysisWindow {
  int periods = 0;
  double t_from = 1e300;
};
AnalysisWindow analysis_window(const scene::Scene& s);

// In the loop, at a sample in the window: each row's mean u_z / U_wall appended to u_prof[y].
void sample_velocity_profile(FluidSolver& solver, double U_wall, std::vector<std::vector<double>>& u_prof,
                             std::vector<double>& rho_scratch, std::vector<double>& u_scratch);

// The velocity profile's first harmonic per row, y in a0 from the mid-plane and u_z/U_wall as
// a complex amplitude against gamma_dot.
struct VelocityProfile {
  std::vector<double> y;
  std::vector<std::complex<double>> U;
};
// Cell-free: the wall stress's harmonic against the Stokes layer (r.has_fit ...); with samples
// of the profile: profile.csv beside the analytic profile.
VelocityProfile compare_with_stokes_layer(const scene::Scene& s, const LatticeUnits& u, const Grid& g,
                                          const LoopState& st, const AnalysisWindow& w, bool has_cells,
                                          const std::string& out_dir, RunResult& r);

void write_wall_layer(const cells::WallLayer& layer, const Grid& g, const std::string& out_dir, RunResult& r);

// Cells in oscillatory shear, the rows with t >= 0 (the pre-shear's are left out, paper II.C).
void analyse_rheology(const scene::Scene& s, const LoopState& st, const cells::WallLayer* layer,
                      const VelocityProfile& profile, RunResult& r);

// From timeseries.csv as written; prints a warning per observable that swings.
void assess_run_quality(const scene::Scene& s, const std::string& ts_path, RunResult& r);

}  // namespace rbc::run
