#pragma once
// The scene's settings of the cell stages, read once for every backend (core/run/cell_stepper.hpp):
// the scales between lattice units and a0 units (docs/method/02-units.md: X = a0 x, F = Gs a0 f),
// the viscosity contrast and its indicator bound, the volume constraint, the node integrator
// and the wall rule, delta kernel and coupling-point retraction of the immersed boundary.
#include <string>

#include "core/cells/suspension_summary.hpp"
#include "core/ibm/node_update.hpp"
#include "core/ibm/wall_force.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"

namespace rbc::run {

struct CellSettings {
  Grid grid;
  double a0, Gs, mu0, gamma_dot0, lambda, tau0;
  double indicator_bound;  // rebuild the indicator when a node has moved this far [dx]
  bool volume_constraint;
  ibm::NodeIntegrator integrator;
  ibm::WallSpreading wall_rule;
  ibm::DeltaKernel delta_kernel;
  double retraction;  // r_d of the coupling points [dx] (core/ibm/coupling_point.hpp); 0: at the nodes

  double to_a0() const { return 1.0 / a0; }       // x = X / a0
  double force_scale() const { return Gs * a0; }  // F = Gs a0 f [lattice units]
  bool viscosity_contrast() const { return lambda != 1.0; }
  cells::ObservableScales observable_scales() const {
    return {a0, mu0, gamma_dot0, lambda, static_cast<double>(grid.nodes())};
  }
};

ibm::NodeIntegrator node_integrator_of(const std::string& key);  // cells.integrator: "rk4" | "euler"
CellSettings cell_settings(const scene::Scene& s, const LatticeUnits& u);

}  // namespace rbc::run
