// The memory model of docs/memory.md. Host bytes are counted from the arrays the code allocates
// (listed below, with the file that owns each); device bytes are the H100 figures of docs/gpu.md.
// N lattice nodes, M membrane nodes, E elements, D edges (of all cells), B spreading bins.
//
// Host, reference and cpu backends (all FP64; BGK and TRT allocate the same arrays):
//   fluid solver (reference/lbm_solver.hpp, cpu/fast_lbm_solver.hpp; the settings' arrays in
//   core/lbm/host_fluid_solver.hpp)
//     f_, f_next_                 2 x 19 doubles per node (304 B/node), the whole run
//     set-up                      none: f_ is filled with the rest state in place (fill_rest_populations)
//     F_ (cells)                  24 B/node, the spread force field the collision reads
//     rho_, u_ (cells)            32 B/node, the moments the step writes for the node update
//     tau_ (cells, lambda != 1)   8 B/node
//   run::initialise_at_rest       none: FluidSolver::set_rest_state fills f_ in place
//   cell stages (reference/cell_system.hpp)
//     rho_, u_, field_            32 + 24 B/node; tau_ 8 B/node (lambda != 1)
//     X_, X_at_indicator_, x_a0_, f_, F_   5 x 24 B per membrane node
//     indicator I_, mark_ (reference/interior_indicator.hpp)   9 B/node, also at lambda = 1;
//       touched_, previous_        2 x 8 B per node in the cells' boxes (lambda != 1)
//     membrane (reference/membrane_forces.hpp)   element_f_, element_energy_, lambda1_, lambda2_,
//       T1_, T2_: 112 B/element; edge_f_, edge_energy_, theta_ (kb > 0): 112 B/edge
//     coupling points (reference/coupling_points.cpp, cells.retraction > 0): Y_, Y1_ 48 B per
//       membrane node, and the nodal normals' areas, normals (32 B) and area vectors (24 B/element)
//     spreading, reference scatter (reference/ibm_spreading.hpp): sum_ 24 + hit_ 1 B/node,
//       in_bin_ 4 B/bin, touched_ 8 B per written node, counted 1.5 times (its capacity lies
//       between once and twice its size)
//     spreading, cpu gather (cpu/gather_spreading.hpp): rank_ 8 B/node, bin_markers_ 4 B/bin,
//       c_ 64 x 16, D_ 64 x 8, order_ 64 x 8, bin_ 8 B per membrane node (2,056 B),
//       touched_, run_, next_ 3 x 8 B per written node
//   reference mesh, once (core/membrane/membrane_reference.hpp): nodes, triangles, topology, the
//     per-element reference and per-edge angles, and two copies of the triangles (run driver,
//     wall layer): 32 B/node + 88 B/element + 56 B/edge of one cell
//   run driver (core/run/run_driver.cpp, velocity_profile.cpp): the velocity profile's rho, u
//     (32 B/node) in oscillatory runs with an analysis window (core/run/post_processing.hpp
//     analysis_window); the output files' buffers (core/io/checked_file.cpp, 1 MiB each:
//     timeseries.csv and the one file being written)
//   the largest transient of the time loop:
//     checkpoint (core/run/checkpoint.cpp)   a copy of the populations, 152 B/node
//     VTK snapshot (core/run/vtk_snapshot.cpp, core/io/vtk_writer.cpp)   rho, u 32 B/node, the
//       indicator's copy 8 B/node (lambda != 1), the force field's copy 24 B/node
//       (output.vtk_force), and the interleaved copy 24 B/node, or then the membranes' snapshot
//       and its float and zlib copies (core/io/membrane_vtp.cpp): about 100 B per membrane node
//       and 72 B/element
//     observables (reference/cell_observables.cpp summarize_cells)   velocities, loads, nodal
//       areas and normals (twice): 112 B per membrane node; T_iso and area vectors 32 B/element
// Host, gpu backend: the populations pass through the host (gpu/gpu_lbm_solver.cu): set-up and
// initial state rho, u (32 B/node), the FP64 equilibrium (152) and its storage-precision copy
// (19 x 8 or 4); a checkpoint downloads the storage copy and widens it (2 x 152 B/node).
// The program itself (text, libraries, stacks): 7.0 MB, the VmHWM of `rbcrheo info` on a
// cell-free scene (x86-64 Linux, release build with libcudart, libgomp, FFTW and GSL loaded).
#include "core/memory/memory_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "core/cells/cell_placement.hpp"
#include "core/membrane/volume_constraint.hpp"
#include "core/run/post_processing.hpp"

