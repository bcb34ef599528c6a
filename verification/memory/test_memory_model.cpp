// The memory model of docs/memory.md against the arrays it lists (core/memory/memory_model.cpp):
// bytes per lattice node of each backend and phase, what cells, the tau field and the edge arrays
// add, that BGK and TRT allocate alike, and the device's H100 figures (docs/gpu-performance.md, "Memory").
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/memory/memory_model.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"

using namespace rbc;
using memory::MemoryCounts;

namespace {

// A lattice alone, without the bins and the cells' lists, so that the bytes per node are the
// arrays' only.
MemoryCounts lattice(double nodes) {
  MemoryCounts c;
  c.lattice_nodes = nodes;
  return c;
}

MemoryCounts with_cells(double nodes, bool contrast) {
  MemoryCounts c = lattice(nodes);
  c.cells = 1;
  c.nodes_per_cell = 1;  // one membrane node: its bytes are small beside a million lattice nodes
  c.viscosity_contrast = contrast;
  return c;
}

constexpr double kN = 1e6;  // lattice nodes of the counts above

const memory::MemoryPhase& phase(const memory::MemoryEstimate& e, const std::string& name) {
  for (const auto& p : e.phases)
    if (p.name == name) return p;
  throw std::runtime_error("no phase " + name);
}

}  // namespace

// Cell-free: both CPU solvers hold f* and f*_next (2 x 19 doubles = 304 B) in every phase, the
// rest state filled in place (fill_rest_populations), so the time loop with its two file buffers
// is the peak; the GPU's host 336 B (rho, u, the equilibrium, its storage copy). Counted by hand
// from the arrays, exactly.
TEST(MemoryModel, CellFreeBytesPerNodeAreTheArraysOfEachBackend) {
  for (const char* backend : {"cpu", "reference"}) {
    const auto e = memory::host_memory_estimate(lattice(kN), backend);
    EXPECT_DOUBLE_EQ(e.per_node, 2 * 19 * 8.0) << backend;
    EXPECT_EQ(e.phase, "time loop") << backend;
    EXPECT_DOUBLE_EQ(phase(e, "solver set-up").per_node, 2 * 19 * 8.0) << backend;
    EXPECT_DOUBLE_EQ(phase(e, "initial state").per_node, 2 * 19 * 8.0) << backend;
  }
  const auto cpu = memory::host_memory_estimate(lattice(kN), "cpu");
  const auto gpu = memory::host_memory_estimate(lattice(kN), "gpu");
  EXPECT_DOUBLE_EQ(gpu.per_node, (4 + 19 + 19) * 8.0);
  EXPECT_DOUBLE_EQ(cpu.total, cpu.per_node * kN + cpu.fixed);
  EXPECT_GT(cpu.program, 0.0);
  EXPECT_LE(cpu.program, cpu.fixed);
}

// With cells the time loop holds per node: the solver's F, rho, u (56 B) and the cell stages' rho,
// u, field (56 B), the indicator (9 B) and the spreading (gather 8 B; scatter 25 B), and with
// lambda != 1 the two tau fields (16 B): 304 + 112 + 9 + 8 + 16 = 449 B (cpu), 466 B (reference).
// The initial state holds f*, f*_next and the indicator (304 + 9 B): the time loop is the peak.
TEST(MemoryModel, CellsAddTheirFieldsInTheTimeLoop) {
  for (const char* backend : {"cpu", "reference"}) {
    const double spreading = std::string(backend) == "cpu" ? 8 : 25;
    const auto contrast = memory::host_memory_estimate(with_cells(kN, true), backend);
    EXPECT_DOUBLE_EQ(phase(contrast, "time loop").per_node, 304 + 112 + 9 + spreading + 16) << backend;
    EXPECT_DOUBLE_EQ(phase(contrast, "initial state").per_node, 304 + 9) << backend;
    EXPECT_EQ(contrast.phase, "time loop") << backend;
    EXPECT_DOUBLE_EQ(contrast.per_node, 304 + 112 + 9 + spreading + 16) << backend;
    const auto uniform = memory::host_memory_estimate(with_cells(kN, false), backend);
    EXPECT_DOUBLE_EQ(phase(uniform, "time loop").per_node, 304 + 112 + 9 + spreading) << backend;
  }
}

// Each membrane node: X and four more vectors (120 B) on the reference; the gather's stencil
// lists add 64 x (16 + 8 + 8) + 8 = 2,056 B; each element 112 B, each edge 112 B when kb > 0
// (reference/membrane_forces.hpp).
TEST(MemoryModel, MembraneBytesPerNodeElementAndEdge) {
  MemoryCounts c = with_cells(1.0, false);  // one lattice node: the membrane's bytes dominate
  c.cells = 1000;
  c.nodes_per_cell = 642;
  c.elements_per_cell = 1280;
  c.edges_per_cell = 1920;
  const auto bare = memory::host_memory_estimate(c, "reference");
  c.bending = true;
  const auto bent = memory::host_memory_estimate(c, "reference");
  EXPECT_DOUBLE_EQ(bare.per_marker * c.markers(), c.markers() * 120 + c.cells * 1280 * 112.0);
  EXPECT_DOUBLE_EQ((bent.per_marker - bare.per_marker) * c.markers(), c.cells * 1920 * 112.0);
  const auto gather = memory::host_memory_estimate(c, "cpu");
  EXPECT_DOUBLE_EQ(gather.per_marker - bent.per_marker, 2056.0);
}

