// Coupled-step throughput on the GPU: the paper's box (16 x 10 x 16 a0
// at 16 nodes per radius = 256 x 160 x 256) with RBCs on a regular arrangement at phi = 0.41.
//   usage: bench_gpu_coupled [section.key=value ...]     (overrides of the scene below)
// Printed: the time per coupled step and its breakdown by stage (CUDA events, medians after
// warm-up), the fluid-only step and a copy kernel in the same process, IBM throughput in
// markers/s and elastic throughput in elements/s with their byte models, and the device memory
// per lattice node and per membrane node measured with cudaMemGetInfo.
//
// Byte models (minimum DRAM/L2 traffic per item and call; FP64):
//   fluid step: 2*19*8 = 304 B/node (FP64 storage; 2*19*4 = 152 with gpu.precision fp32 or
//     fp32-arithmetic), and with force, tau and u 24 + 8 + 24 more: 360 (208) B/node
//   membrane (one fused pass over the nodes, gpu_membrane membrane_node_forces), L1/L2 reads per
//     incidence: element 3 positions 72 + triangle 12 + reference (A0, Dm^-1) 40 = 124 B (3 per
//     element), edge 4 positions 96 + stencil 16 + cos/sin theta0 16 = 128 B (4 per edge), CSR
//     entry 4 B; per node CSR offsets 16 B and the force 24 B written. DRAM minimum: 48 B per node.
//   spreading (sorted gather), per marker: 64 contributions written (key 4, D 8) 768 B (the slot
//     values are a persistent identity), radix sort of 64 (key, value) pairs (8 B) over
//     ceil(bits/8) passes, read + write, the gather reading 64 (slot 4, D 8) 768 B; field writes
//     per touched node (24 B) not counted
//   spreading (atomic), per marker: 64 x 3 read-modify-writes of 8 B = 1536 B
//   node update, per marker and stage: 64 x 3 velocity reads 1536 B (RK4: 4 stages)
#include <cuda_runtime.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include "core/build_info.hpp"
#include "benchmarks/gpu_timing.cuh"
#include "core/run/cell_update_cycle.hpp"
#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "gpu/device_cell_system.hpp"
#include "gpu/gpu_ibm.hpp"
#include "gpu/gpu_lbm_solver.hpp"

using namespace rbc;

namespace {

constexpr int kWarm = 5, kRepeats = 7, kSteps = 10;

const char* kScene = R"(name = "throughput_phi041"
[domain]
a0_nodes = 16
H = 10.0
Lx = 16.0
Lz = 16.0
[fluid]
Re = 0.2
tau0 = 1.0
[shear]
mode = "oscillatory"
f_in = 1.0
t_end = 1.0
[cells]
phi = 0.41
shape = "rbc"
mesh_level = 4
law = "skalak"
C = 100.0
lambda = 5.0
[output]
vtk = false
)";

double free_bytes() {
  std::size_t f = 0, t = 0;
  RBC_CUDA_CHECK(cudaDeviceSynchronize());
  RBC_CUDA_CHECK(cudaMemGetInfo(&f, &t));
  return static_cast<double>(f);
}

