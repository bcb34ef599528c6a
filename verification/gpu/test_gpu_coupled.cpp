// Whole coupled runs on both backends: the single-capsule Taylor-deformation
// scene and a single-RBC SAOS scene (viscosity contrast, bending, oscillating walls; BGK and TRT) through the
// run contract, at least 2,000 steps each, with each of the three GPU spreadings (gpu.spreading:
// all add in fixed point). Verification build: timeseries.csv and phi_y.csv identical byte for byte to the
// reference's. Fast build: the largest relative difference of taylor_D and mu_sp is printed and
// bounded, and the three spreadings give one timeseries.csv byte for byte.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

// Capsule: capsule_shear.toml at a0 = 4, level 2 (480 steps per unit strain): 2,016 steps.
const char* kCapsule = R"(
[domain]
a0_nodes = 4
H = 8.0
Lx = 6.0
Lz = 8.0
[shear]
mode = "steady"
t_end = 4.2
sample_interval = 0.05
[cells]
count = 1
shape = "sphere"
mesh_level = 2
law = "neo-hookean"
Ca0 = 0.1
lambda = 1.0
kb = 0.0
[output]
vtk = false
)";

// RBC in SAOS at the paper's cell parameters (verification/coupling/coupled_scenes.hpp), run for
// 2,016 steps.
const char* kRbc = test::kSmallRbcSaos;
const std::vector<std::string> kRbcLong = {"shear.t_end=4.2", "shear.samples_per_period=40"};

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct Run {
  std::string csv, phi;  // timeseries.csv, phi_y.csv
  long long steps;
};

Run run(const char* text, const std::vector<std::string>& sets, bool gpu, const std::string& dir, bool resume = false,
        long long stop_after = 0) {
  const auto s = scene::load_scene_text(text, "coupled", sets);
  const auto u = derive_units(s);
  test::CoupledBackend b = test::make_coupled_backend(gpu, s, u);
  run::RunOptions opt{dir, omp_get_max_threads(), false};
  opt.resume = resume;
  opt.stop_after_steps = stop_after;
  const run::RunResult r = run::run_scene(s, u, *b.solver, opt, b.cells.get());
  auto slurp = [&](const char* f) {
    std::ifstream in(dir + "/" + f);
    std::stringstream b;
    b << in.rdbuf();
    return b.str();
  };
  return {slurp("timeseries.csv"), slurp("phi_y.csv"), r.steps};
}

std::vector<std::vector<double>> parse(const std::string& csv) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) v.push_back(std::stod(cell));
    rows.push_back(v);
  }
  return rows;
}

// Columns taylor_D (6) and mu_sp (3): max |a - b| relative to each column's largest |b|.
void max_rel_differences(const std::string& csv_a, const std::string& csv_b, double& dD, double& dmu) {
  const auto a = parse(csv_a), b = parse(csv_b);
  ASSERT_EQ(a.size(), b.size());
  double maxD = 0, maxmu = 0;
  dD = dmu = 0;
  for (std::size_t r = 0; r < a.size(); ++r) {
    dD = std::max(dD, std::fabs(a[r][6] - b[r][6]));
    dmu = std::max(dmu, std::fabs(a[r][3] - b[r][3]));
    maxD = std::max(maxD, std::fabs(b[r][6]));
    maxmu = std::max(maxmu, std::fabs(b[r][3]));
  }
  dD /= maxD;
  dmu /= maxmu;
}

void compare_runs(const char* text, const std::string& name, const std::vector<std::string>& sets = {}) {
  const std::string base = testing::TempDir() + "gpu_coupled_" + name;
  const Run ref = run(text, sets, false, base + "_ref");
  ASSERT_GE(ref.steps, 2000) << name;
  std::string first_gpu;
  // The spreading through the scene key gpu.spreading (docs/scenes.md), as `rbcrheo run --set` would.
  for (const std::string spreading : {"gather", "atomic", "tiled"}) {
    const Run dev = run(text, sets + std::vector<std::string>{"gpu.spreading=" + spreading}, true,
                        base + "_gpu_" + spreading);
    ASSERT_EQ(ref.steps, dev.steps) << name;
    if (kExact) {
      EXPECT_EQ(dev.csv, ref.csv) << name << ", " << spreading << ": GPU and reference time series differ";
      // phi_y.csv: the host profile of core/cells/wall_layer.hpp over identical node positions.
      EXPECT_FALSE(ref.phi.empty()) << name;
      EXPECT_EQ(dev.phi, ref.phi) << name << ", " << spreading << ": GPU and reference phi_y.csv differ";
      std::printf("[coupled, verification build] %s, %s spreading: %lld steps, timeseries.csv identical: %s\n",
                  name.c_str(), spreading.c_str(), ref.steps, dev.csv == ref.csv ? "yes" : "NO");
      continue;
    }
    double dD, dmu;
    max_rel_differences(dev.csv, ref.csv, dD, dmu);
    std::printf("[coupled, fast build] %s, %s spreading: %lld steps, max rel difference taylor_D %.3e, mu_sp %.3e\n",
                name.c_str(), spreading.c_str(), ref.steps, dD, dmu);
    // FMA contraction changes each rounding by <= 0.5 ulp; the coupled dynamics is dissipative
    // and smooth over these 2,000 steps, so differences stay near 1e-13; 1e-8 is far below the
    // discretisation error of D (several percent at a0 = 4, docs/accuracy.md).
    EXPECT_LE(dD, 1e-8) << spreading;
    EXPECT_LE(dmu, 1e-8) << spreading;
    // The three spreadings run the same device arithmetic and exact integer sums.
    if (first_gpu.empty()) first_gpu = dev.csv;
    else EXPECT_EQ(dev.csv, first_gpu) << name << ": " << spreading << " differs from gather on the GPU";
  }
}

}  // namespace

