#include "reference/cell_system.hpp"

#include <algorithm>
#include <utility>

#include "core/ibm/wall_force.hpp"
#include "reference/cell_observables.hpp"
#include "reference/coupling_points.hpp"
#include "reference/ibm_interpolation.hpp"
#include "reference/membrane_volume.hpp"

namespace rbc::reference {

CellSystem::CellSystem(const scene::Scene& s, const LatticeUnits& u) : CellSystem(s, u, cells::make_cell_setup(s, u)) {}

CellSystem::CellSystem(const scene::Scene& s, const LatticeUnits& u, cells::CellSetup setup)
    : run::CellStepper(run::cell_settings(s, u)), g_(u.grid), mech_(std::move(setup.reference), setup.parameters),
      spreader_(std::make_unique<ForceSpreader>(u.grid, settings().wall_rule, settings().delta_kernel)), indicator_(u.grid),
      X_(std::move(setup.X)) {
  check_markers_in_channel(g_, X_);
  X_at_indicator_ = X_;
}

void CellSystem::attach(FluidSolver& fluid) { fluid.macroscopic(rho_, u_); }  // u at t_0, for the first observables

void CellSystem::membrane_forces(double x_scale, double F_scale) {
  x_a0_.resize(X_.size());
  for (std::size_t i = 0; i < X_.size(); ++i) x_a0_[i] = x_scale * X_[i];
  mech_.membrane_forces(x_a0_, f_);  // [Gs a0], force of the membrane on the fluid
  F_.resize(f_.size());
  for (std::size_t i = 0; i < f_.size(); ++i) F_[i] = F_scale * f_[i];
}

const std::vector<Vec3>& CellSystem::coupling_points_now() {
  if (settings().retraction == 0.0) return X_;
  coupling_points(mech_.reference(), X_, settings().retraction, Y_);
  return Y_;
}

void CellSystem::spread(FluidSolver& fluid) {
  if (field_.size() != 3 * g_.nodes()) field_.assign(3 * g_.nodes(), 0.0);
  const std::vector<Vec3>& Y = coupling_points_now();
  spreader_->spread(Y, F_, field_, Spreading::Clear::touched);
  wall_force_ = ibm::direct_wall_force(Y, F_, g_.ny, spreader_->wall_rule(), spreader_->delta_kernel());
  fluid.set_force_field(field_);
}

void CellSystem::move_nodes(FluidSolver& fluid, const WallSpeeds& walls, ibm::NodeIntegrator integrator, double dt) {
  fluid.macroscopic(rho_, u_);
  if (settings().retraction == 0.0) {
    advance_markers(u_, g_, walls, integrator, dt, X_, settings().delta_kernel);
    return;
  }
  Y1_ = coupling_points_now();  // X + (Phi(Y) - Y), core/ibm/coupling_point.hpp
  advance_markers(u_, g_, walls, integrator, dt, Y1_, settings().delta_kernel);
  move_with_coupling_points(Y_, Y1_, X_);
}

void CellSystem::project_volumes(double x_scale, double X_scale) {
  x_a0_.resize(X_.size());
  for (std::size_t i = 0; i < X_.size(); ++i) x_a0_[i] = x_scale * X_[i];
  restore_volumes(mech_.reference(), x_a0_);
  for (std::size_t i = 0; i < X_.size(); ++i) X_[i] = X_scale * x_a0_[i];
}

void CellSystem::check_markers() { check_markers_in_channel(g_, X_); }

double CellSystem::max_displacement() {
  double moved = 0;
  for (std::size_t i = 0; i < X_.size(); ++i) moved = std::max(moved, norm(X_[i] - X_at_indicator_[i]));
  return moved;
}

void CellSystem::rebuild_viscosity(FluidSolver& fluid, IndicatorFrom from) {
  const run::CellSettings& k = settings();
  if (from == IndicatorFrom::current) {
    indicator_.update(mech_.reference().mesh, X_);
    if (tau_.size() != g_.nodes()) tau_.assign(g_.nodes(), k.tau0);
    X_at_indicator_ = X_;
  } else {  // a fresh field: the indicator resets only the nodes its own last update wrote
    indicator_.update(mech_.reference().mesh, X_at_indicator_);
    tau_.assign(g_.nodes(), k.tau0);
  }
  update_relaxation_times(indicator_, k.tau0, k.lambda, tau_);
  fluid.set_tau_field(tau_);
}

run::CellObservables CellSystem::summarize(FluidSolver&, const WallSpeeds& walls, const cells::ObservableScales& k) {
  std::vector<Vec3> v;  // u_ of the last move_nodes: now; at the points the nodes move with
  const std::vector<Vec3>& Y = coupling_points_now();
  interpolate_velocities(u_, g_, walls, Y, v, settings().delta_kernel);
  return summarize_cells(mech_.reference(), X_, F_, v, mech_.T1(), mech_.T_iso(), k, settings().retraction == 0.0 ? nullptr : &Y);
}

membrane::MembraneSnapshot CellSystem::snapshot(FluidSolver&, const WallSpeeds& walls, double a0) {
  std::vector<Vec3> v;
  interpolate_velocities(u_, g_, walls, coupling_points_now(), v, settings().delta_kernel);  // as summarize
  return membrane::make_membrane_snapshot(mech_.reference(), mech_.parameters(), a0, X_, std::move(v));
}

void CellSystem::load_state(FluidSolver& fluid, std::vector<Vec3> X, std::vector<Vec3> X_ind,
                            std::vector<double> field) {
  X_ = std::move(X);
  X_at_indicator_ = std::move(X_ind);
  field_ = std::move(field);
  if (!field_.empty()) fluid.set_force_field(field_);
  fluid.macroscopic(rho_, u_);  // u(t_n) with the force of t_{n-1}, as move_nodes left it
  // field_ still holds F(t_{n-1}); the fresh spreader's first call clears the whole field (it
  // has no record of written nodes yet), so none of it reaches the next step.
}

}  // namespace rbc::reference
