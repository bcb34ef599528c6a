// Checkpoint and resume (core/run/checkpoint.hpp): a run stopped between checkpoints and resumed
// from the last one writes the same timeseries.csv, phi_y.csv / profile.csv and summary values,
// byte for byte, as the run that was never stopped. Cases: three RBCs in SAOS with viscosity
// contrast (the indicator and tau field rebuilt from the saved positions, the force field of the
// last spread restored for the velocity), and the cell-free Stokes layer (profile.csv and the
// wall-stress fit). Bad resumes are refused with rbc::InputError.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "core/io/binary_io.hpp"
#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "reference/cell_system.hpp"
#include "reference/lbm_solver.hpp"
#include "verification/coupling/coupled_scenes.hpp"

namespace fs = std::filesystem;
using namespace rbc;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// summary.json from "stages" on: everything but the wall times (and resumed_from_step).
// From "stages" on, without the provenance block (its start time is the invocation's).
std::string summary_values(const fs::path& dir) {
  const std::string js = slurp(dir / "summary.json");
  const auto at = js.find("\"stages\""), prov = js.find(",\"provenance\":");
  if (at == std::string::npos) return std::string();
  return prov == std::string::npos ? js.substr(at) : js.substr(at, prov - at);
}

run::RunResult run_in(const scene::Scene& s, const fs::path& dir, bool resume, long long stop_after = 0) {
  const auto u = derive_units(s);
  reference::LbmSolver solver(u.grid, u.tau0);
  std::unique_ptr<reference::CellSystem> cells;
  if (s.has_cells()) cells = std::make_unique<reference::CellSystem>(s, u);
  run::initialise_at_rest(solver);
  run::RunOptions opt{dir.string(), 1, false};
  opt.resume = resume;
  opt.stop_after_steps = stop_after;
  return run::run_scene(s, u, solver, opt, cells.get());
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rbcrheo_ckpt_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Uninterrupted run A; run B checkpoints every `every` strain and is stopped at step `stop`
// (past its last checkpoint), then resumed on new solver objects.
void expect_resume_identical(const scene::Scene& plain, const scene::Scene& ckpt, long long stop,
                             const std::string& name, const std::vector<std::string>& files) {
  const fs::path a = fresh(name + "_a"), b = fresh(name + "_b");
  run_in(plain, a, false);
  const auto stopped = run_in(ckpt, b, false, stop);
  ASSERT_TRUE(stopped.stopped);
  ASSERT_TRUE(fs::exists(b / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(b / "summary.json"));  // as if killed
  const std::string rows_at_stop = slurp(b / "timeseries.csv");
  const auto resumed = run_in(ckpt, b, true);
  EXPECT_GT(resumed.resumed_from_step, 0);
  EXPECT_LT(resumed.resumed_from_step, stop);  // from a checkpoint before the stop: rows were dropped
  EXPECT_EQ(slurp(a / "timeseries.csv").compare(0, rows_at_stop.size(), rows_at_stop), 0);  // same rows so far
  for (const auto& f : files) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << name << ": " << f << " differs after resume";
  }
  EXPECT_FALSE(summary_values(a).empty());
  EXPECT_EQ(summary_values(a), summary_values(b)) << name << ": summary.json values differ after resume";
  EXPECT_NE(slurp(b / "summary.json").find("\"resumed_from_step\":"), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace

// Three RBCs, lambda = 5, 2 periods of f_in = 0.5 (1,920 steps at 480 per strain unit);
// checkpoints every 0.5 strain (240 steps), stopped at step 700, resumed from step 480.
TEST(Checkpoint, ThreeCellsResumeBitForBit) {
  std::vector<std::string> sets = test::kThreeCells;
  sets.push_back("shear.t_end=4");
  const auto plain = scene::load_scene_text(test::kSmallRbcSaos, "ckpt", sets);
  sets.push_back("output.checkpoint_interval=0.5");
  const auto ckpt = scene::load_scene_text(test::kSmallRbcSaos, "ckpt", sets);
  expect_resume_identical(plain, ckpt, 700, "cells", {"timeseries.csv", "phi_y.csv"});
}

// The same with cells.update_every = 7 at Ca0 = 0.4 (Sigma 28 per update; core/run/cell_update_cycle.hpp):
// the checkpoints at steps 240 and 480 fall inside cycles (neither a multiple of 7 nor a sample
// step), and the resumed run goes on from the cycle's first step and its force field, as the
// uninterrupted run does; checkpoints do not end a cycle, so the plain run needs none.
TEST(Checkpoint, ThreeCellsMidUpdateCycleResumeBitForBit) {
  std::vector<std::string> sets = test::kThreeCells;
  for (const char* k : {"shear.t_end=4", "cells.Ca0=0.4", "cells.update_every=7", "shear.samples_per_period=25"})
    sets.push_back(k);
  const auto plain = scene::load_scene_text(test::kSmallRbcSaos, "ckpt7", sets);
  sets.push_back("output.checkpoint_interval=0.5");
  const auto ckpt = scene::load_scene_text(test::kSmallRbcSaos, "ckpt7", sets);
  expect_resume_identical(plain, ckpt, 700, "cells_k7", {"timeseries.csv", "phi_y.csv"});
}

// Cell-free Stokes layer: 4 periods of f_in = 0.5 at a0 = 4 (3,840 steps), a checkpoint every
// strain unit (480 steps) and a VTK snapshot at the end; stopped at step 3,000, resumed from 2,880.
TEST(Checkpoint, CellFreeResumeBitForBit) {
  const std::vector<std::string> base = {"cells.count=0", "shear.t_end=8", "output.vtk=true"};
  const auto plain = scene::load_scene_text(test::kSmallRbcSaos, "ckpt", base);
  auto sets = base;
  sets.push_back("output.checkpoint_interval=1");
  const auto ckpt = scene::load_scene_text(test::kSmallRbcSaos, "ckpt", sets);
  expect_resume_identical(plain, ckpt, 3000, "free", {"timeseries.csv", "profile.csv", "fields.pvd", "fields_000000.vti"});
}

TEST(Checkpoint, BadResumesAreRefused) {
  const auto s = scene::load_scene_text(test::kSmallRbcSaos, "ckpt", {"output.checkpoint_interval=0.1"});
  const fs::path d = fresh("bad");
  run_in(s, d, false);
  ASSERT_TRUE(fs::exists(d / "checkpoint.bin"));
  // Another scene than the checkpoint's.
  const auto other = scene::load_scene_text(test::kSmallRbcSaos, "ckpt", {"output.checkpoint_interval=0.1",
                                                                         "cells.Ca0=0.06"});
  try {
    run_in(other, d, true);
    ADD_FAILURE() << "resumed another scene";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another scene"), std::string::npos) << e.what();
  }
  // No checkpoint at all (neither the last nor the one before, core/run/checkpoint.hpp).
  fs::remove(d / "checkpoint.bin");
  fs::remove(d / "checkpoint.prev.bin");
  try {
    run_in(s, d, true);
    ADD_FAILURE() << "resumed without a checkpoint";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint_interval"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

// The force field saved in a checkpoint serves only the velocity of the current time: the first
// spread after a resume must not keep any of it. A checkpoint whose field is 1e-3 at every node
// (where the real one is zero away from the cells) is restored; one step later the populations
// equal those of the run that never stopped, bit for bit. It holds because a fresh spreader's
// first call clears the whole field (ForceSpreader, no previous call); one that cleared only its
// own nodes would leave 1e-3 on every other node. The GPU resets its spreaders likewise
// (DeviceCellSystem::restore_state sets clear_all).
TEST(Checkpoint, RestoredForceFieldIsNotSpreadAgain) {
  const auto s = scene::load_scene_text(test::kSmallRbcSaos, "ckpt", {});
  const auto u = derive_units(s);
  const WallSpeeds walls{};
  reference::LbmSolver fa(u.grid, u.tau0), fb(u.grid, u.tau0);
  run::initialise_at_rest(fa);
  reference::CellSystem ca(s, u), cb(s, u);
  ca.start(fa);
  ca.spread_forces(fa);
  fa.step(walls);
  ca.advect(fa, walls);
  ca.update_viscosity(fa);
  // State between steps 1 and 2, with a dirty force field.
  std::stringstream ss;
  io::write_vector(ss, ca.nodes());
  io::write_vector(ss, ca.nodes());  // indicator positions: rebuilt from these
  io::write_pod(ss, 1.0);
  io::write_vector(ss, std::vector<double>(3 * u.grid.nodes(), 1e-3));
  std::vector<double> f;
  fa.get_populations(f);
  fb.set_populations(f);
  cb.restore_state(fb, ss);
  ca.spread_forces(fa);
  cb.spread_forces(fb);
  fa.step(walls);
  fb.step(walls);
  std::vector<double> ga, gb;
  fa.get_populations(ga);
  fb.get_populations(gb);
  EXPECT_TRUE(ga == gb) << "the restored force field leaked into the next step";
}
