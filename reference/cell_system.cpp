#include "reference/cell_system.hpp"

#include "core/ibm/wall_force.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "core/cells/cell_placement.hpp"
#include "core/io/binary_io.hpp"
#include "core/membrane/membrane_parameters.hpp"
#include "reference/cell_observables.hpp"
#include "reference/ibm_interpolation.hpp"
#include "reference/membrane_volume.hpp"

namespace rbc::reference {

namespace {

membrane::MembraneParameters parameters(const scene::Scene& s, const LatticeUnits& u) {
  membrane::MembraneParameters p;
  p.law = membrane::parse_elastic_law(s.law);
  p.C = s.C;
  p.kb = u.kb_star;  // kb / (Gs a0^2), continuum modulus (decisions.md, 16)
  return p;
}

}  // namespace

CellSetup make_cell_setup(const scene::Scene& s, const LatticeUnits& u) {
  CellSetup c{membrane::make_membrane_reference(cells::reference_shape(s)), parameters(s, u), {}};
  c.X = cells::place_cells(c.reference.mesh, cells::scene_cell_poses(s, u, c.reference.mesh), u.a0);
  return c;
}

CellSystem::CellSystem(const scene::Scene& s, const LatticeUnits& u) : CellSystem(s, u, make_cell_setup(s, u)) {}

CellSystem::CellSystem(const scene::Scene& s, const LatticeUnits& u, CellSetup setup)
    : g_(u.grid), a0_(u.a0), Gs_(u.Gs), mu0_(u.mu0), gamma_dot0_(u.gamma_dot0), lambda_(s.lambda), tau0_(u.tau0),
      indicator_bound_(s.indicator_bound), volume_constraint_(s.volume_constraint),
      integrator_(s.integrator == "euler" ? NodeIntegrator::euler : NodeIntegrator::rk4),
      mech_(std::move(setup.reference), setup.parameters), spreader_(std::make_unique<ForceSpreader>(u.grid, ibm::wall_spreading_of(s.wall_spreading))),
      indicator_(u.grid),
      X_(std::move(setup.X)) {
  check_markers_in_channel(g_, X_);
  X_at_indicator_ = X_;
}

std::vector<std::string> CellSystem::stage_lines() const {
  char b[160];
  std::vector<std::string> v;
  const auto& p = mech_.parameters();
  std::snprintf(b, sizeof b, "membrane: %s law, C = %g, %d nodes / %d elements per cell",
                p.law == membrane::ElasticLaw::Skalak ? "Skalak" : "neo-Hookean", p.C, mech_.num_nodes(),
                mech_.num_elements());
  v.push_back(b);
  if (p.kb > 0) {
    std::snprintf(b, sizeof b, "bending: Li et al. 2005 dihedral, kb/(Gs a0^2) = %g", p.kb);
    v.push_back(b);
  }
  if (volume_constraint_) v.push_back("volume-constraint: projection to V0 every step");
  std::snprintf(b, sizeof b, "immersed-boundary: cosine 4-point delta, fixed-point spreading, %s node update",
                integrator_ == NodeIntegrator::rk4 ? "RK4" : "Euler");
  v.push_back(b);
  if (has_viscosity_contrast()) {
    std::snprintf(b, sizeof b, "viscosity-field: lambda = %g, indicator rebuilt when nodes move %g dx", lambda_,
                  indicator_bound_);
    v.push_back(b);
  }
  v.push_back("cell-observables: stresslet (mu_sp, N1, N2), equivalent ellipsoid, tensions");
  return v;
}

void CellSystem::spread_forces(std::vector<double>& field) {
  x_a0_.resize(X_.size());
  for (std::size_t i = 0; i < X_.size(); ++i) x_a0_[i] = (1.0 / a0_) * X_[i];
  mech_.membrane_forces(x_a0_, f_);  // [Gs a0], force of the membrane on the fluid
  F_.resize(f_.size());
  for (std::size_t i = 0; i < f_.size(); ++i) F_[i] = (Gs_ * a0_) * f_[i];
  if (field.size() != 3 * g_.nodes()) field.assign(3 * g_.nodes(), 0.0);
  spreader_->spread(X_, F_, field, Spreading::Clear::touched);
  wall_force_ = ibm::direct_wall_force(X_, F_, g_.ny, spreader_->wall_rule());
}

void CellSystem::advect(const std::vector<double>& u, const WallSpeeds& walls) {
  advance_markers(u, g_, walls, integrator_, 1.0, X_);
  if (volume_constraint_) {
    for (std::size_t i = 0; i < X_.size(); ++i) x_a0_[i] = (1.0 / a0_) * X_[i];
    restore_volumes(mech_.reference(), x_a0_);
    for (std::size_t i = 0; i < X_.size(); ++i) X_[i] = a0_ * x_a0_[i];
  }
  check_markers_in_channel(g_, X_);
}

bool CellSystem::update_viscosity(std::vector<double>& tau) {
  if (!has_viscosity_contrast()) return false;
  double moved = 0;
  for (std::size_t i = 0; i < X_.size(); ++i) moved = std::max(moved, norm(X_[i] - X_at_indicator_[i]));
  if (indicator_updates_ > 0 && moved < indicator_bound_) return false;
  indicator_.update(mech_.reference().mesh, X_);
  if (tau.size() != g_.nodes()) tau.assign(g_.nodes(), tau0_);
  update_relaxation_times(indicator_, tau0_, lambda_, tau);
  X_at_indicator_ = X_;
  indicator_updates_ += 1;
  return true;
}

run::CellObservables CellSystem::observe(const std::vector<double>& u, const WallSpeeds& walls) {
  std::vector<Vec3> v;
  interpolate_velocities(u, g_, walls, X_, v);
  const ObservableScales k{a0_, mu0_, gamma_dot0_, lambda_, static_cast<double>(g_.nodes())};
  return summarize_cells(mech_.reference(), X_, F_, v, mech_.T1(), mech_.T_iso(), k);
}

void CellSystem::start(FluidSolver& fluid) {
  fluid.macroscopic(rho_, u_);                // velocity at t_0 for the first observables
  fluid.expect_macroscopic_every_step(true);  // the nodes need u after every step
  update_viscosity(fluid);
}
void CellSystem::spread_forces(FluidSolver& fluid) {
  spread_forces(field_);
  fluid.set_force_field(field_);
}
void CellSystem::advect(FluidSolver& fluid, const WallSpeeds& walls) {
  fluid.macroscopic(rho_, u_);
  advect(u_, walls);
}
bool CellSystem::update_viscosity(FluidSolver& fluid) {
  if (!update_viscosity(tau_)) return false;
  fluid.set_tau_field(tau_);
  return true;
}
run::CellObservables CellSystem::observe(FluidSolver&, const WallSpeeds& walls) { return observe(u_, walls); }
membrane::MembraneSnapshot CellSystem::membrane_snapshot(FluidSolver&, const WallSpeeds& walls) {
  std::vector<Vec3> v;
  interpolate_velocities(u_, g_, walls, X_, v);  // u_ of the last advect, as observe
  return membrane::make_membrane_snapshot(mech_.reference(), mech_.parameters(), a0_, X_, std::move(v));
}

void CellSystem::save_state(FluidSolver&, std::ostream& out) {
  io::write_vector(out, X_);
  io::write_vector(out, X_at_indicator_);
  io::write_pod(out, indicator_updates_);
  io::write_vector(out, field_);  // the force field of the last spread (F of t_{n-1})
}

void CellSystem::restore_state(FluidSolver& fluid, std::istream& in) {
  auto X = io::read_vector<Vec3>(in, "node positions");
  auto X_ind = io::read_vector<Vec3>(in, "indicator positions");
  if (X.size() != X_.size() || X_ind.size() != X_.size())
    throw std::runtime_error("checkpoint: the node count does not match the scene's cells");
  X_ = std::move(X);
  X_at_indicator_ = std::move(X_ind);
  indicator_updates_ = io::read_pod<double>(in, "indicator updates");
  field_ = io::read_vector<double>(in, "force field");
  if (!field_.empty()) fluid.set_force_field(field_);
  fluid.macroscopic(rho_, u_);                // u(t_n) with the force of t_{n-1}, as advect left it
  fluid.expect_macroscopic_every_step(true);
  // field_ still holds F(t_{n-1}); the fresh spreader's first call clears the whole field (it
  // has no record of written nodes yet), so none of it reaches the next step.
  if (has_viscosity_contrast() && indicator_updates_ > 0) {  // the field of the last rebuild
    indicator_.update(mech_.reference().mesh, X_at_indicator_);
    tau_.assign(g_.nodes(), tau0_);
    update_relaxation_times(indicator_, tau0_, lambda_, tau_);
    fluid.set_tau_field(tau_);
  }
  check_markers_in_channel(g_, X_);
}

}  // namespace rbc::reference
