#include "core/run/run_driver.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/cells/cell_placement.hpp"
#include "core/cells/cells_initial.hpp"
#include "core/cells/wall_layer.hpp"
#include "core/io/append_file.hpp"
#include "core/io/atomic_file.hpp"
#include "core/run/cell_update_cycle.hpp"
#include "core/run/checkpoint.hpp"
#include "core/run/instability.hpp"
#include "core/run/phase_clock.hpp"
#include "core/run/post_processing.hpp"
#include "core/run/progress_line.hpp"
#include "core/run/provenance.hpp"
#include "core/run/resume_state.hpp"
#include "core/run/stop_signal.hpp"
#include "core/run/summary_json.hpp"
#include "core/run/timeseries_row.hpp"
#include "core/run/vtk_snapshot.hpp"
#include "core/shear_protocol.hpp"

namespace rbc::run {

namespace fs = std::filesystem;

void initialise_at_rest(FluidSolver& solver) { solver.set_rest_state(); }

RunResult run_scene(const scene::Scene& s, const LatticeUnits& u, FluidSolver& solver, const RunOptions& opt,
                    CellStages* cells) {
  const std::string scene_toml = s.to_toml(), ts_path = opt.out_dir + "/timeseries.csv";
  if (!opt.resume) {  // every file whole or absent, every write checked (docs/reliability.md)
    fs::create_directories(opt.out_dir);
    io::write_file_atomic(opt.out_dir + "/scene.toml", scene_toml);
    const std::string placement = cells::cells_initial_csv(s, u);
    if (!placement.empty()) io::write_file_atomic(opt.out_dir + "/cells_initial.csv", placement);
  }
  const StagePlan plan = assemble_stages(s, u);
  print_stage_plan(plan, std::cerr);

  const ShearProtocol shear{s.oscillatory(), u.f, u.U_wall, static_cast<double>(u.pre_steps)};
  // Time of step n in strain, t = 0 where the oscillation starts (after the pre-shear).
  const long long n_pre = u.pre_steps;
  auto strain_at = [&](long long n) { return static_cast<double>(n - n_pre) * u.gamma_dot0; };
  solver.set_collision(u.collision);
  const Grid& g = solver.grid();
  const double lups_per_step = static_cast<double>(g.nodes());
  // What the loop carries from step to step (a checkpoint saves it; core/run/checkpoint.hpp).
  LoopState st;
  st.next_vtk = s.vtk_interval > 0 ? s.vtk_interval * u.steps_per_strain : -1;
  // Rows at (n - n_pre) = k sample_every: with a pre-shear the first is the earliest such step
  // >= 1, so that a row falls on t = 0 and the oscillation's rows are those of a run without it.
  st.next_sample = n_pre == 0 ? u.sample_every
                              : std::ceil((1.0 - static_cast<double>(n_pre)) / u.sample_every) * u.sample_every;
  st.next_checkpoint = s.checkpoint_interval > 0 ? s.checkpoint_interval * u.steps_per_strain : -1;
  st.u_prof.assign(g.ny, {});
  auto &t_s = st.t_s, &gd_s = st.gd_s, &tw_s = st.tw_s, &mu_s = st.mu_s;  // kept for the summary
  auto& snapshots = st.snapshots;
  int& vtk_index = st.vtk_index;
  double &next_vtk = st.next_vtk, &next_sample = st.next_sample;
  const AnalysisWindow window = analysis_window(s);
  std::vector<double> rho_f, u_f;  // scratch of the velocity profile's samples
  // phi_y and the cell-depleted layer over the second half of the run (core/cells/wall_layer.hpp).
  std::unique_ptr<cells::WallLayer> layer;
  const double t_layer = 0.5 * s.t_end;
  std::vector<membrane::Tri> triangles;  // of every cell's mesh (the membranes' .vtp)
  if (cells) {
    const membrane::TriMesh mesh = cells::reference_shape(s);
    layer = std::make_unique<cells::WallLayer>(g, u.a0, s.Lx, s.Lz, mesh.elements, mesh.num_nodes());
    triangles = mesh.elements;
  }
  RunResult r;
  r.start_utc = utc_now();
  std::optional<io::AppendFile> ts_file;  // timeseries.csv grows as the run goes
  if (opt.resume) {  // in place of the initial state: the checkpoint's, and its rows
    st = resume_state(opt.out_dir, scene_toml, ts_path, solver, cells, layer.get());
    ts_file.emplace(ts_path, io::AppendFile::Mode::kAppend);
    r.last = st.last;
    r.resumed_from_step = st.n;
  } else {
    ts_file.emplace(ts_path, io::AppendFile::Mode::kCreate);
    ts_file->write(timeseries_header(cells != nullptr, s.stresslet_split));
    if (cells) cells->start(solver);  // velocity at t_0 for the first observables; viscosity field
  }
  std::ostream& ts = ts_file->stream();  // a failed write throws io::WriteError
  ts.precision(12);
  WallExchange& previous = st.previous;
  const long long n0 = st.n;
  const double wall_before = st.wall_seconds;  // earlier invocations of a resumed run
  const auto t0 = std::chrono::steady_clock::now();
  ProgressLine progress(opt.progress, s.progress_seconds, s.t_end, u.total_steps, n0, lups_per_step);
  // Rows are at integer times t_n (n >= 1): the cells' state is that of t_n, before step n; the
  // wall stress is the mean of the exchanges of steps n-1 and n (at t_n -+ 1/2): second order.
  PhaseClock clock(st.phase_seconds);
  long long saved_at = -1;  // the step of the last checkpoint this invocation wrote
  CellUpdateCycle cycle(s.update_every, st.cell_cycle_start);  // a resumed run goes on mid-cycle
  auto save_checkpoint = [&](long long next) {
    st.n = next;
    st.cell_cycle_start = cycle.start();
    ts_file->sync();  // the rows the checkpoint counts are on disk before it
    st.ts_bytes = static_cast<long long>(fs::file_size(ts_path));
    st.last = r.last;
    st.wall_seconds = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.phase_seconds = clock.all();
    write_checkpoint(opt.out_dir, scene_toml, st, solver, cells, layer.get());
    saved_at = next;
  };
  // Momentum the walls gave the suspension in the last step: the fluid's momentum exchange, less
  // the force the cells gave the walls directly (adjoint wall rule, core/ibm/wall_force.hpp).
  auto wall_momentum = [&]() {
    WallExchange e = solver.last_wall_exchange();
    if (cells) {
      const WallExchange d = cells->wall_force();
      e.top -= d.top;
      e.bottom -= d.bottom;
    }
    return e;
  };
  for (long long n = n0; n < u.total_steps; ++n) {
    clock.lap(PhaseClock::kOutput);  // the previous step's bookkeeping, VTK and progress
    const bool sample = n >= 1 && static_cast<double>(n - n_pre) >= next_sample;
    CellObservables obs{};
    double membrane_mu = 0;  // output.stresslet_split: mu_sp's membrane term
    if (cells) {  // immersed boundary: membrane forces of t_n onto the lattice (Guo forcing)
      if (cycle.begins_at(n)) cells->spread_forces(solver);  // a sample step always begins one
      clock.lap(PhaseClock::kForces);
      if (sample) obs = cells->observe(solver, shear.walls(static_cast<double>(n)));
      if (sample && s.stresslet_split) membrane_mu = cells->membrane_mu_sp(solver, shear.walls(static_cast<double>(n)));
      clock.lap(PhaseClock::kObservables);
    }
    solver.step(shear.walls(n + 0.5));  // walls and momentum exchange act at mid-step
    clock.lap(PhaseClock::kFluid);
    if (sample) {
      // Pre-shear rows at k sample_every (k <= 0, by multiplication: one falls on t = 0 exactly);
      // then sample_every, 2 sample_every, ... added as in a run without pre-shear.
      if (next_sample <= 0)
        next_sample = (std::round(next_sample / u.sample_every) + 1.0) * u.sample_every;
      else
        next_sample += u.sample_every;
      const double tw = 0.5 * (wall_stress_ratio(previous, g, u.mu0, u.gamma_dot0) +
                               wall_stress_ratio(wall_momentum(), g, u.mu0, u.gamma_dot0));
      const double t = strain_at(n), gd = shear.gamma_dot_ratio(static_cast<double>(n));
      if (const char* bad = first_non_finite(tw, cells ? &obs : nullptr)) {
        ts_file->flush();  // the rows so far stay for diagnosis; no summary.json is written
        throw std::runtime_error(instability_message(bad, t, n));
      }
      write_timeseries_row(ts, t, gd, tw, cells ? &obs : nullptr, s.stresslet_split ? &membrane_mu : nullptr);
      t_s.push_back(t);
      gd_s.push_back(gd);
      tw_s.push_back(tw);
      mu_s.push_back(obs.mu_sp);
      r.last = obs;
      if (layer && t >= t_layer) layer->add_sample(cells->node_positions());  // nodes of t_n
    }
    const bool sample_next = static_cast<double>(n + 1 - n_pre) >= next_sample;
    if (sample_next) previous = wall_momentum();  // next row
    clock.lap(PhaseClock::kOutput);
    const bool vtk_due = s.vtk && next_vtk > 0 && n + 1 >= next_vtk;
    const bool checkpoint_due = st.next_checkpoint > 0 && n + 1 >= st.next_checkpoint && n + 1 < u.total_steps;
    if (cells && cycle.ends_after(n, sample_next || vtk_due || n + 1 == u.total_steps)) {  // nodes move with the fluid of t_{n+1}; viscosity follows
      try {  // a marker not finite or beyond a wall, or a cell wider than the box: diverged
        cells->advect(solver, shear.walls(n + 1.0), cycle.close_after(n));
        clock.lap(PhaseClock::kNodeUpdate);
        cells->update_viscosity(solver);
        clock.lap(PhaseClock::kViscosity);
      } catch (const std::domain_error& e) {
        ts_file->flush();
        throw std::runtime_error(instability_message(e.what(), strain_at(n + 1), n + 1));
      }
    }
    const double t_int = strain_at(n + 1);  // fields are at integer time n + 1
    if (sample && window.periods > 0 && t_int >= window.t_from) {
      st.t_prof.push_back(t_int);
      sample_velocity_profile(solver, u.U_wall, st.u_prof, rho_f, u_f);
    }
    if (vtk_due) {
      next_vtk += s.vtk_interval * u.steps_per_strain;
      write_vtk_snapshot(opt.out_dir, vtk_index++, strain_at(n + 1), solver, u, cells, shear.walls(n + 1.0), triangles,
                         s.vtk_force, snapshots);
    }
    if (progress.due()) {
      ts_file->flush();  // rows on disk as the run goes (tail -f timeseries.csv)
      progress.print(n + 1, strain_at(n + 1));
    }
    if (checkpoint_due) {
      st.next_checkpoint += s.checkpoint_interval * u.steps_per_strain;
      save_checkpoint(n + 1);
    }
    // SIGTERM / SIGINT (core/run/stop_signal.hpp): this step done, a checkpoint, then stop.
    if (stop_signal() != 0 && n + 1 < u.total_steps) {
      if (saved_at != n + 1) save_checkpoint(n + 1);
      r.stopped = true;
      r.steps = n + 1;
      return r;
    }
    if (opt.stop_after_steps > 0 && n + 1 >= opt.stop_after_steps) {  // as if killed here (tests)
      ts_file->flush();
      r.stopped = true;
      r.steps = n + 1;
      return r;
    }
  }
  ts_file->sync();  // every row on disk before summary.json says the run finished
  ts_file->close();
  clock.lap(PhaseClock::kOutput);
  for (int p = 0; p < PhaseClock::kCount; ++p)  // cell-free: only the fluid and the output ran
    if (cells || p == PhaseClock::kFluid || p == PhaseClock::kOutput)
      r.phase_seconds.emplace_back(PhaseClock::kNames[p], clock.seconds(p));
  r.steps = u.total_steps;
  r.samples = static_cast<long long>(t_s.size());
  r.wall_seconds = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.mlups = r.steps * lups_per_step / std::max(r.wall_seconds, 1e-12) * 1e-6;
  progress.finish();
  // The final state, unless the loop's last snapshot was of it (t_end a multiple of vtk_interval).
  if (s.vtk && (snapshots.empty() || snapshots.back().first != strain_at(u.total_steps)))
    write_vtk_snapshot(opt.out_dir, vtk_index++, strain_at(u.total_steps), solver, u, cells,
                       shear.walls(static_cast<double>(u.total_steps)), triangles, s.vtk_force, snapshots);

  // After the loop, from the rows (core/run/post_processing.hpp).
  const VelocityProfile vprofile = compare_with_stokes_layer(s, u, g, st, window, cells != nullptr, opt.out_dir, r);
  if (layer) write_wall_layer(*layer, g, opt.out_dir, r);
  if (cells) analyse_rheology(s, st, layer.get(), vprofile, r);
  assess_run_quality(s, ts_path, r);

  // Last, whole or not at all: summary.json exists only for a run that finished (docs/reliability.md).
  io::write_file_atomic(opt.out_dir + "/summary.json",
                        summary_json(s, u, r, plan, solver.backend(), opt.threads, cells, layer.get()));
  return r;
}

}  // namespace rbc::run