// The driver's order (core/run/run_driver.cpp), with its cell update cycle: cells.update_every = k
// spreads once per k steps and moves the nodes by k (core/run/cell_update_cycle.hpp); k = 1 is
// every step.
struct Coupled {
  FluidSolver& fluid;
  gpu::DeviceCellSystem& cells;
  WallSpeeds walls{0.01, -0.01};
  run::CellUpdateCycle cycle{1, 0};
  long long n = 0;
  void step() {
    if (cycle.begins_at(n)) cells.spread_forces(fluid);
    fluid.step(walls);
    if (cycle.ends_after(n, false)) {
      cells.advect(fluid, walls, cycle.close_after(n));
      cells.update_viscosity(fluid);
    }
    ++n;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string why;
  if (!gpu::device_available(&why)) {
    std::printf("bench_gpu_coupled: skipped, %s\n", why.c_str());
    return 0;
  }
  std::vector<std::string> sets(argv + 1, argv + argc);
  const scene::Scene s = scene::load_scene_text(kScene, "bench_gpu_coupled", sets);
  const LatticeUnits u = derive_units(s);
  const Grid& g = u.grid;
  const double N = static_cast<double>(g.nodes());

  const double mem0 = free_bytes();
  auto fluid = gpu::make_lbm_solver(g, u.tau0, gpu::storage_for_precision(s.precision));
  run::initialise_at_rest(*fluid);
  const double mem_lbm = free_bytes();
  const WallSpeeds walls{0.01, -0.01};
  // Fluid-only step (no force, uniform tau) and the copy kernel, same footprint.
  const double ms_copy = bench::time_copy16(static_cast<std::size_t>(2.0 * 19 * 8 * N), kSteps, kWarm, kRepeats);
  const double copy_gbs = 2.0 * 19 * 8 * N / (ms_copy * 1e-3) * 1e-9;
  const double ms_fluid = bench::time_events([&](int k) { for (int r = 0; r < k; ++r) fluid->step(walls); },
                                             kSteps, kWarm, kRepeats);
  {  // the coupled fluid's per-node fields: force, tau, velocity (allocated by the cell stages anyway)
    gpu::DeviceFluid* df = gpu::device_fluid(*fluid);
    df->device_force_field();
    if (s.lambda != 1.0) df->device_tau_field();
    fluid->expect_macroscopic_every_step(true);
    df->device_velocity();
  }
  const double mem1 = free_bytes();
  gpu::DeviceCellSystem cells(s, u);
  const int M = cells.num_markers(), nc = cells.num_cells();
  const int nn = M / nc;
  Coupled c{*fluid, cells, walls};
  c.cycle = run::CellUpdateCycle(s.update_every, 0);


  // Coupled steps (the driver's order), gather spreading; then the breakdown with stage events.
  const auto t_start = std::chrono::steady_clock::now();
  cells.start(*fluid);
  const double s_start = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  // One spreading variant: the coupled step timed as a whole, then with events per stage.
  enum class Spreading { gather, atomic, tiled };
  std::vector<std::pair<std::string, std::vector<gpu::SpreadPhase>>> phases;  // per variant with phases
  auto measure = [&](Spreading v, const char* label = nullptr) {
    cells.set_atomic_spreading(v == Spreading::atomic);
    cells.set_tiled_spreading(v == Spreading::tiled);
    const double ms = bench::time_events([&](int k) { for (int r = 0; r < k; ++r) c.step(); }, kSteps, kWarm, kRepeats);
    cells.set_stage_timing(true);
    for (int r = 0; r < kSteps * kRepeats; ++r) c.step();
    const gpu::CellStageTimes t = cells.stage_times();
    cells.set_stage_timing(false);
    if (v != Spreading::atomic) {  // the spreader's own phases, over kSteps further steps
      cells.set_spreading_phase_timing(true);
      for (int r = 0; r < kSteps; ++r) c.step();
      phases.push_back({label ? label : (v == Spreading::tiled ? "tiles" : "sorted gather"),
                        cells.spreading_phase_times()});
      cells.set_spreading_phase_timing(false);
    }
    return std::pair<double, gpu::CellStageTimes>{ms, t};
  };
  // Tiles first: the memory per membrane node is that of the tiled run (the sorted gather's
  // buffers, measured after it, are reported on their own).
  const auto [ms_coupled_tiled, stl] = measure(Spreading::tiled);
  const double mem2 = free_bytes();
  const double ms_fluid_forced = bench::time_events([&](int k) { for (int r = 0; r < k; ++r) fluid->step(c.walls); },
                                                    kSteps, 1, kRepeats);
  const double K = static_cast<double>(stl.steps);
  // Same-process A/B of the tiles' benchmark switches against the default (same results;
  // docs/gpu-performance.md): each switched on alone. BENCH_COUPLED_NO_AB=1 leaves them out (shorter runs).
  using Map = gpu::TileScatterMapping;
  using Loads = gpu::GpuImmersedBoundary::VelocityLoads;
  struct Switch {
    std::string name;
    std::function<void(bool)> set;
    double ms = 0;
    gpu::CellStageTimes t{};
  };
  std::vector<Switch> switches = {
      {"64-bit shared accumulator",
       [&](bool on) { cells.set_shared_accumulator(on ? gpu::SharedAccumulator::u64 : gpu::SharedAccumulator::split32); }},
      {"warp-strided candidates", [&](bool on) { cells.set_scatter_mapping(on ? Map::strided_candidates : Map::candidates); }},
      {"per-entry lanes", [&](bool on) { cells.set_scatter_mapping(on ? Map::entries : Map::candidates); }},
      {"tiles of 16^3", [&](bool on) { cells.set_tile_edge(on ? 16 : 8); }},
      {"scatter at 64 registers", [&](bool on) { cells.set_scatter_mapping(on ? Map::candidates_capped : Map::candidates); }},
      {"node update at 4 blocks/SM", [&](bool on) { cells.set_node_update_blocks(on ? 4 : 1); }},
      {"node update at 8 blocks/SM", [&](bool on) { cells.set_node_update_blocks(on ? 8 : 1); }},
      {"node update, 16-byte loads", [&](bool on) { cells.set_velocity_loads(on ? Loads::pairs : Loads::scalar); }},
      {"16-byte loads at 4 blocks/SM", [&](bool on) {
         cells.set_velocity_loads(on ? Loads::pairs : Loads::scalar);
         cells.set_node_update_blocks(on ? 4 : 1);
       }},
      {"scatter in 16-bit digit sums", [&](bool on) {
         cells.set_shared_accumulator(on ? gpu::SharedAccumulator::digits16 : gpu::SharedAccumulator::split32);
       }},
      {"digit sums at 64 registers", [&](bool on) {
         cells.set_shared_accumulator(on ? gpu::SharedAccumulator::digits16 : gpu::SharedAccumulator::split32);
         cells.set_scatter_mapping(on ? Map::candidates_capped : Map::candidates);
       }},
      {"16-B loads, 4 blocks, scatter 64 reg", [&](bool on) {
         cells.set_velocity_loads(on ? Loads::pairs : Loads::scalar);
         cells.set_node_update_blocks(on ? 4 : 1);
         cells.set_scatter_mapping(on ? Map::candidates_capped : Map::candidates);
       }}};
  if (std::getenv("BENCH_COUPLED_NO_AB")) switches.clear();
  for (Switch& w : switches) {
    w.set(true);
    const std::string label = "tiles, " + w.name;
    std::tie(w.ms, w.t) = measure(Spreading::tiled, label.c_str());
    w.set(false);
  }
  const auto [ms_coupled, st] = measure(Spreading::gather);
  const double mem3 = free_bytes();
  const auto [ms_coupled_atomic, sa] = measure(Spreading::atomic);
  cells.set_tiled_spreading(true);
  const auto t_obs = std::chrono::steady_clock::now();
  const run::CellObservables obs = cells.observe(*fluid, c.walls);
  const double ms_obs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_obs).count();

