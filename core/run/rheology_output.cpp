// mu_sp(t) against gamma_dot(t) by the DFT analysis (paper app. D), and the shear rate the
// cells see with the cell-free Stokes layer's lag at the suspension's viscosity
// mu0 (1 + eta'/mu0) (core/analysis/seen_shear_rate.hpp).
#include <exception>

#include "core/analysis/rheology_analysis.hpp"
#include "core/analysis/seen_shear_rate.hpp"
#include "core/run/post_processing.hpp"

namespace rbc::run {

void analyse_rheology(const scene::Scene& s, const LoopState& st, const cells::WallLayer* layer,
                      const VelocityProfile& profile, RunResult& r) {
  std::vector<double> t_o, gd_o, mu_o;
  for (std::size_t k = 0; k < st.t_s.size(); ++k)
    if (st.t_s[k] >= 0) t_o.push_back(st.t_s[k]), gd_o.push_back(st.gd_s[k]), mu_o.push_back(st.mu_s[k]);
  if (s.oscillatory() && t_o.size() >= 8) {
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
  if (r.has_rheology && r.has_wall_layer && layer && !profile.U.empty()) {
    try {
      const auto phi = layer->phi_mean();
      const auto seen = analysis::seen_shear_rate(profile.y, profile.U, phi, s.H);
      r.has_seen = true;
      r.seen_amplitude = seen.amplitude;
      r.seen_phase = seen.phase;
      r.mu_eff = 1.0 + r.eta_prime;
      r.stokes_lag = analysis::stokes_seen_shear_rate({s.Re / r.mu_eff, s.f_in, s.H}, profile.y, phi).phase;
    } catch (const std::exception& e) {
      r.rheology_warnings.push_back(std::string("shear rate the cells see not computed: ") + e.what());
    }
  }
}

}  // namespace rbc::run
