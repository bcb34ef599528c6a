#pragma once
// How much memory a run needs, from the scene alone, before anything is allocated (docs/memory.md):
// the arrays each backend allocates, counted per lattice node, per membrane node (its cell's
// elements and edges included) and once, at the phase of the run where they add up most.
//  - host: the loops `--backend` chose (reference, cpu = the fast CPU solver, or gpu's host side),
//    counted from the arrays the code allocates (the list is in memory_model.cpp);
//  - device: `--backend gpu`, from the bytes cudaMemGetInfo measured on an H100 (docs/gpu-performance.md,
//    "Memory").
// `rbcrheo info` prints both; `rbcrheo run` and `resume` compare them with what is available
// (core/memory/memory_check.hpp) and refuse a scene that cannot fit.
#include <string>
#include <vector>

#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"

namespace rbc::memory {

// What the need scales with, read off the scene and its units.
struct MemoryCounts {
  double lattice_nodes = 0;  // N = nx ny nz
  double marker_bins = 0;    // nx (ny + 3) nz, the spreading's bins (core/ibm/marker_bins.hpp)
  int cells = 0;             // cells.count, or the count cells.phi asks for
  int nodes_per_cell = 0, elements_per_cell = 0, edges_per_cell = 0;  // the reference mesh's
  double spread_nodes = 0;     // lattice nodes one spreading writes (its lists of touched nodes)
  double indicator_nodes = 0;  // lattice nodes in the cells' bounding boxes (the indicator's lists)
  bool viscosity_contrast = false;  // cells with cells.lambda != 1: the tau field
  bool bending = false;             // cells with cells.kb > 0: the edge arrays
  bool samples = false;             // cells and at least one time-series row: the observables
  bool velocity_profile = false;    // oscillatory with >= 1 analysis period: u(y) kept per sample
  bool vtk = false, checkpoints = false;  // output.vtk; output.checkpoint_interval > 0
  bool vtk_force = false;                 // cells with output.vtk and output.vtk_force: F in each .vti
  int population_bytes = 8;               // --backend gpu's storage: 8, or 4 with gpu.precision = "fp32" (or "fp32-arithmetic")
  bool retraction = false;                // cells with cells.retraction > 0: the coupling points
  double markers() const { return static_cast<double>(cells) * nodes_per_cell; }
};
MemoryCounts memory_counts(const scene::Scene& s, const LatticeUnits& u);

// The arrays alive together at one phase of a run.
struct MemoryPhase {
  std::string name;       // "solver set-up", "initial state" or "time loop"
  double per_node = 0;    // bytes per lattice node
  double per_marker = 0;  // bytes per membrane node, its cell's elements and edges included
  double fixed = 0;       // bytes once
  double total = 0;       // fixed + per_node N + per_marker M
};

struct MemoryEstimate {
  std::string backend;    // the loops counted: reference, cpu or gpu
  bool device = false;    // the GPU's memory (--backend gpu); else the host's
  std::string phase;      // where the arrays add up most: "solver set-up", "initial state", "time loop"
  double per_node = 0;    // bytes per lattice node at that phase
  double per_marker = 0;  // bytes per membrane node at that phase, its elements and edges included
  double fixed = 0;       // bytes once: the program, the output buffers, the shared reference mesh
  double program = 0;     // of which the program itself, resident before the check (host only)
  double total = 0;       // fixed + per_node N + per_marker M [bytes]
  std::vector<MemoryPhase> phases;  // every phase counted, in the run's order (the peak among them)
};

// backend: "reference", "cpu" (the fast CPU solver) or "gpu" (its host side: the populations
// built on the host and the copies of the checkpoints and snapshots; not the CUDA runtime's own).
MemoryEstimate host_memory_estimate(const MemoryCounts& c, const std::string& backend);
MemoryEstimate host_memory_estimate(const scene::Scene& s, const LatticeUnits& u, const std::string& backend);
// The populations in c.population_bytes (gpu.precision); spreading: gpu.spreading.
MemoryEstimate device_memory_estimate(const MemoryCounts& c, const std::string& spreading);
MemoryEstimate device_memory_estimate(const scene::Scene& s, const LatticeUnits& u);

// "336.0 B x 262,144 lattice nodes + 9.1 MB once, peak at the time loop": the figures of an
// estimate, for `rbcrheo info`, the run header and the refusal.
std::string describe_estimate(const MemoryEstimate& e, const MemoryCounts& c);
// "domain.a0_nodes = 16, the box domain.Lx x H x Lz = 40 x 40 x 40 a0, ...": the keys the need
// grows with, and their values.
std::string driving_keys(const scene::Scene& s);
// Rows of `rbcrheo info` and the run header: the host estimate for that backend and the device's.
std::string describe_memory(const scene::Scene& s, const LatticeUnits& u, const std::string& backend);

// Bytes as "131.0 MB" or "80.5 GB" (decimal units, as docs/gpu.md's figures).
std::string format_bytes(double bytes);

}  // namespace rbc::memory
