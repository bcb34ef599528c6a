// The VTK snapshots on both backends (docs/run-directory.md, "VTK snapshots"): three RBCs in SAOS
// with a snapshot every 0.25 strain to t = 0.5. Each backend's cells_N.vtp comes from its own
// state through CellStages::membrane_snapshot (the GPU downloads positions and velocities) and the
// same host code. Verification build: cells_N.vtp and fields.pvd identical byte for byte. Fast
// build: the same arrays to Float32 rounding of values that differ by about 1e-13.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/membrane_vtp.hpp"
#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "gpu/device_cell_system.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#include "reference/cell_system.hpp"
#include "reference/lbm_solver.hpp"
#include "verification/coupling/coupled_scenes.hpp"
#include "verification/gpu/coupled_backend.hpp"
#include "verification/gpu/gpu_test_util.hpp"

using namespace rbc;
using test::kExact;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// The run contract of `rbcrheo run` on one backend, into dir.
void run_backend(bool gpu, const std::string& dir) {
  std::vector<std::string> sets = test::kThreeCells;
  for (const char* kv : {"output.vtk=true", "output.vtk_interval=0.25", "shear.t_end=0.5", "output.vtk_force=true"})
    sets.push_back(kv);
  const auto s = scene::load_scene_text(test::kSmallRbcSaos, "vtk", sets);
  const auto u = derive_units(s);
  test::CoupledBackend b = test::make_coupled_backend(gpu, s, u);
  std::filesystem::remove_all(dir);
  run::run_scene(s, u, *b.solver, run::RunOptions{dir, omp_get_max_threads(), false}, b.cells.get());
}

// max |a - b| / max |b| over one array.
double rel_difference(const std::vector<float>& a, const std::vector<float>& b) {
  double d = 0, m = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    d = std::max(d, std::fabs(static_cast<double>(a[i]) - b[i]));
    m = std::max(m, std::fabs(static_cast<double>(b[i])));
  }
  return m > 0 ? d / m : d;
}

}  // namespace

TEST(GpuVtk, MembraneSnapshotsAgree) {
  RBC_REQUIRE_GPU();
  const std::string base = testing::TempDir() + "gpu_vtk_";
  run_backend(false, base + "ref");
  run_backend(true, base + "gpu");
  EXPECT_EQ(slurp(base + "gpu/fields.pvd"), slurp(base + "ref/fields.pvd"));
  for (const char* f : {"cells_000000.vtp", "cells_000001.vtp"}) {
    const std::string ref = slurp(base + "ref/" + f), dev = slurp(base + "gpu/" + f);
    ASSERT_FALSE(ref.empty()) << f;
    if (kExact) {
      EXPECT_TRUE(dev == ref) << f << ": GPU and reference .vtp differ (" << dev.size() << " vs " << ref.size()
                              << " bytes)";
      std::printf("[vtk, verification build] %s: %zu bytes, identical: %s\n", f, ref.size(), dev == ref ? "yes" : "NO");
      continue;
    }
    const auto a = io::read_membrane_vtp(base + "gpu/" + f), b = io::read_membrane_vtp(base + "ref/" + f);
    ASSERT_EQ(a.pieces, b.pieces);
    EXPECT_EQ(a.connectivity, b.connectivity);
    EXPECT_EQ(a.cell_id, b.cell_id);
    const double dp = rel_difference(a.points, b.points), dv = rel_difference(a.velocity, b.velocity),
                 dj = rel_difference(a.J_s, b.J_s), dt = rel_difference(a.T_iso, b.T_iso),
                 d1 = rel_difference(a.T1, b.T1);
    std::printf("[vtk, fast build] %s: max rel difference points %.2e, velocity %.2e, J_s %.2e, T_iso %.2e, T1 %.2e\n",
                f, dp, dv, dj, dt, d1);
    // A Float32 value moves by at most one unit in the last place (6e-8 relative) when the double
    // behind it moves by 1e-13; tensions amplify the position difference by about C = 100.
    for (double d : {dp, dv, dj, dt, d1}) EXPECT_LE(d, 1e-6) << f;
  }
  // The fluid's snapshots with the indicator (lambda = 5) and the spread force: the same bytes
  // in the verification build; in the fast build the same size (the values differ in the last
  // bits of rho, u and F, as the coupled time series do: docs/gpu.md).
  for (const char* f : {"fields_000000.vti", "fields_000001.vti"}) {
    const std::string ref = slurp(base + "ref/" + f), dev = slurp(base + "gpu/" + f);
    ASSERT_FALSE(ref.empty()) << f;
    EXPECT_NE(ref.find("Name=\"indicator\""), std::string::npos) << f;
    EXPECT_NE(ref.find("Name=\"force\""), std::string::npos) << f;
    EXPECT_EQ(dev.size(), ref.size()) << f;
    if (kExact) EXPECT_TRUE(dev == ref) << f << ": GPU and reference .vti differ";
  }
}
