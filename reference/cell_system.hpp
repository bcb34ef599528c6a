#pragma once
// The reference cell stages (one or more cells sharing one reference mesh) on the reference
// fluid's host arrays: the primitives of run::CellStepper (core/run/cell_stepper.hpp, which owns
// the order, the scales and the checkpoint records) written as plain loops -- Skalak or
// neo-Hookean membrane with bending and volume constraint (reference/membrane_*), the immersed
// boundary (reference/ibm_*), the interior indicator and tau field (reference/interior_indicator),
// and the observables (reference/cell_observables); with cells.retraction > 0 the immersed
// boundary acts at retracted coupling points (reference/coupling_points).
// Lengths: node positions X in lattice units (unwrapped); the membrane mechanics run in a0
// units (X / a0) with tensions in Gs, so lattice forces are F = f * Gs * a0 (lattice units).
#include <memory>

#include "core/cells/cell_setup.hpp"
#include "core/run/cell_stepper.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "reference/ibm_node_update.hpp"
#include "reference/ibm_spreading.hpp"
#include "reference/interior_indicator.hpp"
#include "reference/membrane_forces.hpp"

namespace rbc::reference {

class CellSystem final : public run::CellStepper {
 public:
  CellSystem(const scene::Scene& s, const LatticeUnits& u);
  CellSystem(const scene::Scene& s, const LatticeUnits& u, cells::CellSetup setup);

  WallExchange wall_force() const override { return wall_force_; }
  std::vector<Vec3> node_positions() const override { return X_; }
  std::vector<double> indicator_field() const override {
    return indicator_updates() > 0 ? indicator_.field() : std::vector<double>{};
  }

  const std::vector<Vec3>& nodes() const { return X_; }
  // Spread with another implementation of the same field (the fast CPU backend's gather,
  // cpu/gather_spreading.hpp); its first call clears the whole field.
  void use_spreading(std::unique_ptr<Spreading> s) { spreader_ = std::move(s); }
  ibm::WallSpreading wall_rule() const { return spreader_->wall_rule(); }
  ibm::DeltaKernel delta_kernel() const { return spreader_->delta_kernel(); }
  const membrane::MembraneReference& reference_mesh() const { return mech_.reference(); }
  int num_cells() const { return static_cast<int>(X_.size() / mech_.num_nodes()); }

 private:
  void attach(FluidSolver& fluid) override;
  void membrane_forces(double x_scale, double F_scale) override;
  void spread(FluidSolver& fluid) override;
  void move_nodes(FluidSolver& fluid, const WallSpeeds& walls, ibm::NodeIntegrator integrator, double dt) override;
  void project_volumes(double x_scale, double X_scale) override;
  void check_markers() override;
  double max_displacement() override;
  void rebuild_viscosity(FluidSolver& fluid, IndicatorFrom from) override;
  run::CellObservables summarize(FluidSolver& fluid, const WallSpeeds& walls,
                                 const cells::ObservableScales& k) override;
  membrane::MembraneSnapshot snapshot(FluidSolver& fluid, const WallSpeeds& walls, double a0) override;
  std::size_t marker_count() const override { return X_.size(); }
  std::vector<Vec3> indicator_positions() const override { return X_at_indicator_; }
  std::vector<double> spread_field(FluidSolver&) const override { return field_; }
  void load_state(FluidSolver& fluid, std::vector<Vec3> X, std::vector<Vec3> X_ind,
                  std::vector<double> field) override;

  // The points interpolation and spreading use: X_ itself, or with cells.retraction > 0 the
  // retracted points X - r_d n (core/ibm/coupling_point.hpp), written to Y_.
  const std::vector<Vec3>& coupling_points_now();

  Grid g_;
  MembraneMechanics mech_;
  std::unique_ptr<Spreading> spreader_;  // the scatter, or the fast CPU gather (same bits)
  InteriorIndicator indicator_;
  std::vector<Vec3> X_, X_at_indicator_;  // lattice coordinates
  std::vector<Vec3> Y_, Y1_;              // coupling points and their update (cells.retraction > 0)
  std::vector<Vec3> x_a0_, f_, F_;        // a0 units; forces [Gs a0] and lattice
  std::vector<double> rho_, u_, field_, tau_;  // the fluid's fields as this backend sees them
  WallExchange wall_force_{};  // the last spread's direct force on the walls (core/ibm/wall_force.hpp)
};

}  // namespace rbc::reference
