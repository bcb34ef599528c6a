// `rbcrheo analyze RUN_DIR... [--json]` and `rbcrheo analyze FILE.csv --time t --input gamma_dot
// --output mu_sp`: amplitude, phase lag delta, eta', eta'', G', G'', harmonics and column means of
// oscillatory runs (docs/method/04-rheology-analysis.md; paper sec. II.C, appendices D and E).
// Several run dirs with different f_in form a frequency sweep: power law eta'' ~ f_in^n at low
// f_in and the six panels of the paper's frequency figure.

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include <sys/wait.h>

#include "apps/commands.hpp"
#include "core/analysis/analysis_report.hpp"
#include "core/analysis/csv_table.hpp"
#include "core/analysis/json_writer.hpp"
#include "core/analysis/power_law_fit.hpp"
#include "core/analysis/rheology_analysis.hpp"
#include "core/analysis/seen_shear_rate.hpp"
#include "core/input_error.hpp"
#include "core/scene/scene.hpp"
#include "core/io/crc32c.hpp"
#include "core/run/provenance.hpp"

namespace rbc::app {
namespace {
namespace fs = std::filesystem;
namespace an = rbc::analysis;

struct Opts {
  std::vector<std::string> inputs;
  bool json = false, no_plots = false;
  std::string time = "t", input = "gamma_dot", output, out_dir, python = "/usr/bin/python3", plot_script;
  double f_in = 0.0, tolerance = 0.05, start = an::kNaN, fit_fmax = 0.5, fit_fmin = 0.0;
  std::size_t periods = 0, sub_windows = 4;
};

struct Job {
  an::RunInfo info;
  an::Signal in, out;
  std::vector<an::Signal> aux;
  double f_in = 0.0;
  std::string dir, prefix;  // where analysis.csv / <prefix>lissajous.csv / plots go
  std::string run_path;     // the run directory, when the input is one
  double Re = an::kNaN, H = an::kNaN;  // its scene's [fluid] Re and [domain] H [a0]
  an::RheologyResult result;
};

std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

void warn(const std::string& where, const std::string& msg) {
  std::cerr << "rbcrheo analyze: warning: " << (where.empty() ? "" : where + ": ") << msg << "\n";
}

Job load(const std::string& path, const Opts& o) {
  Job j;
  std::string csv;
  double scene_f_in = 0.0;
  bool run_dir = false;
  if (fs::is_directory(path)) {
    run_dir = true;
    csv = (fs::path(path) / "timeseries.csv").string();
    if (!fs::exists(csv)) throw InputError("run directory '" + path + "': no timeseries.csv");
    const fs::path scene = fs::path(path) / "scene.toml";
    if (fs::exists(scene)) {  // through the scene loader: its checks and the schema's defaults
      const scene::Scene sc = scene::load_scene(scene.string());
      j.info.mode = sc.mode;
      scene_f_in = sc.f_in;
      j.info.scene_name = sc.name;
      j.info.phi = sc.phi;
      j.info.Ca0 = sc.Ca0;
      j.info.lambda = sc.lambda;
      j.Re = sc.Re;
      j.H = sc.H;
    }
    j.dir = path;
    j.run_path = path;
    j.prefix = "analysis_";
  } else if (fs::is_regular_file(path)) {
    csv = path;
    const fs::path p(path);
    j.dir = p.has_parent_path() ? p.parent_path().string() : ".";
    j.prefix = p.stem().string() + "_";
  } else {
    throw InputError("analyze: no such run directory or CSV file: '" + path + "'");
  }
  if (!o.out_dir.empty()) {  // one folder for all inputs: name the files after the input
    j.dir = o.out_dir;
    if (run_dir) {
      fs::path p = fs::path(path);
      if (p.filename().empty()) p = p.parent_path();
      j.prefix = p.filename().string() + "_";
    }
  }
  const an::CsvTable table = an::CsvTable::read(csv);
  std::string out_col = o.output;
  if (out_col.empty()) {
    if (table.has("mu_sp")) out_col = "mu_sp";
    else if (table.has("wall_stress")) out_col = "wall_stress";
    else throw InputError(csv + ": no 'mu_sp' or 'wall_stress' column; name the output with --output");
  }
  j.info.source = csv;
  j.info.time_column = o.time;
  // Rows with t < 0 are a steady pre-shear (shear.pre_shear; paper II.C resets t = 0 where the
  // oscillation starts): only the rows from t = 0 on are analysed.
  const auto& t_all = table.column(o.time);
  std::size_t first = 0;
  while (first < t_all.size() && t_all[first] < 0) ++first;
  if (first > 0)
    std::cerr << "rbcrheo analyze: " << csv << ": " << first << " rows of pre-shear (t < 0) left out\n";
  auto from_first = [&](const std::vector<double>& v) { return std::vector<double>(v.begin() + first, v.end()); };
  const std::vector<double> t = from_first(t_all);
  j.in = {t, from_first(table.column(o.input)), o.input};
  j.out = {t, from_first(table.column(out_col)), out_col};
  for (const auto& h : table.header())
    if (h != o.time && h != o.input && h != out_col) j.aux.push_back({t, from_first(table.column(h)), h});
  if (o.f_in > 0) {
    j.f_in = o.f_in;
    j.info.mode = "oscillatory";
  } else if (run_dir && j.info.mode == "oscillatory") {
    j.f_in = scene_f_in;
  }
  j.info.lissajous_file = (fs::path(j.dir) / (j.prefix + "lissajous.csv")).string();
  return j;
}

// A run with cells in oscillatory shear: the shear rate the cells see from its profile.csv and
// phi_y.csv, and the cell-free Stokes layer's lag at mu0 (1 + eta'/mu0) (seen_shear_rate.hpp) --
// the same numbers summary.json gives.
void add_seen_shear_rate(Job& j) {
  if (j.run_path.empty() || j.result.output_name != "mu_sp" || !(j.Re > 0) || !(j.H > 0)) return;
  const fs::path prof = fs::path(j.run_path) / "profile.csv", phi = fs::path(j.run_path) / "phi_y.csv";
  if (!fs::exists(prof) || !fs::exists(phi)) return;
  const an::CsvTable P = an::CsvTable::read(prof.string()), F = an::CsvTable::read(phi.string());
  const auto &y = P.column("y"), &A = P.column("amplitude"), &ph = P.column("phase");
  std::vector<std::complex<double>> U;
  for (std::size_t k = 0; k < y.size(); ++k) U.push_back(std::polar(A[k], ph[k]));
  an::RheologyResult& r = j.result;
  const an::SeenShearRate seen = an::seen_shear_rate(y, U, F.column("phi_y"), j.H);
  r.has_seen = true;
  r.seen_amplitude = seen.amplitude;
  r.seen_phase = seen.phase;
  r.delta_seen = std::remainder(r.delta - seen.phase, 2 * M_PI);
  r.mu_eff = 1.0 + r.eta_prime;
  r.stokes_lag = an::stokes_seen_shear_rate({j.Re / r.mu_eff, r.f_in, j.H}, y, F.column("phi_y")).phase;
}

// The provenance of an analysis (core/run/provenance.hpp): the build, the command line, the
// host, and each input file with its CRC-32C (the time series, and the scene, profile and phi_y
// files of a run directory where they exist).
run::Provenance analysis_provenance(const Job& j) {
  run::Provenance p = run::current_provenance("", 0);
  std::vector<std::string> files{j.info.source};
  if (!j.run_path.empty())
    for (const char* f : {"scene.toml", "profile.csv", "phi_y.csv"})
      if (fs::exists(fs::path(j.run_path) / f)) files.push_back((fs::path(j.run_path) / f).string());
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream b;
    b << in.rdbuf();
    char hex[16];
    std::snprintf(hex, sizeof hex, "%08x", io::crc32c(b.str()));
    p.inputs.emplace_back(f, hex);
  }
  return p;
}

std::string find_plot_script(const Opts& o) {
  if (!o.plot_script.empty()) return o.plot_script;
  if (const char* e = std::getenv("RBC_PLOT_SCRIPT")) return e;
  std::vector<fs::path> cands;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    cands.push_back(exe.parent_path() / "../../scripts/plot_analysis.py");  // build/apps/rbcrheo
    cands.push_back(exe.parent_path() / "../scripts/plot_analysis.py");
    cands.push_back(exe.parent_path() / "../share/rbcrheo/plot_analysis.py");
  }
  cands.push_back(fs::path(__FILE__).parent_path().parent_path() / "scripts/plot_analysis.py");  // source tree
  cands.push_back("scripts/plot_analysis.py");
  for (const auto& c : cands)
    if (fs::exists(c)) return fs::weakly_canonical(c).string();
  return {};
}