  // Models.
  int bits = 1;
  while (bits < 32 && ((g.nodes() - 1) >> bits) != 0) ++bits;
  const double passes = std::ceil(bits / 8.0);
  // Per marker. The fixed-point scale (sorted gather and atomic paths): X twice, F, its bin
  // count (80 B); the tiles take it in their stencil pass (F, 24 B).
  // Sorted gather: keys and D written (768), radix passes over key + value (8 B each way), the
  // gather reads slot, D, F (768).  Atomic: 64 x 3 integer atomics (1536), the conversion's
  // atomicExch and field writes (2 x 1536), the clear of the previous stencils (1536).
  // Tiles: stencils (X 24, stencil 112, bin, rank, count 16, tile flags 8), placement 20; each
  // candidate (sorted index 4, stencil 112, F 24) is read by (11/8)^3 = 2.6 tiles; per lattice
  // node (N / M per marker): the bin scan reads and writes 8 B, the field is written (24 B; at
  // this phi nearly every tile is active).
  const double B_scale = 80, B_update = 4 * 1536;
  const double B_spread = B_scale + 768 + 64 * 8 * 2 * passes + 768, B_atomic = B_scale + 4 * 1536;
  const double B_tiled = 24 + 160 + 20 + 140 * std::pow(11.0 / 8.0, 3) + 32.0 * N / M;
  const double ne = static_cast<double>(nc) * (2 * nn - 4), nd = 1.5 * ne;  // closed triangulation
  const double B_membrane = 3 * ne * (124 + 4) + 4 * nd * (128 + 4) + static_cast<double>(M) * 40;
  const double per_node = (mem0 - mem1) / N, per_marker = (mem1 - mem2) / M, per_node_lbm = (mem0 - mem_lbm) / N;
  const double card = 80e9;
  const double markers_per_node = M / N;  // fixed phi and resolution
  const double max_nodes = 0.95 * card / (per_node + per_marker * markers_per_node);

