#include "core/run/run_driver.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/analysis/lsq_harmonic.hpp"
#include "core/analysis/rheology_analysis.hpp"
#include "core/analysis/seen_shear_rate.hpp"
#include "core/analytic/stokes_layer.hpp"
#include "core/cells/cell_placement.hpp"
#include "core/cells/cells_initial.hpp"
#include "core/cells/wall_layer.hpp"
#include "core/input_error.hpp"
#include "core/io/append_file.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/membrane_vtp.hpp"
#include "core/io/vtk_writer.hpp"
#include "core/run/checkpoint.hpp"
#include "core/analysis/csv_table.hpp"
#include "core/run/phase_clock.hpp"
#include "core/run/stop_signal.hpp"
#include "core/run/provenance.hpp"
#include "core/run/summary_json.hpp"
#include "core/shear_protocol.hpp"

namespace rbc::run {

namespace fs = std::filesystem;

void initialise_at_rest(FluidSolver& solver) {
  const Grid& g = solver.grid();
  std::vector<double> rho(g.nodes(), 1.0), u(3 * g.nodes(), 0.0);
  solver.set_populations(equilibrium_populations(g, rho, u));
}

namespace {

// The first sampled quantity that is not finite, or nullptr (a diverged run, docs/stability.md).
const char* first_non_finite(double wall_stress, const CellObservables* c) {
  if (!std::isfinite(wall_stress)) return "wall_stress";
  if (!c) return nullptr;
  const std::pair<const char*, double> v[] = {{"mu_sp", c->mu_sp},     {"N1", c->N1},       {"N2", c->N2},
                                              {"taylor_D", c->taylor_D}, {"a_max", c->a_max}, {"theta", c->theta},
                                              {"T1", c->T1},           {"T_iso", c->T_iso}};
  for (const auto& [name, x] : v)
    if (!std::isfinite(x)) return name;
  return nullptr;
}

std::string instability_message(const std::string& what, double t, long long step) {
  std::ostringstream o;
  o << "numerical instability at t = " << t << " (step " << step << "): " << what
    << (what.find(' ') == std::string::npos ? " is not finite" : "")
    << ". The usual cause is a membrane too stiff for the explicit coupling: keep the membrane "
       "stability number K dt/(mu0 h) that `rbcrheo info` prints below about 46 (raise cells.Ca0 or "
       "domain.a0_nodes, lower fluid.Re, or coarsen cells.mesh_level; docs/stability.md). "
       "timeseries.csv keeps the rows up to here; no summary.json is written.";
  return o.str();
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char b[32];
  const long long t = static_cast<long long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%lldh%02lldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(b, sizeof b, "%lldm%02llds", t / 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%llds", t);
  return b;
}

std::string snapshot_file(const char* stem, std::size_t index, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06zu.%s", stem, index, ext);
  return name;
}

// One VTK snapshot (docs/run-directory.md): the fluid's fields_N.vti, with cells the membranes'
// cells_N.vtp, then fields.pvd listing every snapshot so far, each file its own part.
void write_fields(const std::string& dir, int index, double strain, FluidSolver& solver, const LatticeUnits& u,
                  CellStages* cells, const WallSpeeds& walls, const std::vector<membrane::Tri>& triangles,
                  std::vector<std::pair<double, std::string>>& snapshots) {
  std::vector<double> rho, vel;
  solver.macroscopic(rho, vel);
  for (double& v : vel) v /= u.U_wall;  // velocity over the wall-speed amplitude
  const std::string name = snapshot_file("fields", index, "vti");
  io::write_vti(dir + "/" + name, solver.grid(), u.a0, {{"rho", 1, &rho}, {"u_over_Uwall", 3, &vel}});
  if (cells) {
    const Grid& g = solver.grid();
    io::write_membrane_vtp(dir + "/" + snapshot_file("cells", index, "vtp"), triangles,
                           cells->membrane_snapshot(solver, walls),
                           {static_cast<double>(u.a0), g.nx, g.ny, g.nz, u.U_wall});
  }
  snapshots.emplace_back(strain, name);
  std::vector<io::PvdDataSet> sets;
  for (std::size_t k = 0; k < snapshots.size(); ++k) {  // snapshot k is fields_k.vti (and cells_k.vtp)
    sets.push_back({snapshots[k].first, 0, snapshots[k].second});
    if (cells) sets.push_back({snapshots[k].first, 1, snapshot_file("cells", k, "vtp")});
  }
  io::write_pvd(dir + "/fields.pvd", sets);
}

// Resume (docs/reliability.md): the checkpoint (checkpoint.prev.bin when checkpoint.bin is
// damaged), then timeseries.csv cut back to the checkpoint's rows. Refusals change nothing.
LoopState resume_state(const std::string& dir, const std::string& scene_toml, const std::string& ts_path,
                       FluidSolver& solver, CellStages* cells, cells::WallLayer* layer) {
  const ResumePoint rp = choose_checkpoint(dir);
  if (!rp.fallback.empty()) std::cerr << "resume: " << rp.fallback << "; going on from " << rp.file.path << "\n";
  LoopState st = read_checkpoint(rp.file, scene_toml, solver, cells, layer);
  std::error_code ec;
  const auto have = fs::file_size(ts_path, ec);
  if (ec || have < static_cast<std::uintmax_t>(st.ts_bytes))
    throw InputError("resume: " + ts_path + " holds " +
                     (ec ? std::string("nothing") : std::to_string(have) + " bytes") + ", the checkpoint " +
                     rp.file.path + " needs its first " + std::to_string(st.ts_bytes) + " bytes");
  if (!rp.fallback.empty() && fs::exists(fs::path(dir) / kCheckpointFile)) {  // else the next write keeps it
    fs::remove(fs::path(dir) / kCheckpointFile);
    std::cerr << "resume: removed the damaged " << (fs::path(dir) / kCheckpointFile).string() << "\n";
  }
  fs::resize_file(ts_path, static_cast<std::uintmax_t>(st.ts_bytes));  // drop rows past the checkpoint
  return st;
}

}  // namespace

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
  std::cerr << "stages:";
  for (const auto& st : plan.run) std::cerr << " " << st.name;
  std::cerr << "\n";
  for (const auto& st : plan.run) std::cerr << "  + " << st.name << ": " << st.detail << "\n";
  for (const auto& st : plan.left_out) std::cerr << "  - " << st.name << " (left out: " << st.detail << ")\n";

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
  // Analysis window: the last whole periods (at most 10), after at least half the run so the
  // start-up transient has decayed (the DFT analysis of core/analysis refines this).
  const bool profile = s.oscillatory();
  const int window_periods = s.oscillatory() ? static_cast<int>(std::min(10.0, std::floor(s.t_end * s.f_in / 2))) : 0;
  const double t_window = window_periods > 0 ? s.t_end - window_periods / s.f_in : 1e300;
  auto& t_prof = st.t_prof;
  auto& u_prof = st.u_prof;
  std::vector<double> rho_f, u_f;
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
    ts_file->write(cells ? "t,gamma_dot,wall_stress,mu_sp,N1,N2,taylor_D,a_max,theta,T1,T_iso\n"
                         : "t,gamma_dot,wall_stress\n");
    if (cells) cells->start(solver);  // velocity at t_0 for the first observables; viscosity field
  }
  std::ostream& ts = ts_file->stream();  // a failed write throws io::WriteError
  ts.precision(12);
  WallExchange& previous = st.previous;
  const long long n0 = st.n;
  const double wall_before = st.wall_seconds;  // earlier invocations of a resumed run
  const bool tty = isatty(2);
  const auto t0 = std::chrono::steady_clock::now();
  auto last_print = t0;
  // Rows are at integer times t_n (n >= 1): the cells' state is that of t_n, before step n; the
  // wall stress is the mean of the exchanges of steps n-1 and n (at t_n -+ 1/2): second order.
  PhaseClock clock(st.phase_seconds);
  long long saved_at = -1;  // the step of the last checkpoint this invocation wrote
  auto save_checkpoint = [&](long long next) {
    st.n = next;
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
    if (cells) {  // immersed boundary: membrane forces of t_n onto the lattice (Guo forcing)
      cells->spread_forces(solver);
      clock.lap(PhaseClock::kForces);
      if (sample) obs = cells->observe(solver, shear.walls(static_cast<double>(n)));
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
      ts << t << "," << gd << "," << tw;
      if (cells)
        ts << "," << obs.mu_sp << "," << obs.N1 << "," << obs.N2 << "," << obs.taylor_D << "," << obs.a_max << ","
           << obs.theta << "," << obs.T1 << "," << obs.T_iso;
      ts << "\n";
      t_s.push_back(t);
      gd_s.push_back(gd);
      tw_s.push_back(tw);
      mu_s.push_back(obs.mu_sp);
      r.last = obs;
      if (layer && t >= t_layer) layer->add_sample(cells->node_positions());  // nodes of t_n
    }
    if (static_cast<double>(n + 1 - n_pre) >= next_sample) previous = wall_momentum();  // next row
    clock.lap(PhaseClock::kOutput);
    if (cells) {  // nodes move with the fluid of t_{n+1}; viscosity field follows them
      try {
        cells->advect(solver, shear.walls(n + 1.0));
      } catch (const std::domain_error& e) {  // a marker not finite or beyond a wall
        ts_file->flush();
        throw std::runtime_error(instability_message(e.what(), strain_at(n + 1), n + 1));
      }
      clock.lap(PhaseClock::kNodeUpdate);
      cells->update_viscosity(solver);
      clock.lap(PhaseClock::kViscosity);
    }
    const double t_int = strain_at(n + 1);  // fields are at integer time n + 1
    if (sample && profile && window_periods > 0 && t_int >= t_window) {
      solver.macroscopic(rho_f, u_f);
      t_prof.push_back(t_int);
      for (int y = 0; y < g.ny; ++y) {
        double m = 0;
        for (int z = 0; z < g.nz; ++z)
          for (int x = 0; x < g.nx; ++x) m += u_f[2 * g.nodes() + g.index(x, y, z)];
        u_prof[y].push_back(m / (static_cast<double>(g.nx) * g.nz) / u.U_wall);
      }
    }
    if (s.vtk && next_vtk > 0 && n + 1 >= next_vtk) {
      next_vtk += s.vtk_interval * u.steps_per_strain;
      write_fields(opt.out_dir, vtk_index++, strain_at(n + 1), solver, u, cells, shear.walls(n + 1.0), triangles,
                   snapshots);
    }
    const auto now = std::chrono::steady_clock::now();
    if (opt.progress && std::chrono::duration<double>(now - last_print).count() >= s.progress_seconds) {
      last_print = now;
      ts_file->flush();  // rows on disk as the run goes (tail -f timeseries.csv)
      const double el = std::chrono::duration<double>(now - t0).count();
      const double sps = (n + 1 - n0) / el;
      std::fprintf(stderr, "%sstrain %9.3f / %.3f (%5.1f%%)  %9.1f steps/s  %8.2f MLUPS  ETA %s%s",
                   tty ? "\r" : "", strain_at(n + 1), s.t_end, 100.0 * (n + 1) / u.total_steps, sps,
                   sps * lups_per_step * 1e-6, hms((u.total_steps - n - 1) / sps).c_str(), tty ? "  " : "\n");
    }
    if (st.next_checkpoint > 0 && n + 1 >= st.next_checkpoint && n + 1 < u.total_steps) {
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
  if (opt.progress && tty) std::fprintf(stderr, "\n");
  // The final state, unless the loop's last snapshot was of it (t_end a multiple of vtk_interval).
  if (s.vtk && (snapshots.empty() || snapshots.back().first != strain_at(u.total_steps)))
    write_fields(opt.out_dir, vtk_index++, strain_at(u.total_steps), solver, u, cells,
                 shear.walls(static_cast<double>(u.total_steps)), triangles, snapshots);

  // Wall stress vs the Stokes layer over the analysis window (cell-free); velocity profile likewise.
  std::vector<double> y_prof;                 // rows [a0]
  std::vector<std::complex<double>> U_prof;   // u_z/U_wall, complex amplitude against gamma_dot
  if (s.oscillatory() && window_periods >= 1) {
    std::vector<double> tt, xx, gg;
    for (std::size_t k = 0; k < t_s.size(); ++k)
      if (t_s[k] >= t_window) tt.push_back(t_s[k]), xx.push_back(tw_s[k]), gg.push_back(gd_s[k]);
    const auto hg = analysis::fit_harmonic(tt, gg, s.f_in);
    const analytic::StokesLayer stokes{s.Re, s.f_in, s.H};
    if (!cells) {
      const auto hw = analysis::fit_harmonic(tt, xx, s.f_in);
      const auto th = stokes.wall_stress();
      r.has_fit = true;
      r.fit_periods = window_periods;
      r.amplitude = hw.amplitude / hg.amplitude;
      r.delta = std::remainder(hw.phase - hg.phase, 2 * M_PI);
      r.amplitude_theory = std::abs(th);
      r.delta_theory = std::arg(th);
    }
    if (t_prof.size() >= 4) {
      std::ostringstream pf;
      pf.precision(10);
      pf << "y,amplitude,phase,amplitude_theory,phase_theory\n";  // y in a0; u_z/U_wall; phase vs gamma_dot
      for (int y = 0; y < g.ny; ++y) {
        const auto h = analysis::fit_harmonic(t_prof, u_prof[y], s.f_in);
        const double yy = g.y_of(y) / u.a0;
        const auto ex = stokes.velocity(yy);
        const double ph = std::remainder(h.phase - hg.phase, 2 * M_PI);
        pf << yy << "," << h.amplitude << "," << ph << "," << std::abs(ex) << "," << std::arg(ex) << "\n";
        y_prof.push_back(yy);
        U_prof.push_back(std::polar(h.amplitude, ph));
      }
      io::write_file_atomic(opt.out_dir + "/profile.csv", pf.str());
    }
  }

  if (layer && layer->samples() > 0) {
    std::ostringstream pf;
    pf.precision(10);
    pf << "y,phi_y,phi_y_std\n";  // y in a0 from the mid-plane; time mean and std over the window
    const auto y = layer->y_a0(), m = layer->phi_mean(), sd = layer->phi_std();
    for (int j = 0; j < g.ny; ++j) pf << y[j] << "," << m[j] << "," << sd[j] << "\n";
    io::write_file_atomic(opt.out_dir + "/phi_y.csv", pf.str());
    r.has_wall_layer = true;
    r.layer_samples = layer->samples();
    r.cdpl = layer->cdpl();
    r.cdpl_std = layer->cdpl_std();
    r.dy_max = layer->dy_max();
    r.phi_gap = layer->volume_fraction();
  }

  // Cells in oscillatory shear: mu_sp(t) against gamma_dot(t) by the DFT analysis (paper app. D).
  // Only the oscillation's rows (t >= 0): the pre-shear's are left out (paper II.C).
  std::vector<double> t_o, gd_o, mu_o;
  for (std::size_t k = 0; k < t_s.size(); ++k)
    if (t_s[k] >= 0) t_o.push_back(t_s[k]), gd_o.push_back(gd_s[k]), mu_o.push_back(mu_s[k]);
  if (cells && s.oscillatory() && t_o.size() >= 8) {
    try {
      analysis::AnalysisOptions ao;
      ao.f_in = s.f_in;
      const auto res = analysis::analyze_oscillatory({t_o, gd_o, "gamma_dot"}, {t_o, mu_o, "mu_sp"}, {}, ao);
      r.has_rheology = true;
      r.mu_amplitude = res.amplitude;
      r.delta_mu = res.delta;
      r.eta_prime = res.eta_prime;
      r.eta_double_prime = res.eta_double_prime;
      r.rheology_periods = static_cast<int>(res.periods_used);
      r.rheology_warnings = res.warnings;
    } catch (const std::exception& e) {
      r.rheology_warnings.push_back(std::string("rheology analysis not possible: ") + e.what());
    }
  }

  // The shear rate the cells see, and the cell-free Stokes layer's lag at the suspension's
  // viscosity mu0 (1 + eta'/mu0) (core/analysis/seen_shear_rate.hpp).
  if (r.has_rheology && r.has_wall_layer && !U_prof.empty()) {
    try {
      const auto phi = layer->phi_mean();
      const auto seen = analysis::seen_shear_rate(y_prof, U_prof, phi, s.H);
      r.has_seen = true;
      r.seen_amplitude = seen.amplitude;
      r.seen_phase = seen.phase;
      r.mu_eff = 1.0 + r.eta_prime;
      r.stokes_lag = analysis::stokes_seen_shear_rate({s.Re / r.mu_eff, s.f_in, s.H}, y_prof, phi).phase;
    } catch (const std::exception& e) {
      r.rheology_warnings.push_back(std::string("shear rate the cells see not computed: ") + e.what());
    }
  }

  // How settled the run is: each column's fluctuation over t >= t_end/2, steady or periodic at
  // f_in (core/analysis/signal_quality.hpp); a warning names an observable that swings.
  if (r.samples >= 8) {
    const auto table = analysis::CsvTable::read(ts_path);
    std::vector<std::vector<double>> columns;
    for (const auto& name : table.header()) columns.push_back(table.column(name));
    r.quality = analysis::assess_quality(table.header(), columns, s.oscillatory(), s.f_in, 0.5 * s.t_end);
    r.has_quality = true;
    for (const auto& w : r.quality.warnings) std::cerr << "warning: " << w << "\n";
  }

  // Last, whole or not at all: summary.json exists only for a run that finished (docs/reliability.md).
  io::write_file_atomic(opt.out_dir + "/summary.json",
                        summary_json(s, u, r, plan, solver.backend(), opt.threads, cells, layer.get()));
  return r;
}

}  // namespace rbc::run