// Runs the plotting script; a missing python/matplotlib is a warning, never an error.
void plot(const Opts& o, const std::string& args) {
  const std::string script = find_plot_script(o);
  if (script.empty()) {
    warn("", "scripts/plot_analysis.py not found (set RBC_PLOT_SCRIPT or --plot-script): no plots");
    return;
  }
  const std::string cmd = shell_quote(o.python) + " " + shell_quote(script) + " " + args;
  const int st = std::system(cmd.c_str());
  const int rc = (st != -1 && WIFEXITED(st)) ? WEXITSTATUS(st) : -1;
  if (rc != 0)
    warn("", "plotting failed (exit " + std::to_string(rc) + (rc == 3 ? ": matplotlib missing" : "") + "; is " + o.python +
                 " with matplotlib installed?); continuing without plots");
}

void write_outputs(std::vector<Job>& jobs, const Opts& o) {
  std::map<std::string, std::vector<an::FlatRow>> by_dir;
  std::vector<std::string> dir_order;
  for (auto& j : jobs) {
    an::print_table(std::cout, j.info, j.result);
    std::cout << "\n";
    fs::create_directories(j.dir);
    if (!by_dir.count(j.dir)) dir_order.push_back(j.dir);
    by_dir[j.dir].push_back(an::flat_row(j.info, j.result));
    if (j.info.mode != "oscillatory") continue;
    {
      std::ofstream l(j.info.lissajous_file);
      an::write_lissajous_csv(l, j.result);
    }
    if (!o.no_plots) {
      const fs::path pre = fs::path(j.dir) / j.prefix;
      plot(o, "single --csv " + shell_quote(j.info.source) + " --time " + shell_quote(j.info.time_column) +
                  " --input " + shell_quote(j.result.input_name) + " --output " + shell_quote(j.result.output_name) +
                  " --window " + an::format_number(j.result.window_start) + " " +
                  an::format_number(j.result.window_end) + " --transient " +
                  an::format_number(j.result.transient_end) + " --lissajous " +
                  shell_quote(j.info.lissajous_file) + " --out " + shell_quote(pre.string()));
    }
  }
  for (const auto& d : dir_order) {
    const std::string p = (fs::path(d) / "analysis.csv").string();
    std::ofstream f(p);
    an::write_csv(f, by_dir[d]);
    std::cout << "wrote " << p << "\n";
  }
}

