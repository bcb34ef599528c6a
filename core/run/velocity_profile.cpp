// The velocity profile and the wall stress of an oscillatory run against the Stokes layer
// (core/analytic/stokes_layer.hpp; docs/method/01-lattice-boltzmann.md).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/analysis/lsq_harmonic.hpp"
#include "core/analytic/stokes_layer.hpp"
#include "core/io/atomic_file.hpp"
#include "core/run/post_processing.hpp"

namespace rbc::run {

AnalysisWindow analysis_window(const scene::Scene& s) {
  AnalysisWindow w;
  w.periods = s.oscillatory() ? static_cast<int>(std::min(10.0, std::floor(s.t_end * s.f_in / 2))) : 0;
  if (w.periods > 0) w.t_from = s.t_end - w.periods / s.f_in;
  return w;
}

void sample_velocity_profile(FluidSolver& solver, double U_wall, std::vector<std::vector<double>>& u_prof,
                             std::vector<double>& rho_f, std::vector<double>& u_f) {
  const Grid& g = solver.grid();
  solver.macroscopic(rho_f, u_f);
  for (int y = 0; y < g.ny; ++y) {
    double m = 0;
    for (int z = 0; z < g.nz; ++z)
      for (int x = 0; x < g.nx; ++x) m += u_f[2 * g.nodes() + g.index(x, y, z)];
    u_prof[y].push_back(m / (static_cast<double>(g.nx) * g.nz) / U_wall);
  }
}

VelocityProfile compare_with_stokes_layer(const scene::Scene& s, const LatticeUnits& u, const Grid& g,
                                          const LoopState& st, const AnalysisWindow& w, bool has_cells,
                                          const std::string& out_dir, RunResult& r) {
  VelocityProfile p;
  if (!s.oscillatory() || w.periods < 1) return p;
  std::vector<double> tt, xx, gg;
  for (std::size_t k = 0; k < st.t_s.size(); ++k)
    if (st.t_s[k] >= w.t_from) tt.push_back(st.t_s[k]), xx.push_back(st.tw_s[k]), gg.push_back(st.gd_s[k]);
  const auto hg = analysis::fit_harmonic(tt, gg, s.f_in);
  const analytic::StokesLayer stokes{s.Re, s.f_in, s.H};
  if (!has_cells) {
    const auto hw = analysis::fit_harmonic(tt, xx, s.f_in);
    const auto th = stokes.wall_stress();
    r.has_fit = true;
    r.fit_periods = w.periods;
    r.amplitude = hw.amplitude / hg.amplitude;
    r.delta = std::remainder(hw.phase - hg.phase, 2 * M_PI);
    r.amplitude_theory = std::abs(th);
    r.delta_theory = std::arg(th);
  }
  if (st.t_prof.size() < 4) return p;
  std::ostringstream pf;
  pf.precision(10);
  pf << "y,amplitude,phase,amplitude_theory,phase_theory\n";  // y in a0; u_z/U_wall; phase vs gamma_dot
  for (int y = 0; y < g.ny; ++y) {
    const auto h = analysis::fit_harmonic(st.t_prof, st.u_prof[y], s.f_in);
    const double yy = g.y_of(y) / u.a0;
    const auto ex = stokes.velocity(yy);
    const double ph = std::remainder(h.phase - hg.phase, 2 * M_PI);
    pf << yy << "," << h.amplitude << "," << ph << "," << std::abs(ex) << "," << std::arg(ex) << "\n";
    p.y.push_back(yy);
    p.U.push_back(std::polar(h.amplitude, ph));
  }
  io::write_file_atomic(out_dir + "/profile.csv", pf.str());
  return p;
}

}  // namespace rbc::run
