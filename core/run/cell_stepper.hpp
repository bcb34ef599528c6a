#pragma once
// The cell stages of a coupled step, written once for every backend (paper II.B): the order of
// the stages, the scales between lattice and a0 units (X = a0 x, F = Gs a0 f), the decision to
// rebuild the viscosity field, and the checkpoint records. A backend derives from CellStepper
// and supplies the primitives below on its own storage (reference/cell_system.hpp on host
// vectors, gpu/device_cell_system.hpp on device buffers); it never repeats the orchestration.
//   spread_forces: F = Gs a0 f(X / a0), then F spread onto the fluid (Guo force field)
//   advect:        nodes moved with the fluid's new velocity, volumes projected back to V0,
//                  markers checked against the channel
//   update_viscosity: indicator and tau field rebuilt once a node has moved indicator_bound dx
//                  since the last rebuild (always the first time)
#include <cstddef>
#include <istream>
#include <ostream>
#include <vector>

#include "core/membrane/membrane_snapshot.hpp"
#include "core/run/cell_settings.hpp"
#include "core/run/cell_stages.hpp"

namespace rbc::run {

class CellStepper : public CellStages {
 public:
  void start(FluidSolver& fluid) final;
  void spread_forces(FluidSolver& fluid) final;
  void advect(FluidSolver& fluid, const WallSpeeds& walls, double dt = 1.0) final;
  bool update_viscosity(FluidSolver& fluid) final;
  CellObservables observe(FluidSolver& fluid, const WallSpeeds& walls) final;
  double membrane_mu_sp(FluidSolver& fluid, const WallSpeeds& walls) final;
  membrane::MembraneSnapshot membrane_snapshot(FluidSolver& fluid, const WallSpeeds& walls) final;
  std::vector<double> force_field(FluidSolver& fluid) final { return spread_field(fluid); }
  // X, the positions of the last rebuild, the rebuild count, the force field last spread.
  void save_state(FluidSolver& fluid, std::ostream& out) final;
  void restore_state(FluidSolver& fluid, std::istream& in) final;
  bool has_viscosity_contrast() const final { return settings_.viscosity_contrast(); }
  double indicator_updates() const final { return updates_; }
  const CellSettings& settings() const { return settings_; }

 protected:
  explicit CellStepper(const CellSettings& s) : settings_(s) {}

  // Where the indicator is rebuilt from: the current positions (which become the positions of
  // the last rebuild), or, after a restore, the positions of the last rebuild.
  enum class IndicatorFrom { current, restored };

  // ---- primitives, on the backend's own storage ----
  // The fluid this backend runs on, before the first step: the GPU checks that it is its own,
  // the reference reads the velocity of the initial state.
  virtual void attach(FluidSolver& fluid) = 0;
  // F = F_scale f(x_scale X): the membrane forces on the fluid at x = x_scale X (a0 units).
  virtual void membrane_forces(double x_scale, double F_scale) = 0;
  // F at X onto the fluid's force field, and the walls' direct share (core/ibm/wall_force.hpp).
  virtual void spread(FluidSolver& fluid) = 0;
  // One node update of dt fluid steps with the fluid's velocity after its step and the walls at
  // that time.
  virtual void move_nodes(FluidSolver& fluid, const WallSpeeds& walls, ibm::NodeIntegrator integrator, double dt) = 0;
  // Every cell's volume back to V0 (core/membrane/volume_projection.hpp) at x = x_scale X,
  // then X = X_scale x.
  virtual void project_volumes(double x_scale, double X_scale) = 0;
  virtual void check_markers() = 0;      // throws as ibm::check_markers_in_channel
  virtual double max_displacement() = 0;  // max over the nodes of |X - X at the last rebuild|
  // The indicator and the fluid's tau field (core/cells/viscosity_contrast.hpp).
  virtual void rebuild_viscosity(FluidSolver& fluid, IndicatorFrom from) = 0;
  virtual CellObservables summarize(FluidSolver& fluid, const WallSpeeds& walls, const cells::ObservableScales& k) = 0;
  virtual membrane::MembraneSnapshot snapshot(FluidSolver& fluid, const WallSpeeds& walls, double a0) = 0;
  // Checkpoint state: the positions of the last rebuild, the force field last spread (empty
  // before the first spread), and all three restored (with the fluid's velocity of the current
  // time recomputed, and the spreading's record of written nodes cleared).
  virtual std::size_t marker_count() const = 0;
  virtual std::vector<Vec3> indicator_positions() const = 0;
  virtual std::vector<double> spread_field(FluidSolver& fluid) const = 0;
  // (indicator_field() of CellStages: I of the last rebuild, empty before one.)
  virtual void load_state(FluidSolver& fluid, std::vector<Vec3> X, std::vector<Vec3> X_ind,
                          std::vector<double> field) = 0;

 private:
  CellSettings settings_;
  double updates_ = 0;  // indicator rebuilds (a double in the checkpoint's records)
};

}  // namespace rbc::run
