// GPU cell stages on the device-resident fluid (gpu/device_cell_system.hpp): the primitives of
// run::CellStepper (core/run/cell_stepper.hpp, which owns the order, the scalings and the
// checkpoint records) on device buffers, with gpu_membrane, gpu_ibm, gpu_indicator and
// gpu_observables.
#include <algorithm>
#include <climits>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "gpu/cuda_check.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/device_cell_system.hpp"
#include "gpu/gpu_coupling_points.hpp"
#include "gpu/gpu_ibm.hpp"
#include "gpu/gpu_indicator.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#include "gpu/gpu_membrane.hpp"
#include "gpu/gpu_observables.hpp"
#include "gpu/gpu_tiled_spreading.hpp"
#include "gpu/stage_clock.cuh"
#include "core/ibm/marker_check.hpp"
#include "core/ibm/wall_force.hpp"
#include "core/cells/cell_setup.hpp"

namespace rbc::gpu {

namespace {

constexpr int kBlock = 256;
unsigned blocks(long long n) { return static_cast<unsigned>((n + kBlock - 1) / kBlock); }

// out[m] = k * in[m]: the reference's (1/a0) X, a0 x and (Gs a0) f.
__global__ void scale_kernel(const Vec3* __restrict__ in, double k, int M, Vec3* __restrict__ out) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m < M) out[m] = k * in[m];
}

// The maximum of |X - X0| into *most, as the bits of a non-negative double (ordered as
// integers); *most starts at 0 (0.0). A maximum does not depend on the order it is taken in.
__global__ void max_displacement_kernel(const Vec3* __restrict__ X, const Vec3* __restrict__ X0, int M,
                                 unsigned long long* __restrict__ most) {
  __shared__ double s[kBlock];
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  s[threadIdx.x] = m < M ? norm(X[m] - X0[m]) : 0.0;
  __syncthreads();
  for (int h = kBlock / 2; h > 0; h /= 2) {
    if (threadIdx.x < h) s[threadIdx.x] = fmax(s[threadIdx.x], s[threadIdx.x + h]);
    __syncthreads();
  }
  if (threadIdx.x == 0) atomicMax(most, static_cast<unsigned long long>(__double_as_longlong(s[0])));
}

// Each marker's direct force on the walls (core/ibm/wall_force.hpp); summed on the host in
// ascending marker order, as the reference sums.
__global__ void marker_wall_forces(const Vec3* __restrict__ X, const Vec3* __restrict__ F, int M, int ny,
                                   ibm::WallSpreading rule, ibm::DeltaKernel kernel,
                                   ibm::MarkerWallForce* __restrict__ out) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m < M) out[m] = ibm::marker_wall_force(X[m], F[m], ny, rule, kernel);
}

// Smallest index of a marker outside the channel (ibm::marker_in_channel); *first starts above M.
__global__ void first_marker_outside(const Vec3* __restrict__ X, int M, int ny, int* __restrict__ first) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m < M && !ibm::marker_in_channel(X[m], ny)) atomicMin(first, m);
}

DeviceFluid& device_of(FluidSolver& fluid) {
  DeviceFluid* d = device_fluid(fluid);
  if (!d) throw std::invalid_argument("gpu cell stages need the gpu fluid solver (got backend " + fluid.backend() + ")");
  return *d;
}

enum Stage { kMembrane, kSpreading, kNodeUpdate, kVolume, kViscosity };

}  // namespace

struct DeviceCellSystem::Impl {
  Grid g;
  GpuMembrane membrane;
  GpuImmersedBoundary ibm;
  GpuInteriorIndicator indicator;
  GpuObservables observables;
  GpuCouplingPoints coupling;
  int nc, M;
  double r_d;  // cells.retraction [dx]; 0: the immersed boundary acts at X itself
  DeviceBuffer<Vec3> X, X_ind, x_a0, f, F, v;
  DeviceBuffer<Vec3> Y, Y1;  // coupling points and their update (r_d > 0; core/ibm/coupling_point.hpp)
  ibm::WallSpreading rule;
  ibm::DeltaKernel kernel;
  DeviceBuffer<ibm::MarkerWallForce> wall;  // per marker, of the last spread (adjoint rule)
  DeviceBuffer<unsigned long long> moved;  // max_displacement
  DeviceBuffer<int> first_outside;
  bool spread = false;  // a force field has been spread onto the fluid (checkpoints save it)
  bool atomic = false, clear_all = false;  // clear_all: the spreading mode changed
  SharedAccumulator accumulator = SharedAccumulator::split32;
  TileScatterMapping mapping = TileScatterMapping::candidates;
  int tile_edge = 8;
  std::unique_ptr<GpuTiledSpreader> tiled;
  long long timed_steps = 0;
  StageClock<5> clock;

