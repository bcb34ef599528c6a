#pragma once
// The cell stages of a coupled step as the run driver sees them (paper II.B): membrane forces
// spread onto the lattice (immersed boundary), membrane nodes moved with the fluid, the viscosity
// field rebuilt from the membranes, and the per-step observables. core/run/cell_stepper.hpp
// implements them once over backend primitives (reference/cell_system.hpp, gpu/device_cell_system.hpp).
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/lbm/fluid_solver.hpp"
#include "core/membrane/membrane_snapshot.hpp"
#include "core/vec3.hpp"

namespace rbc::run {

// Per-sample observables (timeseries.csv columns; for one cell, that cell's values).
struct CellObservables {
  double mu_sp, N1, N2;         // particle stress / (mu0 gamma_dot0)
  double taylor_D, a_max, theta;  // equivalent ellipsoid; a_max in a0; theta in rad
  double T1, T_iso;             // area-weighted mean tensions / Gs
};

// Each call takes the fluid solver of the same backend: a backend reads and writes that
// solver's own arrays (host vectors for the reference, device memory for the GPU), so no field
// crosses the interface on the device path.
class CellStages {
 public:
  virtual ~CellStages() = default;
  // Before the first step: the velocity of the initial state and the initial viscosity field.
  virtual void start(FluidSolver& fluid) = 0;
  // Membrane forces at the current node positions, spread onto the fluid's force field (Guo).
  virtual void spread_forces(FluidSolver& fluid) = 0;
  // After fluid.step: move the nodes with the fluid's new velocity field; walls at that time.
  // dt: the node update's time step in fluid steps, 1, or the steps since the last update under
  // cells.update_every (core/run/cell_update_cycle.hpp).
  virtual void advect(FluidSolver& fluid, const WallSpeeds& walls, double dt = 1.0) = 0;
  // Rebuild the indicator and the fluid's tau field when the nodes have moved more than the
  // bound since the last rebuild; returns true if it did.
  virtual bool update_viscosity(FluidSolver& fluid) = 0;
  // Observables at the current positions: needs the forces of the current positions
  // (spread_forces called first) and the velocity of the current time (the last advect's).
  virtual CellObservables observe(FluidSolver& fluid, const WallSpeeds& walls) = 0;
  // mu_sp's membrane term alone (paper eq. stresslet without its (1 - lambda) viscosity-contrast
  // term), at the state observe would see; mu_sp minus it is the contrast term.
  virtual double membrane_mu_sp(FluidSolver& fluid, const WallSpeeds& walls) = 0;
  // The force the last spread_forces gave the walls directly (the adjoint wall rule,
  // core/ibm/wall_force.hpp); zero under the mirror rule.
  virtual WallExchange wall_force() const = 0;
  virtual bool has_viscosity_contrast() const = 0;
  virtual double indicator_updates() const = 0;
  // All cells' membrane node positions (lattice units, unwrapped; cell c's nodes at
  // [c n, (c+1) n)), for the host-side profiles of core/cells/wall_layer.hpp. The GPU downloads.
  virtual std::vector<Vec3> node_positions() const = 0;
  // The membranes for a VTK snapshot (core/io/membrane_vtp.hpp), between steps: the node
  // positions, their velocities interpolated from the fluid's current velocity with these walls
  // (as observe does), and per element J_s, T1, T_iso from membrane::make_membrane_snapshot on
  // the host. The GPU downloads positions and velocities, so both backends write the same bytes.
  virtual membrane::MembraneSnapshot membrane_snapshot(FluidSolver& fluid, const WallSpeeds& walls) = 0;
  // For the fluid's VTK snapshot: the interior indicator I of the last rebuild (one per node;
  // empty without viscosity contrast), and the force field last spread (SoA, 3 per node; empty
  // before the first spread). The GPU downloads both.
  virtual std::vector<double> indicator_field() const = 0;
  virtual std::vector<double> force_field(FluidSolver& fluid) = 0;
  // Checkpoints (core/run/checkpoint.hpp), taken between steps: what a resumed run needs to go on
  // bit for bit -- the node positions, those of the last indicator rebuild, the rebuild count,
  // and the force field last spread onto the fluid (it enters the velocity of the current time).
  virtual void save_state(FluidSolver& fluid, std::ostream& out) = 0;
  // In place of start(), after the fluid's populations are restored: the nodes, the fluid's
  // force field and the velocity of the current time, and the viscosity field rebuilt from the
  // positions of the last rebuild.
  virtual void restore_state(FluidSolver& fluid, std::istream& in) = 0;
};

}  // namespace rbc::run