  std::printf("\nGPU coupled step: %s, build: %s\n%s\n", gpu::device_description().c_str(), gpu::build_policy().c_str(),
              version_text().c_str());
  std::printf("scene: %dx%dx%d lattice (%.2f M nodes), %d cells x %d nodes = %d markers, phi = %.3f, lambda = %g, %s, "
              "cells.update_every = %d, gpu.precision = %s\n",
              g.nx, g.ny, g.nz, N * 1e-6, nc, nn, M, s.phi, s.lambda, s.integrator.c_str(), s.update_every,
              s.precision.c_str());
  std::printf("timing: CUDA events, %d warm-up, median of %d repeats of %d steps\n", kWarm, kRepeats, kSteps);
  std::printf("  %-34s %10s %10s\n", "", "ms/step", "x fluid");
  std::printf("  %-34s %10.4f %10s   (%.1f GB/s for %.0f B/node)\n", "copy16, same footprint", ms_copy, "-", copy_gbs,
              2.0 * 19 * 8);
  const double B_pop = 2.0 * 19 * (s.precision == "fp64" ? 8 : 4), B_forced = B_pop + 24 + 8 + 24;
  const double gbs_fluid = B_pop * N / (ms_fluid * 1e-3) * 1e-9;
  std::printf("  %-34s %10.4f %10.2f   (%.0f MLUPS; %.0f B/node: %.1f GB/s, %.1f%% of copy)\n",
              "fluid only (no force, uniform tau)", ms_fluid, 1.0, N / (ms_fluid * 1e-3) * 1e-6, B_pop, gbs_fluid,
              100 * gbs_fluid / copy_gbs);
  std::printf("  %-34s %10.4f %10.2f   (%.0f B/node: %.1f GB/s)\n", "fluid with force, tau and u", ms_fluid_forced,
              ms_fluid_forced / ms_fluid, B_forced, B_forced * N / (ms_fluid_forced * 1e-3) * 1e-9);
  std::printf("  %-34s %10.4f %10.2f\n", "coupled step, tiled spreading", ms_coupled_tiled, ms_coupled_tiled / ms_fluid);
  for (const Switch& w : switches)
    std::printf("  %-34s %10.4f %10.2f\n", ("  same, " + w.name).c_str(), w.ms, w.ms / ms_fluid);
  std::printf("  %-34s %10.4f %10.2f\n", "coupled step, sorted gather", ms_coupled, ms_coupled / ms_fluid);
  std::printf("  %-34s %10.4f %10.2f\n", "coupled step, atomic spreading", ms_coupled_atomic,
              ms_coupled_atomic / ms_fluid);
  std::printf("breakdown per step (stage events, %lld steps; tiles | sorted gather):\n", stl.steps);
  auto line = [&](const char* name, double a, double b, double items, const char* unit, double bytes) {
    std::printf("  %-22s %9.4f | %9.4f ms   %8.3g %s/s   model %6.0f B/item -> %7.1f GB/s\n", name, a / K, b / K,
                items / (a / K * 1e-3), unit, bytes, bytes * items / (a / K * 1e-3) * 1e-9);
  };
  line("membrane (el+bend+vol)", stl.membrane, st.membrane, ne, "elements", B_membrane / ne);
  auto spread_line = [&](const char* name, double ms_total, double bytes) {
    const double ms = ms_total / K;
    std::printf("  %-22s %9.4f ms   %8.3g markers/s   model %5.0f B/marker -> %7.1f GB/s\n", name, ms,
                M / (ms * 1e-3), bytes, bytes * M / (ms * 1e-3) * 1e-9);
  };
  spread_line("spreading, tiles", stl.spreading, B_tiled);
  spread_line("spreading, sorted", st.spreading, B_spread);
  spread_line("spreading, atomic", sa.spreading, B_atomic);
  line("node update", stl.node_update, st.node_update, M, "markers", B_update);
  for (const Switch& w : switches) {  // the default: 8^3 tiles, a thread per candidate, split words, no caps
    const double Kw = static_cast<double>(w.t.steps);
    std::printf("  %-22s spreading %7.4f, node update %7.4f ms (default) against %7.4f, %7.4f ms (%s)\n", "A/B:",
                stl.spreading / K, stl.node_update / K, w.t.spreading / Kw, w.t.node_update / Kw, w.name.c_str());
  }
  std::printf("  %-22s %9.4f | %9.4f ms\n", "volume projection", stl.volume / K, st.volume / K);
  std::printf("  %-22s %9.4f | %9.4f ms   (%.0f indicator rebuilds so far, %.3f s first one incl. setup)\n",
              "viscosity field", stl.viscosity / K, st.viscosity / K, cells.indicator_updates(), s_start);
  std::printf("  %-22s %9.4f ms (one sample, host sums)\n", "observables", ms_obs);
  {  // what the stage events do not hold: host synchronisations (channel check, displacement) and launch gaps
    const double sum = (stl.membrane + stl.spreading + stl.node_update + stl.volume + stl.viscosity) / K + ms_fluid_forced;
    std::printf("  %-22s %9.4f ms (stages + fluid with its fields) against %9.4f ms whole step: %+.4f ms elsewhere\n",
                "stage sum", sum, ms_coupled_tiled, ms_coupled_tiled - sum);
  }
  for (const auto& [variant, list] : phases) {
    std::printf("spreading phases, %s (CUDA events, per step over %d steps):\n", variant.c_str(), kSteps);
    for (const gpu::SpreadPhase& p : list) std::printf("  %-34s %9.4f ms\n", p.name.c_str(), p.ms / kSteps);
  }
  std::printf("memory (cudaMemGetInfo): %.1f B per lattice node (fluid alone %.1f), %.1f B per membrane node "
              "(membrane, IBM and tile buffers); this scene %.2f GB; the sorted gather's buffers add %.1f B per "
              "membrane node\n",
              per_node, per_node_lbm, per_marker, (mem0 - mem2) * 1e-9, (mem2 - mem3) / M);
  std::printf("largest scene on an 80 GB card at this phi and resolution: %.0f M lattice nodes (%.0f^3), %.0f cells\n",
              max_nodes * 1e-6, std::cbrt(max_nodes), max_nodes * markers_per_node / nn);
  std::printf("observables after the run: mu_sp %.4g, D %.4g (finite: %s)\n", obs.mu_sp, obs.taylor_D,
              std::isfinite(obs.mu_sp) && std::isfinite(obs.taylor_D) ? "yes" : "NO");
  return std::isfinite(obs.mu_sp) ? 0 : 1;
}
