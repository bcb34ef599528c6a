#pragma once
// A coupled scene run on the reference backend from its text, as `rbcrheo run --backend reference`
// would (two threads, fluid at rest, the cells of the scene): the reference tests' driver.
#include <omp.h>

#include <string>

#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "reference/cell_system.hpp"
#include "reference/lbm_solver.hpp"

namespace rbc::test {

inline run::RunResult run_reference_scene(const std::string& text, const std::string& name, const std::string& dir) {
  omp_set_num_threads(2);
  const auto s = scene::load_scene_text(text, name);
  const auto u = derive_units(s);
  reference::LbmSolver solver(u.grid, u.tau0);
  run::initialise_at_rest(solver);
  reference::CellSystem cells(s, u);
  return run::run_scene(s, u, solver, {dir, 2, false}, &cells);
}

}  // namespace rbc::test
