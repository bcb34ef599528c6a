#pragma once
// The run contract: the time loop shared by every backend, the sampling cadence,
// the progress line and the run directory:
//   scene.toml       resolved scene
//   timeseries.csv   t, gamma_dot, wall_stress, then the scene's observables
//   summary.json     backend, threads, steps, wall_seconds, mlups, stages, lattice quantities
//   fields_*.vti, cells_*.vtp, fields.pvd   VTK snapshots for ParaView: fluid, membranes
//   phi_y.csv        cells: y, phi_y, phi_y_std over t >= t_end/2 (core/cells/wall_layer.hpp)
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/analysis/signal_quality.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/run/cell_stages.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"

namespace rbc::run {

struct RunOptions {
  std::string out_dir;
  int threads = 1;
  bool progress = true;
  // Go on from out_dir/checkpoint.bin (`rbcrheo resume`; core/run/checkpoint.hpp): the scene
  // must be the run's own, and timeseries.csv loses the rows written after the checkpoint.
  bool resume = false;
  long long stop_after_steps = 0;  // > 0: stop after this step as if killed (tests of resume)
};

struct Stage {
  std::string name, detail;
};
// The stages this scene needs, and those left out with the reason (principle 4, docs/decisions.md).
struct StagePlan {
  std::vector<Stage> run, left_out;
};
StagePlan assemble_stages(const scene::Scene& s, const LatticeUnits& u);
void print_stage_plan(const StagePlan& plan, std::ostream& o);  // the run header's "stages:" block

struct RunResult {
  long long steps = 0;
  double wall_seconds = 0, mlups = 0;  // wall_seconds: all invocations of a resumed run
  long long samples = 0;               // rows in timeseries.csv
  long long resumed_from_step = -1;    // >= 0: this invocation resumed a checkpoint of that step
  bool stopped = false;                // stop_after_steps or a signal ended it; nothing after the rows written
  std::string start_utc;               // when this invocation started (summary.json's provenance)
  // Oscillatory runs: wall-stress harmonic over the last whole periods vs the Stokes layer.
  bool has_fit = false;
  int fit_periods = 0;
  double amplitude = 0, delta = 0;               // measured |tau_w|/(mu0 gamma_dot0), phase vs gamma_dot
  double amplitude_theory = 0, delta_theory = 0;  // analytic Stokes layer (core/analytic)
  CellObservables last{};                          // cell observables of the last row
  // Wall-clock seconds of the time loop by phase (core/run/phase_clock.hpp), in its order.
  std::vector<std::pair<std::string, double>> phase_seconds;
  // Cells in oscillatory shear: mu_sp analysed with core/analysis (paper app. D)
  bool has_rheology = false;
  double mu_amplitude = 0, delta_mu = 0, eta_prime = 0, eta_double_prime = 0;
  int rheology_periods = 0;
  // The shear rate the cells see (core/analysis/seen_shear_rate.hpp): amplitude over gamma_dot0,
  // phase against gamma_dot; the cell-free Stokes layer's phase at mu_eff = 1 + eta' [mu0].
  bool has_seen = false;
  double seen_amplitude = 0, seen_phase = 0, mu_eff = 0, stokes_lag = 0;
  std::vector<std::string> rheology_warnings;
  // Cells: phi_y and the cell-depleted layer over t >= t_end/2 (core/cells/wall_layer.hpp), in a0.
  bool has_wall_layer = false;
  int layer_samples = 0;
  double cdpl = 0, cdpl_std = 0, dy_max = 0, phi_gap = 0;
  // Each observable's fluctuation over t >= t_end/2 (core/analysis/signal_quality.hpp).
  bool has_quality = false;
  analysis::QualityReport quality;
};

// cells: the cell stages when the scene has cells (nullptr: cell-free).
RunResult run_scene(const scene::Scene& s, const LatticeUnits& u, FluidSolver& solver, const RunOptions& opt,
                    CellStages* cells = nullptr);

// Initial state: fluid at rest, rho = 1 (post-collision populations = equilibrium).
void initialise_at_rest(FluidSolver& solver);

}  // namespace rbc::run
