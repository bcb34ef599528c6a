#pragma once
// The reference cell stages (one or more cells sharing one reference mesh): Skalak or
// neo-Hookean membrane with bending and volume constraint (reference/membrane_*), the
// immersed boundary (reference/ibm_*), the interior indicator and tau field
// (reference/interior_indicator), and the observables (reference/cell_observables).
// Lengths: node positions X in lattice units (unwrapped); the membrane mechanics run in a0
// units (X / a0) with tensions in Gs, so lattice forces are F = f * Gs * a0 (lattice units).
#include <memory>

#include "core/membrane/membrane_reference.hpp"
#include "core/run/cell_stages.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "reference/ibm_node_update.hpp"
#include "reference/ibm_spreading.hpp"
#include "reference/interior_indicator.hpp"
#include "reference/membrane_forces.hpp"

namespace rbc::reference {

// What a scene's cells start from, shared by both backends: the reference mesh (with its
// reference state), the membrane parameters and the node positions (lattice units).
struct CellSetup {
  membrane::MembraneReference reference;
  membrane::MembraneParameters parameters;
  std::vector<Vec3> X;
};
CellSetup make_cell_setup(const scene::Scene& s, const LatticeUnits& u);

class CellSystem final : public run::CellStages {
 public:
  CellSystem(const scene::Scene& s, const LatticeUnits& u);
  CellSystem(const scene::Scene& s, const LatticeUnits& u, CellSetup setup);

  // CellStages over the reference fluid's host arrays (FluidSolver::set_force_field,
  // macroscopic, set_tau_field).
  void start(FluidSolver& fluid) override;
  void spread_forces(FluidSolver& fluid) override;
  void advect(FluidSolver& fluid, const WallSpeeds& walls) override;
  bool update_viscosity(FluidSolver& fluid) override;
  run::CellObservables observe(FluidSolver& fluid, const WallSpeeds& walls) override;
  WallExchange wall_force() const override { return wall_force_; }
  bool has_viscosity_contrast() const override { return lambda_ != 1.0; }
  std::vector<std::string> stage_lines() const override;
  double indicator_updates() const override { return indicator_updates_; }
  std::vector<Vec3> node_positions() const override { return X_; }
  membrane::MembraneSnapshot membrane_snapshot(FluidSolver& fluid, const WallSpeeds& walls) override;
  void save_state(FluidSolver& fluid, std::ostream& out) override;
  void restore_state(FluidSolver& fluid, std::istream& in) override;

  // The same stages on explicit host fields (tests drive a step by hand with these).
  void spread_forces(std::vector<double>& force_field);                 // SoA 3N
  void advect(const std::vector<double>& u, const WallSpeeds& walls);   // u SoA 3N
  bool update_viscosity(std::vector<double>& tau);                      // N
  run::CellObservables observe(const std::vector<double>& u, const WallSpeeds& walls);

  const std::vector<Vec3>& nodes() const { return X_; }
  // Spread with another implementation of the same field (the fast CPU backend's gather,
  // cpu/gather_spreading.hpp); its first call clears the whole field.
  void use_spreading(std::unique_ptr<Spreading> s) { spreader_ = std::move(s); }
  ibm::WallSpreading wall_rule() const { return spreader_->wall_rule(); }
  const membrane::MembraneReference& reference_mesh() const { return mech_.reference(); }
  int num_cells() const { return static_cast<int>(X_.size() / mech_.num_nodes()); }

 private:
  Grid g_;
  double a0_, Gs_, mu0_, gamma_dot0_, lambda_, tau0_, indicator_bound_;
  bool volume_constraint_;
  NodeIntegrator integrator_;
  MembraneMechanics mech_;
  std::unique_ptr<Spreading> spreader_;  // the scatter, or the fast CPU gather (same bits)
  InteriorIndicator indicator_;
  std::vector<Vec3> X_, X_at_indicator_;  // lattice coordinates
  std::vector<Vec3> x_a0_, f_, F_;        // a0 units; forces [Gs a0] and lattice
  std::vector<double> rho_, u_, field_, tau_;  // the fluid's fields as this backend sees them
  double indicator_updates_ = 0;
  WallExchange wall_force_{};  // the last spread's direct force on the walls (core/ibm/wall_force.hpp)
};

}  // namespace rbc::reference