// Frequency sweep: several oscillatory results with different f_in.
void sweep(std::vector<Job>& jobs, const Opts& o, bool print) {
  std::vector<Job*> osc;
  for (auto& j : jobs)
    if (j.info.mode == "oscillatory") osc.push_back(&j);
  std::sort(osc.begin(), osc.end(), [](Job* a, Job* b) { return a->result.f_in < b->result.f_in; });
  std::vector<double> f, epp;
  for (auto* j : osc) {
    if (!f.empty() && std::abs(j->result.f_in - f.back()) <= 1e-12 * f.back()) continue;
    f.push_back(j->result.f_in);
    epp.push_back(j->result.eta_double_prime);
  }
  if (f.size() < 2) return;
  const an::PowerLawFit fit = an::fit_power_law(f, epp, o.fit_fmax, o.fit_fmin);
  std::ostringstream fit_text;
  if (fit.ok())
    fit_text << "power law eta''/mu0 = " << fit.prefactor << " f_in^n, n = " << fit.exponent << " +- "
             << fit.exponent_stderr << " (" << fit.points << " points with " << o.fit_fmin << " <= f_in <= "
             << o.fit_fmax << ", r^2 = " << fit.r_squared << "; paper: n = 0.47 at phi = 0.41, 0.53 at phi = 0.11)";
  else
    fit_text << "power law: fewer than 2 points with " << o.fit_fmin << " <= f_in <= " << o.fit_fmax;
  if (!print) {  // --json: stdout stays pure JSON
    std::cerr << "rbcrheo analyze: " << fit_text.str() << "\n";
    return;
  }
  std::printf("frequency sweep (%zu runs)\n  %10s %12s %12s %12s %12s %12s\n", osc.size(), "f_in", "|mu_sp|amp",
              "delta/pi", "eta'", "eta''", "G'");
  std::vector<an::FlatRow> rows;
  for (auto* j : osc) {
    const auto& r = j->result;
    std::printf("  %10.5g %12.6g %12.6g %12.6g %12.6g %12.6g\n", r.f_in, r.amplitude, r.delta_over_pi, r.eta_prime,
                r.eta_double_prime, r.G_prime);
    rows.push_back(an::flat_row(j->info, r));
  }
  std::cout << "  " << fit_text.str() << "\n";
  const fs::path dir = o.out_dir.empty() ? fs::path(".") : fs::path(o.out_dir);
  fs::create_directories(dir);
  const std::string p = (dir / "sweep.csv").string();
  {
    std::ofstream s(p);
    an::write_csv(s, rows);
  }
  std::cout << "wrote " << p << "\n";
  if (!o.no_plots) {
    std::string args = "sweep --csv " + shell_quote(p) + " --out " + shell_quote((dir / "analysis_sweep.png").string());
    if (fit.ok())
      args += " --fit " + an::format_number(fit.prefactor) + " " + an::format_number(fit.exponent) + " " +
              an::format_number(std::min(o.fit_fmax, f.back())) + " " +
              an::format_number(std::max(o.fit_fmin, f.front()));
    plot(o, args);
  }
}

}  // namespace

