// `rbcrheo run SCENE [--set section.key=value ...] [--out DIR [--overwrite]] [--backend cpu|reference|gpu] [--threads N]`
// Validates everything before the run directory is created (bad input: exit 2, nothing written);
// a non-empty DIR only with --overwrite (core/run/run_directory.hpp).
// `rbcrheo resume DIR [--backend ...] [--threads N]`: the same run, continued from its checkpoint.
// SIGTERM / SIGINT: checkpoint, exit 3 (core/run/stop_signal.hpp; docs/reliability.md).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <stdexcept>

#include "apps/backend_factory.hpp"
#include "apps/commands.hpp"
#include "core/input_error.hpp"
#include "core/memory/memory_check.hpp"
#include "core/run/run_directory.hpp"
#include "core/run/run_driver.hpp"
#include "core/run/stop_signal.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "reference/cell_system.hpp"

namespace rbc::app {

namespace {

struct RunArgs {
  std::string out, backend = "cpu";
  int threads = 0;
  bool quiet = false, overwrite = false;
};

void add_common_options(CLI::App* app, RunArgs& a) {
  app->add_option("--backend", a.backend,
                  "cpu (the fast CPU solver, the default), reference (the readable OpenMP loops; the same bits) or gpu (CUDA)");
  app->add_option("--threads", a.threads, "OpenMP threads (default: all cores)");
  app->add_flag("--quiet", a.quiet, "no progress line");
}

// Empties a run directory after an allocation failed (it was new or empty when claimed, so all in
// it is this run's; one this run created goes too); returns what became of it, for the message.
std::string discard_run_directory(const std::string& dir, bool existed) {
  std::error_code ec;
  if (!existed) {
    std::filesystem::remove_all(dir, ec);
    return ec ? "the run directory " + dir + " could not be removed (" + ec.message() + ")"
              : "nothing was kept: the run directory " + dir + " was removed";
  }
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) std::filesystem::remove_all(e.path(), ec);
  return ec ? "the run directory " + dir + " could not be emptied (" + ec.message() + ")"
            : "nothing was kept: the run directory " + dir + " was emptied";
}

// Runs the scene (resume: from out/checkpoint.bin) and prints what it measured.
int execute(const scene::Scene& s, const RunArgs& a, bool resume) {
  if (a.threads < 0) throw InputError("--threads " + std::to_string(a.threads) + ": allowed 1 or more (0 = all cores)");
  const auto u = derive_units(s);
  const std::string loops = host_loops(a.backend);  // an unknown backend: exit 2 here
  check_backend_keys(s, a.backend);
  if (a.threads > 0) omp_set_num_threads(a.threads);
  const int threads = omp_get_max_threads();
  // Memory before anything is allocated or written (docs/memory.md): refused (exit 2) or warned.
  for (const auto& w : memory::check_memory(s, u, loops, threads, memory::host_memory_limits(),
                                            device_memory_limits(a.backend)))
    std::cerr << "warning: " << w << "\n";
  run::RunOptions opt{a.out.empty() ? "runs/" + s.name : a.out, threads, !a.quiet};
  opt.resume = resume;
  const bool existed = std::filesystem::exists(opt.out_dir);
  bool claimed = false;
  std::unique_ptr<FluidSolver> solver;
  std::unique_ptr<run::CellStages> cells;
  run::RunResult r;
  try {
    solver = make_fluid_solver(a.backend, u.grid, u.tau0, s.precision);
    if (s.has_cells()) cells = make_cell_stages(a.backend, s, u);
    run::initialise_at_rest(*solver);
    if (!resume) run::claim_run_directory(opt.out_dir, a.overwrite);
    claimed = !resume;
    run::install_stop_handlers();
    std::cerr << describe_units(s, u) << memory::describe_memory(s, u, loops);
    std::cerr << "backend: " << solver->backend() << ", threads: " << threads << ", out: " << opt.out_dir << "\n";
    r = run::run_scene(s, u, *solver, opt, cells.get());
  } catch (const std::bad_alloc& e) {  // the estimate fitted, the system disagreed (exit 1)
    cells.reset();
    solver.reset();
    const std::string dir = claimed ? discard_run_directory(opt.out_dir, existed)
                            : resume ? "the run directory " + opt.out_dir + " keeps its checkpoints: `rbcrheo resume` "
                                           "goes on from the last one"
                                     : "nothing was written";
    throw std::runtime_error(memory::allocation_failure_message(s, u, loops, e.what(), dir));
  }
  if (r.resumed_from_step >= 0)
    std::printf("resumed at step %lld (t = %g) from the checkpoint in %s\n", r.resumed_from_step,
                r.resumed_from_step * u.gamma_dot0, opt.out_dir.c_str());
  if (r.stopped) {  // only a signal stops a command's run early
    std::fprintf(stderr, "rbcrheo: stopped by %s after step %lld of %lld: checkpoint written; `rbcrheo resume %s` "
                 "goes on (exit %d)\n", run::signal_name(run::stop_signal()), r.steps, u.total_steps,
                 opt.out_dir.c_str(), run::kExitStopped);
    return run::kExitStopped;
  }
  std::printf("run: %lld steps in %.2f s, %.2f MLUPS (%s, %d threads)\n", r.steps, r.wall_seconds, r.mlups,
              solver->backend().c_str(), threads);
  std::printf("time per step [ms]:");
  for (const auto& [name, sec] : r.phase_seconds)
    std::printf(" %s %.3f", name.c_str(), 1e3 * sec / std::max<long long>(r.steps, 1));
  std::printf("  (host clock, summary.json phase_seconds)\n");
  if (r.has_fit) {
    std::printf("wall stress over the last %d periods (cell-free SAOS; Stokes layer, paper app. B):\n",
                r.fit_periods);
    std::printf("  %-34s %12s %12s %10s\n", "", "measured", "theory", "rel.err");
    std::printf("  %-34s %12.6f %12.6f %10.2e\n", "|tau_w| / (mu0 gamma_dot0)", r.amplitude,
                r.amplitude_theory, std::fabs(r.amplitude / r.amplitude_theory - 1));
    std::printf("  %-34s %12.6f %12.6f %10.2e\n", "delta / pi (stress vs gamma_dot)", r.delta / M_PI,
                r.delta_theory / M_PI, std::fabs(r.delta / r.delta_theory - 1));
  }
  if (cells && r.samples > 0) {
    std::printf("cell at the end: mu_sp %.5f  N1 %.5f  N2 %.5f  D %.5f  a_max/a0 %.5f  theta/pi %.5f  "
                "T1 %.5f  T_iso %.5f\n",
                r.last.mu_sp, r.last.N1, r.last.N2, r.last.taylor_D, r.last.a_max, r.last.theta / M_PI,
                r.last.T1, r.last.T_iso);
  }
  if (r.has_wall_layer)
    std::printf("wall layer over t >= %g (%d rows, phi_y.csv): CDPL %.4f +- %.4f a0, dy_max %.4f a0, "
                "phi over the gap %.5f\n",
                0.5 * s.t_end, r.layer_samples, r.cdpl, r.cdpl_std, r.dy_max, r.phi_gap);
  if (r.has_rheology) {
    std::printf("complex viscosity from mu_sp(t) over %d periods (paper eqs. eta_def2, app. D):\n",
                r.rheology_periods);
    std::printf("  |mu_sp|amp %.6f   delta/pi %.6f   eta'/mu0 %.6f   eta''/mu0 %.6f\n", r.mu_amplitude,
                r.delta_mu / M_PI, r.eta_prime, r.eta_double_prime);
  }
  for (const auto& w : r.rheology_warnings) std::printf("  warning: %s\n", w.c_str());
  std::printf("wrote %s/{scene.toml,timeseries.csv,summary.json%s%s}\n", opt.out_dir.c_str(),
              r.has_wall_layer ? ",phi_y.csv" : "", s.vtk ? ",fields.pvd" : "");
  return 0;
}

}  // namespace

