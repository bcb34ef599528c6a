#include "core/run/cell_stepper.hpp"

#include <stdexcept>
#include <utility>

#include "core/io/binary_io.hpp"

namespace rbc::run {

void CellStepper::start(FluidSolver& fluid) {
  attach(fluid);
  fluid.expect_macroscopic_every_step(true);  // the nodes need u after every step
  update_viscosity(fluid);
}

void CellStepper::spread_forces(FluidSolver& fluid) {
  membrane_forces(settings_.to_a0(), settings_.force_scale());
  spread(fluid);
}

void CellStepper::advect(FluidSolver& fluid, const WallSpeeds& walls, double dt) {
  move_nodes(fluid, walls, settings_.integrator, dt);
  if (settings_.volume_constraint) project_volumes(settings_.to_a0(), settings_.a0);
  check_markers();
}

bool CellStepper::update_viscosity(FluidSolver& fluid) {
  if (!has_viscosity_contrast()) return false;
  if (updates_ > 0 && max_displacement() < settings_.indicator_bound) return false;
  rebuild_viscosity(fluid, IndicatorFrom::current);
  updates_ += 1;
  return true;
}

CellObservables CellStepper::observe(FluidSolver& fluid, const WallSpeeds& walls) {
  return summarize(fluid, walls, settings_.observable_scales());
}

// The stresslet at lambda = 1 has no contrast term (core/cells/stresslet.hpp): the same summarize,
// so both backends give it as they give mu_sp.
double CellStepper::membrane_mu_sp(FluidSolver& fluid, const WallSpeeds& walls) {
  cells::ObservableScales k = settings_.observable_scales();
  k.lambda = 1.0;
  return summarize(fluid, walls, k).mu_sp;
}

membrane::MembraneSnapshot CellStepper::membrane_snapshot(FluidSolver& fluid, const WallSpeeds& walls) {
  return snapshot(fluid, walls, settings_.a0);
}

void CellStepper::save_state(FluidSolver& fluid, std::ostream& out) {
  io::write_vector(out, node_positions());
  io::write_vector(out, indicator_positions());
  io::write_pod(out, updates_);
  io::write_vector(out, spread_field(fluid));  // F of t_{n-1}: it enters u(t_n)
}

void CellStepper::restore_state(FluidSolver& fluid, std::istream& in) {
  auto X = io::read_vector<Vec3>(in, "node positions");
  auto X_ind = io::read_vector<Vec3>(in, "indicator positions");
  if (X.size() != marker_count() || X_ind.size() != X.size())
    throw std::runtime_error("checkpoint: the node count does not match the scene's cells");
  updates_ = io::read_pod<double>(in, "indicator updates");
  auto field = io::read_vector<double>(in, "force field");
  fluid.expect_macroscopic_every_step(true);
  load_state(fluid, std::move(X), std::move(X_ind), std::move(field));
  if (has_viscosity_contrast() && updates_ > 0) rebuild_viscosity(fluid, IndicatorFrom::restored);
  check_markers();
}

}  // namespace rbc::run