  Impl(const run::CellSettings& k, cells::CellSetup c)
      : g(k.grid), membrane(c.reference, c.parameters), ibm(k.grid), indicator(k.grid, c.reference.mesh),
        observables(c.reference), coupling(c.reference), nc(static_cast<int>(c.X.size() / c.reference.topology.num_nodes)),
        M(static_cast<int>(c.X.size())), r_d(k.retraction), rule(k.wall_rule), kernel(k.delta_kernel) {
    ibm::check_markers_in_channel(g, c.X);
    ibm.set_wall_spreading(rule);
    ibm.set_delta_kernel(kernel);
    wall.resize(M);
    X.upload(c.X);
    X_ind.upload(c.X);
    x_a0.resize(M), f.resize(M), F.resize(M), v.resize(M);
    if (r_d != 0.0) Y.resize(M), Y1.resize(M);
    moved.resize(1);
    first_outside.resize(1);
  }

  // The reference's check_markers_in_channel after every node update, on the device: 4 bytes back.
  void check_markers() {
    const int none = 0x7f7f7f7f;  // above any marker index (M < 2.1e9: 1 TB of nodes); a byte memset
    RBC_CUDA_CHECK(cudaMemsetAsync(first_outside.data(), 0x7f, sizeof(int)));
    first_marker_outside<<<blocks(M), kBlock>>>(X.data(), M, g.ny, first_outside.data());
    RBC_CUDA_CHECK_LAUNCH();
    int m = none;
    RBC_CUDA_CHECK(cudaMemcpy(&m, first_outside.data(), sizeof(int), cudaMemcpyDeviceToHost));
    if (m == none) return;
    Vec3 p;
    RBC_CUDA_CHECK(cudaMemcpy(&p, X.data() + m, sizeof(Vec3), cudaMemcpyDeviceToHost));
    ibm::throw_marker_outside(static_cast<std::size_t>(m), p.y, g.ny);
  }

  // The points interpolation and spreading use: X, or the retracted points written to Y
  // (reference CellSystem::coupling_points_now).
  const Vec3* coupling_points_now() {
    if (r_d == 0.0) return X.data();
    coupling.points(X.data(), M, r_d, Y.data());
    return Y.data();
  }

  void scale(const Vec3* in, double k, Vec3* out) {
    scale_kernel<<<blocks(M), kBlock>>>(in, k, M, out);
    RBC_CUDA_CHECK_LAUNCH();
  }
  // A tiled spreader with the benchmark switches set.
  std::unique_ptr<GpuTiledSpreader> make_tiled() const {
    auto t = std::make_unique<GpuTiledSpreader>(g);
    t->set_wall_spreading(rule);
    t->set_delta_kernel(kernel);
    t->set_shared_accumulator(accumulator);
    t->set_scatter_mapping(mapping);
    t->set_tile_edge(tile_edge);
    return t;
  }
  std::vector<Vec3> host_nodes() const {
    std::vector<Vec3> h;
    X.download(h);
    return h;
  }
};

DeviceCellSystem::DeviceCellSystem(const scene::Scene& s, const LatticeUnits& u)
    : run::CellStepper(run::cell_settings(s, u)), d_(std::make_unique<Impl>(settings(), cells::make_cell_setup(s, u))) {
  set_atomic_spreading(s.spreading == "atomic");  // gpu.spreading (docs/scenes.md)
  set_tiled_spreading(s.spreading == "tiled");
}
DeviceCellSystem::~DeviceCellSystem() = default;

int DeviceCellSystem::num_cells() const { return d_->nc; }
int DeviceCellSystem::num_markers() const { return d_->M; }
std::vector<Vec3> DeviceCellSystem::nodes() const { return d_->host_nodes(); }

void DeviceCellSystem::attach(FluidSolver& fluid) { device_of(fluid); }

void DeviceCellSystem::membrane_forces(double x_scale, double F_scale) {
  Impl& d = *d_;
  d.clock.begin(kMembrane);
  // F = F_scale f(x_scale X): f [Gs a0], the force on the fluid; the scalings fused into the kernels
  d.membrane.membrane_node_forces(d.X.data(), x_scale, d.nc, F_scale, d.F.data());
  d.clock.end(kMembrane);
}