namespace rbc::memory {

namespace {

constexpr double kQ = 19;                   // D3Q19 populations per node
constexpr double kDouble = sizeof(double);  // 8
constexpr double kProgramBytes = 7.0e6;     // VmHWM of `rbcrheo info`, cell-free (see above)
constexpr double kFileBuffer = 1 << 20;     // core/io/checked_file.cpp kBuffer
constexpr double kStencil = 64;             // 4 x 4 x 4 nodes per marker (core/ibm/marker_stencil.hpp)

// One phase: bytes per node, per membrane node (elements and edges folded in), once.
struct Phase {
  const char* name;
  double lattice = 0, cells = 0, fixed = 0;
  double total() const { return lattice + cells + fixed; }
};

MemoryPhase phase_of(const Phase& p, const MemoryCounts& c) {
  MemoryPhase m;
  m.name = p.name;
  m.per_node = c.lattice_nodes > 0 ? p.lattice / c.lattice_nodes : 0;
  m.per_marker = c.markers() > 0 ? p.cells / c.markers() : 0;
  m.fixed = p.fixed;
  m.total = p.total();
  return m;
}

// The estimate: the phase where the arrays add up most (the first of equals), and every phase.
MemoryEstimate estimate_of(const std::vector<Phase>& phases, const MemoryCounts& c, const std::string& backend,
                           bool device) {
  MemoryEstimate e;
  e.backend = backend;
  e.device = device;
  for (const Phase& p : phases) e.phases.push_back(phase_of(p, c));
  const MemoryPhase* peak = &e.phases.front();
  for (const MemoryPhase& p : e.phases)
    if (p.total > peak->total) peak = &p;
  e.phase = peak->name;
  e.per_node = peak->per_node;
  e.per_marker = peak->per_marker;
  e.fixed = peak->fixed;
  e.total = peak->total;
  e.program = device ? 0 : kProgramBytes;
  return e;
}

std::string with_commas(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", v);
  std::string s = b, out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

}  // namespace

MemoryCounts memory_counts(const scene::Scene& s, const LatticeUnits& u) {
  MemoryCounts c;
  const Grid& g = u.grid;
  c.lattice_nodes = static_cast<double>(g.nodes());
  c.marker_bins = static_cast<double>(g.nx) * (g.ny + 3) * g.nz;  // ibm::bin_count, kBinRowLow = -3
  c.velocity_profile = run::analysis_window(s).periods > 0;  // the driver samples u(y) in it
  c.vtk = s.vtk;
  c.checkpoints = s.checkpoint_interval > 0;
  c.population_bytes = s.precision == "fp64" ? 8 : 4;  // fp32 and fp32-arithmetic store floats
  if (!s.has_cells()) return c;
  const membrane::TriMesh ref = cells::reference_shape(s);
  c.cells = cells::requested_cells(s, u, cells::counting_volume(s, ref));
  c.nodes_per_cell = ref.num_nodes();
  c.elements_per_cell = ref.num_elements();
  c.edges_per_cell = 3 * ref.num_elements() / 2;  // a closed triangulated surface
  c.viscosity_contrast = s.lambda != 1.0;
  c.bending = s.kb > 0;
  c.vtk_force = s.vtk && s.vtk_force;
  c.retraction = c.cells > 0 && s.retraction > 0;
  c.samples = std::ceil(u.sample_every - 1e-9) <= static_cast<double>(u.total_steps - 1);  // a row is written
  // Nodes one spreading writes: each marker's 4^3 stencil swept over the membrane, a shell of the
  // membrane's area times the mean width of a 4-node cube (3/2 x 4 = 6 nodes).
  double area = 0, r_max = 0;
  Vec3 centre{};
  for (const Vec3& x : ref.x) centre += (1.0 / ref.num_nodes()) * x;
  for (const auto& t : ref.elements) area += membrane::element_area(ref.x[t.v[0]], ref.x[t.v[1]], ref.x[t.v[2]]);
  for (const Vec3& x : ref.x) r_max = std::max(r_max, norm(x - centre));
  const double a0 = u.a0;
  c.spread_nodes = std::min({c.lattice_nodes, kStencil * c.markers(), c.cells * 6.0 * area * a0 * a0});
  // Nodes in the cells' boxes (the indicator's lists), the box of the bounding sphere in any orientation.
  c.indicator_nodes = std::min(c.lattice_nodes, c.cells * std::pow(2 * r_max * a0 + 2, 3));
  return c;
}

MemoryEstimate host_memory_estimate(const MemoryCounts& c, const std::string& backend) {
  const double N = c.lattice_nodes, M = c.markers(), B = c.marker_bins;
  const double E = static_cast<double>(c.cells) * c.elements_per_cell;
  const double D = static_cast<double>(c.cells) * c.edges_per_cell;
  const bool cells = c.cells > 0, gpu = backend == "gpu", fast = backend == "cpu";
  const double populations = kQ * kDouble;  // 152 B/node
  const double moments = 4 * kDouble;       // rho, u: 32 B/node
  const double field = 3 * kDouble;         // a vector field: 24 B/node
  double mesh = 0;
  if (cells) mesh = 32.0 * c.nodes_per_cell + 88.0 * c.elements_per_cell + 56.0 * c.edges_per_cell;
  if (gpu) {  // the populations pass through the host; the rest lives on the device
    const double storage = kQ * c.population_bytes;  // the storage-precision copy
    Phase setup{"solver set-up", N * (moments + populations + storage), 0, kProgramBytes};
    Phase init{"initial state", N * (moments + populations + storage), 0, kProgramBytes + mesh};
    if (cells) init.cells = 24 * M;  // the placement, uploaded
    Phase loop{"time loop", N * (c.velocity_profile ? moments : 0), 0, kProgramBytes + mesh + 2 * kFileBuffer};
    double transient = 0;
    if (c.checkpoints) transient = std::max(transient, storage + populations);
    const double snapshot = moments + (c.viscosity_contrast ? kDouble : 0) + (c.vtk_force ? field : 0);
    if (c.vtk) transient = std::max(transient, snapshot + field);  // downloads, and the interleaved copy
    loop.lattice += N * transient;
    if (cells) loop.cells = (c.samples || c.vtk ? 48 : 24) * M;  // positions (and velocities) downloaded
    return estimate_of({setup, init, loop}, c, backend, false);
  }
  const double fluid = 2 * populations;                         // f_, f_next_
  const double indicator = cells ? 8 + 1 : 0;                   // I_, mark_
  Phase setup{"solver set-up", N * fluid, 0, kProgramBytes};
  Phase init{"initial state", N * (fluid + indicator), 0, kProgramBytes + mesh};
  if (cells) init.cells = 2 * 24 * M;  // X_, X_at_indicator_
  Phase loop{"time loop", 0, 0, kProgramBytes + mesh + 2 * kFileBuffer};
  double per_node = fluid + (c.velocity_profile ? moments : 0);
  double per_cells = 0;
  if (cells) {
    const double tau = c.viscosity_contrast ? kDouble : 0;
    per_node += field + moments + tau;               // the solver's F_, rho_, u_, tau_
    per_node += moments + field + tau + indicator;   // the cell stages' rho_, u_, field_, tau_; I_, mark_
    per_node += fast ? 8 : 24 + 1;                   // gather rank_; scatter sum_, hit_
    loop.lattice += 4 * B;                           // bin counts
    per_cells += 5 * 24 * M;                         // X_, X_at_indicator_, x_a0_, f_, F_
    per_cells += fast ? (kStencil * (16 + 8 + 8) + 8) * M + 3 * 8 * c.spread_nodes  // c_, D_, order_, bin_; lists
                      : 1.5 * 8 * c.spread_nodes;    // touched_ (capacity between 1 and 2 times)
    per_cells += 112 * E + (c.bending ? 112 * D : 0);  // element and edge arrays
    if (c.viscosity_contrast) per_cells += 2 * 8 * c.indicator_nodes;
    if (c.retraction) per_cells += (2 * 24 + 32) * M + 24 * E;  // Y_, Y1_; the normals' areas, normals, area vectors
  }
  loop.lattice += N * per_node;
  loop.cells = per_cells;
  // The largest transient: a checkpoint, a VTK snapshot or a sample's observables.
  double lattice_t = 0, cells_t = 0;
  auto consider = [&](double lat, double cel) {
    if (lat + cel > lattice_t + cells_t) lattice_t = lat, cells_t = cel;
  };
  if (c.checkpoints) consider(N * populations, 0);
  const double snapshot = moments + (c.viscosity_contrast ? kDouble : 0) + (c.vtk_force ? field : 0);
  if (c.vtk) consider(N * (snapshot + field), 0);  // + the interleaved copy
  if (c.vtk && cells) consider(N * snapshot, 100 * M + 72 * E);
  if (cells && c.samples) consider(0, 112 * M + 32 * E);
  loop.lattice += lattice_t;
  loop.cells += cells_t;
  return estimate_of({setup, init, loop}, c, backend, false);
}

MemoryEstimate host_memory_estimate(const scene::Scene& s, const LatticeUnits& u, const std::string& backend) {
  return host_memory_estimate(memory_counts(s, u), backend);
}

MemoryEstimate device_memory_estimate(const MemoryCounts& c, const std::string& spreading) {
  // cudaMemGetInfo on an H100 (docs/gpu-performance.md, "Memory"): 304.6 B per lattice node for the fluid,
  // its two lattices of 19 populations (304 B in FP64) and 0.6 B of wall momenta and rows; with
  // cells + 48 B (force and velocity fields) + 8 B (tau field, lambda != 1); 529.9 B per membrane
  // node with the tiled spreading (bench_gpu_coupled at 6477420, 672 classical RBCs; the sorted
  // gather adds 1,957.5 B; the coupling points of cells.retraction 48 B, gpu/device_cell_system.cu's
  // Y and Y1). FP32 storage halves the populations (152 B per node; the rest is unchanged).
  const double per_node = 2 * kQ * c.population_bytes + 0.6 + (c.cells > 0 ? 48.0 : 0.0) +
                          (c.viscosity_contrast ? 8.0 : 0.0);
  const double per_marker = (spreading == "gather" ? 529.9 + 1957.5 : 529.9) + (c.retraction ? 48.0 : 0.0);  // Y, Y1
  const Phase p{"time loop", per_node * c.lattice_nodes, per_marker * c.markers(), 0};
  return estimate_of({p}, c, "gpu", true);
}

MemoryEstimate device_memory_estimate(const scene::Scene& s, const LatticeUnits& u) {
  return device_memory_estimate(memory_counts(s, u), s.spreading);
}

std::string format_bytes(double bytes) {
  char b[32];
  if (bytes >= 1e9)
    std::snprintf(b, sizeof b, "%.2f GB", bytes * 1e-9);
  else if (bytes >= 1e6)
    std::snprintf(b, sizeof b, "%.1f MB", bytes * 1e-6);
  else
    std::snprintf(b, sizeof b, "%.0f kB", bytes * 1e-3);
  return b;
}

std::string describe_estimate(const MemoryEstimate& e, const MemoryCounts& c) {
  std::ostringstream o;
  char b[64];
  std::snprintf(b, sizeof b, "%.1f B", e.per_node);
  o << b << " x " << with_commas(c.lattice_nodes) << " lattice nodes";
  if (c.markers() > 0)
    o << " + " << with_commas(e.per_marker) << " B x " << with_commas(c.markers()) << " membrane nodes ("
      << c.cells << (c.cells == 1 ? " cell" : " cells") << " of " << with_commas(c.nodes_per_cell) << ")";
  if (e.fixed > 0) o << " + " << format_bytes(e.fixed) << " once";
  o << ", peak at the " << e.phase;
  return o.str();
}

std::string driving_keys(const scene::Scene& s) {
  std::ostringstream o;
  o << "domain.a0_nodes = " << s.a0_nodes << ", the box domain.Lx x H x Lz = " << s.Lx << " x " << s.H << " x "
    << s.Lz << " a0, cells.count = " << s.count << ", cells.phi = " << s.phi;
  if (s.has_cells()) o << ", cells.mesh_level = " << s.mesh_level;
  return o.str();
}

std::string describe_memory(const scene::Scene& s, const LatticeUnits& u, const std::string& backend) {
  const MemoryCounts c = memory_counts(s, u);
  const MemoryEstimate h = host_memory_estimate(c, backend), d = device_memory_estimate(c, s.spreading);
  std::ostringstream o;
  char line[256];
  std::snprintf(line, sizeof line, "  %-28s %14.6g   ", "host memory estimate [GB]", h.total * 1e-9);
  o << line << "--backend " << backend << ": " << describe_estimate(h, c) << " (docs/memory.md)\n";
  std::snprintf(line, sizeof line, "  %-28s %14.6g   --backend gpu: B/node and B/membrane node measured on an H100 "
                "(docs/gpu-performance.md, \"Memory\")\n", "GPU memory estimate [GB]", d.total * 1e-9);
  o << line;
  return o.str();
}

}  // namespace rbc::memory
