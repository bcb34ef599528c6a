#pragma once
// Chooses the solver behind the FluidSolver and CellStages interfaces: "cpu" (the fast CPU
// solver, derived from the reference and equal to it bit for bit; the default), "reference"
// (the readable OpenMP loops) or "gpu" (CUDA).
#include <memory>
#include <string>

#include "core/lbm/fluid_solver.hpp"
#include "core/run/cell_stages.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"

namespace rbc::app {

std::unique_ptr<FluidSolver> make_fluid_solver(const std::string& backend, const Grid& g, double tau0);
// The cell stages of a scene with cells on that backend (call after make_fluid_solver, which
// rejects an unknown or unavailable backend).
std::unique_ptr<run::CellStages> make_cell_stages(const std::string& backend, const scene::Scene& s,
                                                  const LatticeUnits& u);

}  // namespace rbc::app