Command add_analyze_command(CLI::App& root) {
  auto* app = root.add_subcommand(
      "analyze", "amplitude, phase lag delta, eta', eta'', G', G'' of oscillatory runs (FFTW DFT, paper app. D)");
  auto o = std::make_shared<Opts>();
  app->add_option("inputs", o->inputs, "run directories (timeseries.csv, scene.toml) or CSV files with a header")
      ->required();
  app->add_flag("--json", o->json, "print one JSON object per input (an array for several); writes no files");
  app->add_option("--time", o->time, "time column (strain units gamma_dot0 t)")->capture_default_str();
  app->add_option("--input", o->input, "input (shear-rate) column")->capture_default_str();
  app->add_option("--output", o->output, "output (stress) column; default mu_sp if present, else wall_stress");
  auto* f_in_opt =
      app->add_option("--f-in", o->f_in, "input frequency f_in = f/gamma_dot0 (default: scene.toml, else estimated)");
  app->add_option("--tolerance", o->tolerance, "transient ends when each period's amplitude is within this "
                                               "relative tolerance of the steady value")
      ->capture_default_str();
  // Unsigned options get a range check: it refuses 0 and "-1" (which would otherwise wrap around).
  app->add_option("--periods", o->periods, "use the last N whole periods (default: all after the transient)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  app->add_option("--start", o->start, "window start time (skips transient detection)");
  app->add_option("--sub-windows", o->sub_windows, "sub-windows for the uncertainties")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{2}, std::size_t{1000}));
  app->add_option("--fit-fmax", o->fit_fmax, "sweep: largest f_in in the power-law fit of eta''")->capture_default_str();
  app->add_option("--fit-fmin", o->fit_fmin, "sweep: smallest f_in in the power-law fit")->capture_default_str();
  app->add_option("--out-dir", o->out_dir, "write analysis.csv, Lissajous data, sweep.csv and plots here "
                                           "(default: the run dir / the CSV's dir; sweep: current dir)");
  app->add_flag("--no-plots", o->no_plots, "do not run scripts/plot_analysis.py");
  app->add_option("--python", o->python, "python with matplotlib for the plots")->capture_default_str();
  app->add_option("--plot-script", o->plot_script, "path of plot_analysis.py (default: found next to the build)");
  return {app, [o, f_in_opt]() {
            // An explicit --f-in is checked: 0 would otherwise read as "not given" (the default).
            if (f_in_opt->count() && !(o->f_in > 0 && std::isfinite(o->f_in)))
              throw InputError("--f-in " + an::format_number(o->f_in) + ": allowed > 0 (f / gamma_dot0)");
            if (!(o->tolerance > 0)) throw InputError("--tolerance must be > 0, got " + std::to_string(o->tolerance));
            std::vector<Job> jobs;
            for (const auto& p : o->inputs) jobs.push_back(load(p, *o));
            for (auto& j : jobs) {
              if (j.info.mode == "steady") {
                j.result = an::analyze_steady(j.out, j.aux, o->sub_windows);
                j.result.input_name = j.in.name;
              } else {
                an::AnalysisOptions opt;
                opt.f_in = j.f_in;
                opt.tolerance = o->tolerance;
                opt.start = o->start;
                opt.periods = o->periods;
                opt.sub_windows = o->sub_windows;
                j.result = an::analyze_oscillatory(j.in, j.out, j.aux, opt);
                add_seen_shear_rate(j);
              }
              for (const auto& w : j.result.warnings) warn(j.info.source, w);
            }
            if (o->json) {
              an::JsonWriter w(std::cout);
              if (jobs.size() > 1) w.begin_array();
              for (auto& j : jobs) an::write_json(w, j.info, j.result, [&](an::JsonWriter& jw) {
                  run::write_provenance(jw, analysis_provenance(j));  // what was analysed, by what
                });
              if (jobs.size() > 1) w.end_array();
              std::cout << "\n";
              sweep(jobs, *o, false);
              return 0;
            }
            write_outputs(jobs, *o);
            sweep(jobs, *o, true);
            return 0;
          }};
}

}  // namespace rbc::app