void DeviceCellSystem::spread(FluidSolver& fluid) {
  Impl& d = *d_;
  double* field = device_of(fluid).device_force_field();
  d.spread = true;
  d.clock.begin(kSpreading);
  // After a change of mode the previous mode's record of written nodes is not this one's.
  const auto clear = d.clear_all ? GpuImmersedBoundary::Clear::all : GpuImmersedBoundary::Clear::touched;
  if (d.tiled && d.clear_all) d.tiled = d.make_tiled();  // a fresh spreader: its first call clears all
  d.clear_all = false;
  const Vec3* Y = d.coupling_points_now();
  if (d.tiled)
    d.tiled->spread(Y, d.F.data(), d.M, field);
  else if (d.atomic)
    d.ibm.spread_atomic(Y, d.F.data(), d.M, field, clear);
  else
    d.ibm.spread(Y, d.F.data(), d.M, field, clear);
  if (d.rule == ibm::WallSpreading::adjoint && d.M > 0) {
    marker_wall_forces<<<blocks(d.M), kBlock>>>(Y, d.F.data(), d.M, d.g.ny, d.rule, d.kernel, d.wall.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
  d.clock.end(kSpreading);
  d.timed_steps += d.clock.on;
}

void DeviceCellSystem::move_nodes(FluidSolver& fluid, const WallSpeeds& walls, ibm::NodeIntegrator integrator,
                                  double dt) {
  Impl& d = *d_;
  const Vec3* u = device_of(fluid).device_velocity();
  d.clock.begin(kNodeUpdate);
  if (d.r_d == 0.0) {
    d.ibm.advance(u, walls, integrator, dt, d.X.data(), d.M);
  } else {  // X + (Phi(Y) - Y), core/ibm/coupling_point.hpp
    const Vec3* Y = d.coupling_points_now();
    RBC_CUDA_CHECK(cudaMemcpyAsync(d.Y1.data(), Y, d.M * sizeof(Vec3), cudaMemcpyDeviceToDevice));
    d.ibm.advance(u, walls, integrator, dt, d.Y1.data(), d.M);
    GpuCouplingPoints::move_with(Y, d.Y1.data(), d.M, d.X.data());
  }
  d.clock.end(kNodeUpdate);
}

void DeviceCellSystem::project_volumes(double x_scale, double X_scale) {
  Impl& d = *d_;
  d.clock.begin(kVolume);
  d.scale(d.X.data(), x_scale, d.x_a0.data());
  d.membrane.restore_volumes(d.x_a0.data(), d.nc);
  d.scale(d.x_a0.data(), X_scale, d.X.data());
  d.clock.end(kVolume);
}

void DeviceCellSystem::check_markers() { d_->check_markers(); }

double DeviceCellSystem::max_displacement() {
  Impl& d = *d_;
  double moved = 0.0;
  if (d.M == 0) return moved;
  d.clock.begin(kViscosity);
  RBC_CUDA_CHECK(cudaMemsetAsync(d.moved.data(), 0, sizeof(unsigned long long)));
  max_displacement_kernel<<<blocks(d.M), kBlock>>>(d.X.data(), d.X_ind.data(), d.M, d.moved.data());
  RBC_CUDA_CHECK_LAUNCH();
  RBC_CUDA_CHECK(cudaMemcpy(&moved, d.moved.data(), sizeof moved, cudaMemcpyDeviceToHost));
  d.clock.end(kViscosity);
  return moved;
}

void DeviceCellSystem::rebuild_viscosity(FluidSolver& fluid, IndicatorFrom from) {
  Impl& d = *d_;
  const run::CellSettings& k = settings();
  double* tau_field = device_of(fluid).device_tau_field();
  d.clock.begin(kViscosity);
  const bool current = from == IndicatorFrom::current;
  d.indicator.update(current ? d.X.data() : d.X_ind.data(), d.nc, k.tau0, k.lambda, tau_field);
  if (current) RBC_CUDA_CHECK(cudaMemcpy(d.X_ind.data(), d.X.data(), d.M * sizeof(Vec3), cudaMemcpyDeviceToDevice));
  d.clock.end(kViscosity);
}

run::CellObservables DeviceCellSystem::summarize(FluidSolver& fluid, const WallSpeeds& walls,
                                                 const cells::ObservableScales& k) {
  Impl& d = *d_;
  const Vec3* Y = d.coupling_points_now();  // the points the nodes move with, and the forces' arms
  d.ibm.interpolate(device_of(fluid).device_velocity(), walls, Y, d.M, d.v.data());
  d.scale(d.X.data(), settings().to_a0(), d.x_a0.data());  // the tensions at the current positions
  d.membrane.element_diagnostics(d.x_a0.data(), d.nc);
  return d.observables.summarize(d.X.data(), d.F.data(), d.v.data(), d.membrane.d_T1(), d.membrane.d_T2(), d.nc, k,
                                 d.r_d == 0.0 ? nullptr : Y);
}

membrane::MembraneSnapshot DeviceCellSystem::snapshot(FluidSolver& fluid, const WallSpeeds& walls, double a0) {
  Impl& d = *d_;
  d.ibm.interpolate(device_of(fluid).device_velocity(), walls, d.coupling_points_now(), d.M, d.v.data());
  std::vector<Vec3> X, v;
  d.X.download(X);
  d.v.download(v);
  return membrane::make_membrane_snapshot(d.membrane.reference(), d.membrane.parameters(), a0, std::move(X),
                                          std::move(v));
}

std::vector<double> DeviceCellSystem::indicator_field() const {
  return indicator_updates() > 0 ? d_->indicator.field() : std::vector<double>{};
}

std::size_t DeviceCellSystem::marker_count() const { return static_cast<std::size_t>(d_->M); }

std::vector<Vec3> DeviceCellSystem::indicator_positions() const {
  std::vector<Vec3> h;
  d_->X_ind.download(h);
  return h;
}

std::vector<double> DeviceCellSystem::spread_field(FluidSolver& fluid) const {
  std::vector<double> field;
  if (!d_->spread) return field;
  field.resize(3 * d_->g.nodes());
  RBC_CUDA_CHECK(cudaMemcpy(field.data(), device_of(fluid).device_force_field(), field.size() * sizeof(double),
                            cudaMemcpyDeviceToHost));
  return field;
}

void DeviceCellSystem::load_state(FluidSolver& fluid, std::vector<Vec3> X, std::vector<Vec3> X_ind,
                                  std::vector<double> field) {
  Impl& d = *d_;
  d.X.upload(X);
  d.X_ind.upload(X_ind);
  if (!field.empty()) {
    fluid.set_force_field(field);
    d.spread = true;
  }
  device_of(fluid).device_velocity();  // u(t_n) with the force of t_{n-1}, before the next spread
  d.clear_all = true;  // the spreaders' records of written nodes are empty: clear the whole field once
}

WallExchange DeviceCellSystem::wall_force() const {
  if (d_->rule != ibm::WallSpreading::adjoint || !d_->spread || d_->M == 0) return WallExchange{};
  std::vector<ibm::MarkerWallForce> h;
  d_->wall.download(h);  // at sample steps only
  return ibm::sum_wall_forces(h);
}

void DeviceCellSystem::set_atomic_spreading(bool on) {
  d_->clear_all |= on != d_->atomic;
  d_->atomic = on;
}

void DeviceCellSystem::set_tiled_spreading(bool on) {
  d_->clear_all |= on != static_cast<bool>(d_->tiled);
  if (on && !d_->tiled) d_->tiled = d_->make_tiled();
  if (!on) d_->tiled.reset();
}

void DeviceCellSystem::set_shared_accumulator(SharedAccumulator a) {
  d_->accumulator = a;
  if (d_->tiled) d_->tiled->set_shared_accumulator(a);
}

void DeviceCellSystem::set_scatter_mapping(TileScatterMapping m) {
  d_->mapping = m;
  if (d_->tiled) d_->tiled->set_scatter_mapping(m);
}

void DeviceCellSystem::set_tile_edge(int edge) {
  GpuTiledSpreader::check_tile_edge(edge);
  if (d_->tiled) d_->tiled->set_tile_edge(edge);
  d_->tile_edge = edge;
}

void DeviceCellSystem::set_node_update_blocks(int blocks_per_sm) { d_->ibm.set_node_update_blocks(blocks_per_sm); }
void DeviceCellSystem::set_velocity_loads(GpuImmersedBoundary::VelocityLoads loads) { d_->ibm.set_velocity_loads(loads); }

void DeviceCellSystem::set_stage_timing(bool on) {
  d_->clock.clear();
  d_->clock.on = on;
  d_->timed_steps = 0;
}

CellStageTimes DeviceCellSystem::stage_times() const {
  const StageClock<5>& c = d_->clock;
  return {c.total(kMembrane), c.total(kSpreading), c.total(kNodeUpdate), c.total(kVolume), c.total(kViscosity),
          d_->timed_steps};
}

void DeviceCellSystem::set_spreading_phase_timing(bool on) {
  d_->ibm.set_phase_timing(on);
  if (d_->tiled) d_->tiled->set_phase_timing(on);
}

std::vector<SpreadPhase> DeviceCellSystem::spreading_phase_times() const {
  std::vector<SpreadPhase> out;
  if (d_->tiled) {
    for (const auto& p : d_->tiled->phase_times()) out.push_back({p.name, p.ms});
  } else {
    for (const auto& p : d_->ibm.phase_times()) out.push_back({p.name, p.ms});
  }
  return out;
}

}  // namespace rbc::gpu
