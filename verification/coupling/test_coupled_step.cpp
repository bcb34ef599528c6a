// The coupled reference step: fluid + membrane + immersed boundary + viscosity field,
// driven through the run contract. Quick checks of what must hold exactly; the validation
// against the capsule literature is in docs/accuracy.md.
#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/run/run_driver.hpp"
#include "coupled_scenes.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "reference/cell_system.hpp"
#include "reference/lbm_solver.hpp"
#include "core/shear_protocol.hpp"
#include "reference/membrane_volume.hpp"

using namespace rbc;
namespace fs = std::filesystem;

namespace {
const char* kScene = test::kSmallRbcSaos;
const std::vector<std::string>& kThreeCells = test::kThreeCells;

std::string run_to_text(int threads, const std::string& dir, const std::vector<std::string>& sets = {},
                        std::vector<double>* volumes = nullptr) {
  omp_set_num_threads(threads);
  const auto s = scene::load_scene_text(kScene, "coupled", sets);
  const auto u = derive_units(s);
  reference::LbmSolver solver(u.grid, u.tau0);
  run::initialise_at_rest(solver);
  reference::CellSystem cells(s, u);
  run::run_scene(s, u, solver, {dir, threads, false}, &cells);
  if (volumes) {  // each cell's volume / V0 at the end
    const int nn = cells.reference_mesh().topology.num_nodes;
    std::vector<Vec3> xa(cells.nodes().size());
    for (std::size_t i = 0; i < xa.size(); ++i) xa[i] = (1.0 / u.a0) * cells.nodes()[i];
    for (int c = 0; c < cells.num_cells(); ++c)
      volumes->push_back(reference::cell_volume(cells.reference_mesh().mesh, xa.data() + c * nn) /
                         cells.reference_mesh().volume0);
  }
  std::ifstream in(dir + "/timeseries.csv");
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}
}  // namespace

// principle 3, docs/decisions.md for the whole coupled step: membrane forces, spreading as a gather,
// interpolation, RK4, volume projection, indicator and tau field are all fixed-order.
TEST(CoupledStep, TimeSeriesBitwiseIdenticalOnOneAndTwoThreads) {
  const std::string d1 = (fs::temp_directory_path() / "rbc_coupled_1").string();
  const std::string d2 = (fs::temp_directory_path() / "rbc_coupled_2").string();
  const std::string a = run_to_text(1, d1), b = run_to_text(2, d2);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_GT(a.size(), 200u);
  EXPECT_EQ(a, b);
  fs::remove_all(d1);
  fs::remove_all(d2);
}

// Several cells: the same determinism, and every cell keeps its volume (the projection runs per
// cell; tolerance as in VolumeConstraintHoldsDuringShear).
TEST(CoupledStep, ThreeCellsBitwiseIdenticalOnOneAndTwoThreadsAndKeepTheirVolumes) {
  const std::string d1 = (fs::temp_directory_path() / "rbc_coupled3_1").string();
  const std::string d2 = (fs::temp_directory_path() / "rbc_coupled3_2").string();
  std::vector<double> V;
  const std::string a = run_to_text(1, d1, kThreeCells, &V), b = run_to_text(2, d2, kThreeCells);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_GT(a.size(), 200u);
  EXPECT_EQ(a, b);
  ASSERT_EQ(V.size(), 3u);
  for (double v : V) EXPECT_NEAR(v, 1.0, 1e-10);
  fs::remove_all(d1);
  fs::remove_all(d2);
}

// A cell at rest in fluid at rest, at its reference shape: zero membrane force, so nothing moves
// (to round-off of the force evaluation, ~1e-16 Gs a0 per node).
TEST(CoupledStep, RelaxedCellInQuiescentFluidStaysPut) {
  auto s = scene::load_scene_text(kScene, "rest", {"shear.mode=steady", "fluid.Re=0.000001"});
  const auto u = derive_units(s);
  reference::LbmSolver solver(u.grid, u.tau0);
  run::initialise_at_rest(solver);
  reference::CellSystem cells(s, u);
  const auto X0 = cells.nodes();
  cells.start(solver);
  for (int n = 0; n < 50; ++n) {
    cells.spread_forces(solver);
    solver.step({0.0, 0.0});
    cells.advect(solver, {0.0, 0.0});
  }
  double moved = 0;
  for (std::size_t i = 0; i < X0.size(); ++i) moved = std::max(moved, norm(cells.nodes()[i] - X0[i]));
  EXPECT_LT(moved, 1e-10);  // lattice units; round-off forces ~1e-16 integrated over 50 steps
}

// The volume constraint (Freund 2007) keeps the cell volume at V0 (paper: error < 1e-3 %).
TEST(CoupledStep, VolumeConstraintHoldsDuringShear) {
  const auto s = scene::load_scene_text(kScene, "vol", {"shear.mode=steady"});
  const auto u = derive_units(s);
  reference::LbmSolver solver(u.grid, u.tau0);
  run::initialise_at_rest(solver);
  reference::CellSystem cells(s, u);
  const ShearProtocol shear{false, 0.0, u.U_wall};
  cells.start(solver);
  for (int n = 0; n < 200; ++n) {
    cells.spread_forces(solver);
    solver.step(shear.walls(n + 0.5));
    cells.advect(solver, shear.walls(n + 1.0));
  }
  std::vector<Vec3> xa(cells.nodes().size());
  for (std::size_t i = 0; i < xa.size(); ++i) xa[i] = (1.0 / u.a0) * cells.nodes()[i];
  const double V = reference::cell_volume(cells.reference_mesh().mesh, xa.data());
  EXPECT_NEAR(V / cells.reference_mesh().volume0, 1.0, 1e-10);  // projection tolerance 1e-14, margin
}