Command add_run_command(CLI::App& root) {
  auto* app = root.add_subcommand("run", "run a scene and write its run directory");
  struct Opts {
    std::string scene;
    std::vector<std::string> sets;
    RunArgs args;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("scene", o->scene, "scene TOML file, or 'default' for the built-in scene")->required();
  app->add_option("--set", o->sets, "override a scene key: section.key=value (repeatable)");
  app->add_option("--out", o->args.out, "run directory (default: runs/<scene name>); new or empty");
  app->add_flag("--overwrite", o->args.overwrite, "empty --out first if it holds an earlier run");
  add_common_options(app, o->args);
  return {app, [o]() { return execute(scene::load_scene(o->scene, o->sets), o->args, false); }};
}

// `rbcrheo resume DIR`: go on from DIR/checkpoint.bin (scene key output.checkpoint_interval, or a
// signal's stop; checkpoint.prev.bin if that one is damaged) to the scene's t_end, bit for bit as
// if never stopped (core/run/checkpoint.hpp). A finished run (summary.json) is left as it is.
Command add_resume_command(CLI::App& root) {
  auto* app = root.add_subcommand("resume", "continue a run directory from its last checkpoint");
  auto o = std::make_shared<RunArgs>();
  app->add_option("dir", o->out, "run directory with scene.toml and checkpoint.bin")->required();
  add_common_options(app, *o);
  return {app, [o]() {
            const std::string scene = o->out + "/scene.toml";
            if (!std::filesystem::exists(scene))
              throw InputError("resume: " + scene + " missing (not a run directory?)");
            if (run::run_finished(o->out)) {
              std::printf("resume: %s has finished (summary.json is there): nothing to do\n", o->out.c_str());
              return 0;
            }
            return execute(scene::load_scene(scene), *o, true);
          }};
}

}  // namespace rbc::app