TEST(GpuCoupled, CapsuleTaylorSceneTimeSeriesAgree) {
  RBC_REQUIRE_GPU();
  compare_runs(kCapsule, "capsule");
}

TEST(GpuCoupled, RbcSaosSceneTimeSeriesAgree) {
  RBC_REQUIRE_GPU();
  compare_runs(kRbc, "rbc_saos", kRbcLong);
}

// TRT (fluid.collision = "trt") with the RBC's viscosity contrast: tau+ per node, Lambda fixed.
TEST(GpuCoupled, RbcSaosSceneWithTrtTimeSeriesAgree) {
  RBC_REQUIRE_GPU();
  compare_runs(kRbc, "rbc_saos_trt", kRbcLong + std::vector<std::string>{"fluid.collision=trt"});
}

// output.stresslet_split: the membrane term of mu_sp comes from the same summarize at lambda = 1
// (CellStepper::membrane_mu_sp), so its two columns agree as mu_sp does.
TEST(GpuCoupled, RbcSaosSceneWithStressletSplitTimeSeriesAgree) {
  RBC_REQUIRE_GPU();
  compare_runs(kRbc, "rbc_saos_split", kRbcLong + std::vector<std::string>{"output.stresslet_split=true"});
}

// Peskin's 4-point kernel (cells.delta_kernel = "peskin4", core/ibm/delta_kernel.hpp): the same
// weights on both backends, in interpolation, node update, every spreading and the wall forces.
TEST(GpuCoupled, RbcSaosSceneWithPeskinKernelTimeSeriesAgree) {
  RBC_REQUIRE_GPU();
  compare_runs(kRbc, "rbc_saos_peskin4", kRbcLong + std::vector<std::string>{"cells.delta_kernel=peskin4"});
}

// Roma's 3-point kernel (cells.delta_kernel = "roma3"): its weights, and the fixed-point scale's
// larger bound (max_weight 2/3, core/ibm/delta_kernel.hpp), which the device's scale must share.
// Skalak C = 10: the small RBC's C = 100 gives a coupling number of 5.4, beyond the 1.85 this
// kernel is stable at (docs/stability.md), and both backends diverge; C = 10 gives 0.57.
TEST(GpuCoupled, RbcSaosSceneWithRomaKernelTimeSeriesAgree) {
  RBC_REQUIRE_GPU();
  compare_runs(kRbc, "rbc_saos_roma3", kRbcLong + std::vector<std::string>{"cells.delta_kernel=roma3", "cells.C=10"});
}

// Retracted coupling points (cells.retraction, core/ibm/coupling_point.hpp): the normals, the
// spreading and interpolation at Y, the node carried by its point's move, and the stresslet's arm
// at Y, with the viscosity contrast's indicator on X.
TEST(GpuCoupled, RbcSaosSceneWithRetractionTimeSeriesAgree) {
  RBC_REQUIRE_GPU();
  compare_runs(kRbc, "rbc_saos_retraction", kRbcLong + std::vector<std::string>{"cells.retraction=0.5"});
}