// BGK and TRT allocate the same arrays (the collision is a setting, not a field).
TEST(MemoryModel, BgkAndTrtNeedTheSameMemory) {
  const auto bgk = scene::load_scene_text("[domain]\na0_nodes = 4\n", "bgk");
  const auto trt = scene::load_scene_text("[domain]\na0_nodes = 4\n[fluid]\ncollision = \"trt\"\n", "trt");
  for (const char* backend : {"cpu", "reference", "gpu"})
    EXPECT_DOUBLE_EQ(memory::host_memory_estimate(bgk, derive_units(bgk), backend).total,
                     memory::host_memory_estimate(trt, derive_units(trt), backend).total);
  EXPECT_DOUBLE_EQ(memory::device_memory_estimate(bgk, derive_units(bgk)).total,
                   memory::device_memory_estimate(trt, derive_units(trt)).total);
}

// cells.retraction > 0 adds the coupling points Y and their update (48 B per membrane node on every
// backend) and, on the host, the nodal normals computed for them: areas and normals (32 B per
// node) and element area vectors (24 B per element; core/memory/memory_model.cpp).
TEST(MemoryModel, RetractionAddsTheCouplingPoints) {
  const std::string cells = "[domain]\na0_nodes = 8\n[cells]\ncount = 3\nmesh_level = 3\n";
  const auto at_X = scene::load_scene_text(cells, "at_X");
  const auto at_Y = scene::load_scene_text(cells + "retraction = 0.5\n", "at_Y");
  const memory::MemoryCounts c = memory::memory_counts(at_Y, derive_units(at_Y));
  ASSERT_TRUE(c.retraction);
  EXPECT_FALSE(memory::memory_counts(at_X, derive_units(at_X)).retraction);
  const double M = c.markers(), E = 3.0 * c.elements_per_cell;
  for (const char* backend : {"cpu", "reference"})
    EXPECT_DOUBLE_EQ(memory::host_memory_estimate(at_Y, derive_units(at_Y), backend).total -
                         memory::host_memory_estimate(at_X, derive_units(at_X), backend).total,
                     80.0 * M + 24.0 * E)
        << backend;
  EXPECT_DOUBLE_EQ(memory::device_memory_estimate(at_Y, derive_units(at_Y)).total -
                       memory::device_memory_estimate(at_X, derive_units(at_X)).total,
                   48.0 * M);
}

// The device keeps the bytes cudaMemGetInfo measured on an H100 (docs/gpu-performance.md, "Memory"): 304.6 B
// per lattice node cell-free (152.6 with FP32 storage: 19 x 2 x 4 + 0.6); the paper's phi = 0.41
// scene (877 thin RBCs at a0 = 16) the measured 4.80 GB, to 3 digits. `rbcrheo info` prints it.
TEST(MemoryModel, DeviceEstimateKeepsTheH100Figures) {
  const auto free = scene::load_scene_text("[domain]\na0_nodes = 4\nH = 4.0\nLx = 4.0\nLz = 4.0\n", "free");
  const auto fu = derive_units(free);
  EXPECT_DOUBLE_EQ(memory::device_memory_estimate(free, fu).total, 304.6 * 16 * 16 * 16);
  const auto fp32 = scene::load_scene_text(
      "[domain]\na0_nodes = 4\nH = 4.0\nLx = 4.0\nLz = 4.0\n[gpu]\nprecision = \"fp32\"\n", "fp32");
  EXPECT_DOUBLE_EQ(memory::device_memory_estimate(fp32, derive_units(fp32)).per_node, 152.6);
  // bench_gpu_coupled's scene at 6477420: 672 classical RBCs at phi = 0.41, 4.69 GB measured
  // (data/gpu_runs/2026-12-21_6477420_h100_bench_gpu_coupled.log)
  const auto dense = scene::load_scene_text(
      "[domain]\na0_nodes = 16\nH = 10.0\nLx = 16.0\nLz = 16.0\n[cells]\nphi = 0.41\nmesh_level = 4\nlambda = 5.0\n",
      "dense");
  const auto du = derive_units(dense);
  EXPECT_NEAR(memory::device_memory_estimate(dense, du).total * 1e-9, 4.69, 0.005);
  const std::string rows = memory::describe_memory(dense, du, "cpu");
  const auto at = rows.find("GPU memory estimate [GB]");
  ASSERT_NE(at, std::string::npos) << rows;
  EXPECT_NEAR(std::strtod(rows.c_str() + at + 24, nullptr), 4.69, 0.005) << rows;
  const auto host = rows.find("host memory estimate [GB]");
  ASSERT_NE(host, std::string::npos) << rows;
  const double printed = std::strtod(rows.c_str() + host + 25, nullptr);  // 6 significant digits
  const double h = memory::host_memory_estimate(dense, du, "cpu").total * 1e-9;
  EXPECT_NEAR(printed, h, 5e-6 * h) << rows;
}
