#include "core/run/summary_json.hpp"

#include <cmath>

#include "core/io/json_writer.hpp"
#include "core/io/lattice_json.hpp"
#include "core/run/provenance.hpp"

namespace rbc::run {

std::string summary_json(const scene::Scene& s, const LatticeUnits& u, const RunResult& r, const StagePlan& plan,
                         const std::string& backend, int threads, const CellStages* cells,
                         const cells::WallLayer* layer) {
  const double t_layer = 0.5 * s.t_end;
  io::JsonWriter j;
  j.begin_object();
  j.field("scene", s.name).field("backend", backend).field("threads", threads);
  j.field("steps", r.steps).field("wall_seconds", r.wall_seconds).field("mlups", r.mlups);
  if (r.resumed_from_step >= 0) j.field("resumed_from_step", r.resumed_from_step);
  j.key("phase_seconds").begin_object();  // the time loop by phase (core/run/phase_clock.hpp)
  for (const auto& [name, sec] : r.phase_seconds) j.field(name, sec);
  j.end_object();
  j.key("stages").begin_array();
  for (const auto& st : plan.run) j.value(st.name);
  j.end_array();
  j.key("stages_left_out").begin_array();
  for (const auto& st : plan.left_out) j.value(st.name);
  j.end_array();
  io::write_lattice_json(j, u);
  if (r.has_fit) {
    j.key("wall_stress_fit").begin_object();
    j.field("periods", r.fit_periods).field("amplitude", r.amplitude).field("delta", r.delta);
    j.field("amplitude_stokes_theory", r.amplitude_theory).field("delta_stokes_theory", r.delta_theory);
    j.end_object();
  }
  if (r.has_rheology) {
    j.key("rheology").begin_object();
    j.field("periods_used", r.rheology_periods).field("mu_sp_amplitude", r.mu_amplitude).field("delta", r.delta_mu);
    j.field("delta_over_pi", r.delta_mu / M_PI).field("eta_prime", r.eta_prime).field("eta_double_prime", r.eta_double_prime);
    if (r.has_seen) {  // chapter 4, "The shear rate the cells see"
      j.field("seen_shear_rate_amplitude", r.seen_amplitude).field("seen_shear_rate_phase_over_pi", r.seen_phase / M_PI);
      j.field("delta_seen_over_pi", std::remainder(r.delta_mu - r.seen_phase, 2 * M_PI) / M_PI);
      j.field("stokes_lag_viscosity", r.mu_eff).field("stokes_lag_over_pi", r.stokes_lag / M_PI);
    }
    j.field("warnings", r.rheology_warnings);
    j.end_object();
  }
  if (cells && r.samples > 0) {  // a run shorter than one sampling interval has no row
    j.key("last_cell_observables").begin_object();
    j.field("mu_sp", r.last.mu_sp).field("N1", r.last.N1).field("N2", r.last.N2).field("taylor_D", r.last.taylor_D);
    j.field("a_max", r.last.a_max).field("theta", r.last.theta).field("T1", r.last.T1).field("T_iso", r.last.T_iso);
    j.field("indicator_updates", cells->indicator_updates());
    j.end_object();
  }
  if (r.has_wall_layer) {  // lengths in a0 (core/cells/wall_layer.hpp)
    j.key("wall_layer").begin_object();
    j.field("t_start", t_layer).field("samples", r.layer_samples).field("phi_mean", r.phi_gap);
    j.field("cdpl", r.cdpl).field("cdpl_std", r.cdpl_std).field("cdpl_bottom", layer->cdpl_bottom());
    j.field("cdpl_top", layer->cdpl_top()).field("dy_max", r.dy_max);
    j.field("bins_x", layer->bins_x()).field("bins_z", layer->bins_z());
    j.end_object();
  }
  if (r.has_quality) {  // how settled the run is (core/analysis/signal_quality.hpp)
    j.key("quality").begin_object();
    j.field("kind", std::string(r.quality.periodic ? "periodic" : "steady")).field("t_from", r.quality.t_from);
    j.key("fluctuation").begin_object();
    for (const auto& [name, v] : r.quality.fluctuation) j.field(name.c_str(), v);
    j.end_object();
    if (!r.quality.periodic) {  // steady shear: each column read as periodic at its dominant period
      j.key("dominant_period").begin_object();
      for (const auto& [name, p] : r.quality.readings) j.field(name.c_str(), p.period);
      j.end_object();
      j.key("periodic_residual").begin_object();
      for (const auto& [name, p] : r.quality.readings) j.field(name.c_str(), p.residual);
      j.end_object();
      j.key("period_means").begin_object();
      for (const auto& [name, p] : r.quality.readings) j.field(name.c_str(), p.period_means);
      j.end_object();
    }
    j.field("warnings", r.quality.warnings);
    j.end_object();
  }
  j.field("samples", r.samples);
  Provenance p = current_provenance(backend, threads);  // what made this result (core/run/provenance.hpp)
  p.start_utc = r.start_utc;
  write_provenance(j, p);
  j.end_object();
  return j.str() + "\n";
}

}  // namespace rbc::run