// gpu.precision = "fp32" (core/lbm/population_storage.hpp) against the FP64 reference: the cost
// in accuracy of storing f_i - w_i as floats, on the capsule's D and the RBC's mu_sp. Bound: a
// stored deviation keeps 2^-24 = 6e-8 of itself; over these 2,016 steps such roundings add up
// like a random walk (sqrt(2016) = 45, 2.7e-6), so 1e-5 of each column's largest value. Either
// build: the FP32 rounding is far above FMA's. "fp32-arithmetic" (decision 56) is held to the
// same bound: its float collision adds about ten roundings of the deviation a step
// (ShiftedBgk.FloatKeepsTheDigitsOfTheDeviation), 2.7e-5 by the same walk at worst, and D and
// mu_sp are means over the membrane that average the nodes' roundings down.
namespace {
void fp32_storage_cost(const char* text, const std::string& name, const std::vector<std::string>& sets,
                       const std::string& precision = "fp32") {
  const std::string base = testing::TempDir() + "gpu_coupled_" + precision + "_" + name;
  const Run ref = run(text, sets, false, base + "_ref");
  const Run dev = run(text, sets + std::vector<std::string>{"gpu.precision=" + precision}, true, base + "_gpu");
  ASSERT_EQ(ref.steps, dev.steps) << name;
  double dD, dmu;
  max_rel_differences(dev.csv, ref.csv, dD, dmu);
  std::printf("[coupled, %s] %s, gpu.precision %s against the FP64 reference: %lld steps, max rel difference "
              "taylor_D %.3e, mu_sp %.3e\n", gpu::build_policy().c_str(), name.c_str(), precision.c_str(), ref.steps,
              dD, dmu);
  EXPECT_GT(dD + dmu, 0.0) << name << ": " << precision << " gave the FP64 bits (was it used?)";
  EXPECT_LE(dD, 1e-5) << name << ", " << precision;
  EXPECT_LE(dmu, 1e-5) << name << ", " << precision;
}
}  // namespace

TEST(GpuCoupled, Fp32StorageCostsLessThan1e5OfDAndMuSp) {
  RBC_REQUIRE_GPU();
  fp32_storage_cost(kCapsule, "capsule", {});
  fp32_storage_cost(kRbc, "rbc_saos", kRbcLong);
}

TEST(GpuCoupled, Fp32ArithmeticCostsLessThan1e5OfDAndMuSp) {
  RBC_REQUIRE_GPU();
  fp32_storage_cost(kCapsule, "capsule", {}, "fp32-arithmetic");
  fp32_storage_cost(kRbc, "rbc_saos", kRbcLong, "fp32-arithmetic");
}

// cells.update_every = 3 at Ca0 = 0.4 (core/run/cell_update_cycle.hpp): the cycle is the driver's,
// so both backends spread, hold and move by the same cycles; the node update's dt = L.
TEST(GpuCoupled, RbcSaosSceneWithUpdateEveryTimeSeriesAgree) {
  RBC_REQUIRE_GPU();
  compare_runs(kRbc, "rbc_saos_every3", kRbcLong + std::vector<std::string>{"cells.update_every=3", "cells.Ca0=0.4"});
}

TEST(GpuCoupled, ThreeRbcsTimeSeriesAgree) {
  RBC_REQUIRE_GPU();
  // Three cells side by side in x, 2 dx apart (an odd count; several-cell placement, indicator
  // batches and per-cell sums over several cells in one whole run).
  compare_runs(kRbc, "three_rbcs", kRbcLong + test::kThreeCells);
}

// Checkpoints cross the backends (core/run/checkpoint.hpp): three RBCs (lambda = 5) checkpointed
// every 0.5 strain on one backend, stopped at step 1,000 and resumed on the other from step 960.
// Verification build: the resumed timeseries.csv and phi_y.csv are the uninterrupted reference's,
// byte for byte (the GPU saves and restores the same records); fast build: within the 1e-8 of
// the whole-run comparison above.
namespace {
void resume_across_backends() {
  const std::vector<std::string> sets = kRbcLong + test::kThreeCells;
  const std::string base = testing::TempDir() + "gpu_ckpt_";
  const Run ref = run(kRbc, sets, false, base + "ref");
  const auto with_ckpt = sets + std::vector<std::string>{"output.checkpoint_interval=0.5"};
  for (const bool first_on_gpu : {false, true}) {
    const std::string dir = base + (first_on_gpu ? "gpu_then_ref" : "ref_then_gpu");
    std::filesystem::remove_all(dir);
    run(kRbc, with_ckpt, first_on_gpu, dir, false, 1000);
    const Run resumed = run(kRbc, with_ckpt, !first_on_gpu, dir, true);
    ASSERT_EQ(resumed.steps, ref.steps);
    if (kExact) {
      EXPECT_EQ(resumed.csv, ref.csv) << dir << ": resumed time series differs from the uninterrupted run";
      EXPECT_EQ(resumed.phi, ref.phi) << dir;
    } else {
      double dD, dmu;
      max_rel_differences(resumed.csv, ref.csv, dD, dmu);
      EXPECT_LE(dD, 1e-8) << dir;
      EXPECT_LE(dmu, 1e-8) << dir;
    }
    std::printf("[coupled, %s build] checkpoint %s: resumed at step 960, timeseries.csv identical to the "
                "uninterrupted reference: %s\n",
                kExact ? "verification" : "fast", first_on_gpu ? "GPU -> reference" : "reference -> GPU",
                resumed.csv == ref.csv ? "yes" : "no");
  }
}
}  // namespace

TEST(GpuCoupled, CheckpointsResumeOnTheOtherBackend) {
  RBC_REQUIRE_GPU();
  resume_across_backends();
}
