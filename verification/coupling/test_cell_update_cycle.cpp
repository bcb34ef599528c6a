// cells.update_every (core/run/cell_update_cycle.hpp): the cycles a run's steps fall into, and
// the run driver's use of them. A cycle of at most k steps begins where the last one ended; it
// ends on every k-th step and wherever the run needs the cells' state; the node update's time
// steps add up to the steps run, so the nodes travel the whole run's time.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/run/cell_update_cycle.hpp"
#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "reference/cell_system.hpp"
#include "reference/lbm_solver.hpp"
#include "verification/coupling/coupled_scenes.hpp"

using namespace rbc;

TEST(CellUpdateCycle, CyclesOfAtMostKStepsThatEndWhereNeeded) {
  for (int k : {1, 2, 3, 7}) {
    run::CellUpdateCycle c(k, 0);
    double travelled = 0;
    long long begun = 0, longest = 0;
    for (long long n = 0; n < 100; ++n) {
      if (c.begins_at(n)) begun += 1;
      const bool needed = n % 10 == 9 || n == 99;  // a sample every 10 steps, and the last step
      if (c.ends_after(n, needed)) {
        const long long first = c.start();
        const double L = c.close_after(n);
        EXPECT_EQ(L, static_cast<double>(n + 1 - first)) << "k = " << k;
        EXPECT_LE(L, k) << "k = " << k;
        longest = std::max<long long>(longest, static_cast<long long>(L));
        travelled += L;
        EXPECT_TRUE(c.begins_at(n + 1));
      } else {
        EXPECT_FALSE(needed);
        EXPECT_NE((n + 1) % k, 0);
      }
    }
    EXPECT_EQ(travelled, 100.0) << "k = " << k;  // the nodes move for every step run
    EXPECT_EQ(longest, std::min(k, 10)) << "k = " << k;
    if (k == 1) EXPECT_EQ(begun, 100);
  }
  run::CellUpdateCycle resumed(4, 37);  // a checkpoint mid-cycle: the next cycle ends at 39 + 1
  EXPECT_FALSE(resumed.begins_at(38));
  EXPECT_FALSE(resumed.ends_after(38, false));
  EXPECT_TRUE(resumed.ends_after(39, false));
  EXPECT_EQ(resumed.close_after(39), 3.0);
}

namespace {
std::string run_csv(const std::vector<std::string>& sets, const std::string& name) {
  const auto s = scene::load_scene_text(test::kSmallRbcSaos, "cycle", sets);
  const auto u = derive_units(s);
  reference::LbmSolver solver(u.grid, u.tau0);
  reference::CellSystem cells(s, u);
  run::initialise_at_rest(solver);
  const std::string dir = (std::filesystem::temp_directory_path() / ("rbcrheo_cycle_" + name)).string();
  std::filesystem::remove_all(dir);
  run::RunOptions opt{dir, 1, false};
  run::run_scene(s, u, solver, opt, &cells);
  std::ifstream in(dir + "/timeseries.csv");
  std::stringstream b;
  b << in.rdbuf();
  std::filesystem::remove_all(dir);
  return b.str();
}
}  // namespace

// The RBC in SAOS at Ca0 = 0.4 (Sigma 4.1, so 16 at k = 4; one period of f_in = 0.5, 960 steps,
// samples 48 steps apart): k = 1 is the
// paper's scheme, so its key spelled out changes nothing; k = 4 moves the same cell with a
// quarter of the cell stages and gives other rows, as it must.
TEST(CellUpdateCycle, KOfOneIsThePapersSchemeAndFourChangesTheRows) {
  const std::vector<std::string> base = {"shear.t_end=2", "shear.samples_per_period=20", "cells.Ca0=0.4"};
  const std::string plain = run_csv(base, "plain");
  auto one = base, four = base;
  one.push_back("cells.update_every=1");
  four.push_back("cells.update_every=4");
  EXPECT_EQ(run_csv(one, "one"), plain);
  const std::string k4 = run_csv(four, "four");
  EXPECT_NE(k4, plain);
  EXPECT_EQ(std::count(k4.begin(), k4.end(), '\n'), std::count(plain.begin(), plain.end(), '\n'));
}
