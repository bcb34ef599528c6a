// CUDA immersed-boundary stages: GpuImmersedBoundary over the kernels of gpu/ibm_kernels.cuh.
//
// Spreading is the reference's gather (reference/ibm_spreading.cpp), step by step:
//   1. 64 M contributions (key = node, value = slot 64 m + k, D per slot)   for_each_slot
//   2. order by (node, slot): cub::DeviceRadixSort::SortPairs on the node key; the radix sort
//      is stable and the values enter in ascending slot order, so within a node the slots stay
//      ascending: the reference's sequence exactly. The runs of equal node (touched nodes,
//      ascending, with their first position) by cub::DeviceSelect::UniqueByKey.
//   3. one thread per touched node adds its run in fixed point                  gather_runs
// No atomics and no pass over the lattice except the first (or a Clear::all) clear.
// Both paths add in fixed point (core/ibm/fixed_point_force.hpp) with the scale of
// DeviceFixedScale, the reference's: the atomic path is bitwise too.
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_select.cuh>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/ibm/marker_check.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/device_fixed_scale.hpp"
#include "gpu/gpu_ibm.hpp"
#include "gpu/stage_clock.cuh"
#include "gpu/ibm_kernels.cuh"

namespace rbc::gpu {

namespace {

namespace k = ibm_kernels;

unsigned blocks(std::size_t n, int per_block) { return static_cast<unsigned>((n + per_block - 1) / per_block); }

int marker_count(std::size_t M) {
  if (M > static_cast<std::size_t>(INT_MAX / ibm::kStencilNodes))
    throw std::length_error("GpuImmersedBoundary: more than INT_MAX / 64 markers");
  return static_cast<int>(M);
}

// Grow-only: a buffer that may still be read by queued work is never freed without a sync.
template <class T>
void reserve(DeviceBuffer<T>& b, std::size_t n) {
  if (b.size() >= n) return;
  RBC_CUDA_CHECK(cudaStreamSynchronize(0));
  b.resize(n);
}

}  // namespace

struct GpuImmersedBoundary::Impl {
  explicit Impl(const Grid& g) : scale(g) {}
  StageClock<4> clock;  // gather phases (set_phase_timing)
  DeviceFixedScale scale;
  DeviceBuffer<unsigned long long> acc;  // atomic path: 3 N fixed-point sums, zero between calls
  // What the previous spread call wrote (for Clear::touched).
  enum class Record { none, gather, atomic };
  Record record = Record::none;
  unsigned record_blocks = 0;  // launch bound of the clear kernel for that record
  int record_M = 0;            // atomic record: markers in prev_X
  ibm::WallSpreading rule = ibm::WallSpreading::adjoint;  // the ghost rows' sign (core/ibm/marker_stencil.hpp)
  ibm::DeltaKernel kernel = ibm::DeltaKernel::cosine4;    // the weights (core/ibm/delta_kernel.hpp)
  int node_update_blocks = 1;                               // set_node_update_blocks
  VelocityLoads velocity_loads = VelocityLoads::scalar;      // set_velocity_loads

  // Gather buffers (64 M contributions; touched nodes <= min(64 M, nodes)).
  DeviceBuffer<std::uint32_t> key, key_sorted, slot, slot_sorted, node, start;
  DeviceBuffer<double> D;
  int identity_n = 0;  // s.slot holds 0 .. identity_n - 1
  DeviceBuffer<int> T;  // number of touched nodes of the last gather
  DeviceBuffer<unsigned char> temp;
  bool touched_valid = false;
  // Atomic record: the markers of the last atomic spread (their stencils are what it wrote).
  DeviceBuffer<Vec3> prev_X;
  // Host-wrapper staging.
  DeviceBuffer<Vec3> h_u;  // packed copy of the host's SoA velocity
  DeviceBuffer<double> h_field;
  DeviceBuffer<Vec3> h_X, h_F, h_v;

  // Zero what the previous call wrote (or everything), then forget that record.
  void clear(const Grid& g, double* d_field, bool all) {
    const std::size_t N = g.nodes();
    if (all || record == Record::none) {
      RBC_CUDA_CHECK(cudaMemsetAsync(d_field, 0, 3 * N * sizeof(double)));  // all-zero bits = +0.0
    } else if (record == Record::gather && record_blocks > 0) {
      k::zero_nodes<<<record_blocks, k::kRunBlock>>>(node.data(), T.data(), N, d_field);
      RBC_CUDA_CHECK_LAUNCH();
    } else if (record == Record::atomic && record_M > 0) {
      k::for_each_slot<<<blocks(record_M, k::kSlotMarkers), k::kSlotBlock>>>(prev_X.data(), record_M, g, rule, kernel,
                                                                             k::ZeroStencilNode{d_field, N});
      RBC_CUDA_CHECK_LAUNCH();
    }
    record = Record::none;
    record_blocks = 0;
    record_M = 0;
  }
};

GpuImmersedBoundary::GpuImmersedBoundary(const Grid& g) : g_(g), d_(std::make_unique<Impl>(g)) {
  if (g.nodes() >= (std::size_t{1} << 32)) throw std::length_error("GpuImmersedBoundary: nodes >= 2^32");
  d_->T.resize(1);
}
GpuImmersedBoundary::~GpuImmersedBoundary() = default;
GpuImmersedBoundary::GpuImmersedBoundary(GpuImmersedBoundary&&) noexcept = default;
GpuImmersedBoundary& GpuImmersedBoundary::operator=(GpuImmersedBoundary&&) noexcept = default;

// ---- device-pointer API -------------------------------------------------------------------

void GpuImmersedBoundary::interpolate(const Vec3* d_u, WallSpeeds walls, const Vec3* d_X, int M, Vec3* d_v) {
  if (M <= 0) return;
  k::interpolate<<<blocks(M, k::kMarkerBlock), k::kMarkerBlock>>>(d_u, g_, walls.top, walls.bottom, d_->kernel, d_X,
                                                                  M, d_v);
  RBC_CUDA_CHECK_LAUNCH();
}

namespace {
template <class Vel>
void launch_advance(int blocks_per_sm, Vel vel, NodeIntegrator integrator, double dt, Vec3* d_X, int M) {
  const unsigned b = blocks(M, k::kMarkerBlock);
  if (blocks_per_sm == 8)
    k::advance_capped<8><<<b, k::kMarkerBlock>>>(vel, integrator, dt, d_X, M);
  else if (blocks_per_sm == 4)
    k::advance_capped<4><<<b, k::kMarkerBlock>>>(vel, integrator, dt, d_X, M);
  else
    k::advance<<<b, k::kMarkerBlock>>>(vel, integrator, dt, d_X, M);
  RBC_CUDA_CHECK_LAUNCH();
}
}  // namespace

void GpuImmersedBoundary::advance(const Vec3* d_u, WallSpeeds walls, NodeIntegrator integrator, double dt,
                                  Vec3* d_X, int M) {
  if (M <= 0) return;
  const bool aligned = reinterpret_cast<std::uintptr_t>(d_u) % 16 == 0;  // PackedVelocityPairs' loads
  if (d_->velocity_loads == VelocityLoads::pairs && aligned)
    launch_advance(d_->node_update_blocks,
                   ibm::LatticeVelocityAt<k::PackedVelocityPairs>{{d_u, g_}, g_, walls.top, walls.bottom, d_->kernel},
                   integrator, dt, d_X, M);
  else
    launch_advance(d_->node_update_blocks, ibm::LatticeVelocityOf<Vec3>{d_u, g_, walls.top, walls.bottom, d_->kernel},
                   integrator, dt, d_X, M);
}

void GpuImmersedBoundary::set_velocity_loads(VelocityLoads loads) { d_->velocity_loads = loads; }

void GpuImmersedBoundary::set_node_update_blocks(int blocks_per_sm) {
  if (blocks_per_sm != 1 && blocks_per_sm != 4 && blocks_per_sm != 8)
    throw std::invalid_argument("node update: blocks per SM must be 1, 4 or 8");
  d_->node_update_blocks = blocks_per_sm;
}

void GpuImmersedBoundary::spread(const Vec3* d_X, const Vec3* d_F, int M, double* d_field, Clear clear) {
  Impl& s = *d_;
  const std::size_t N = g_.nodes();
  const int Mi = marker_count(M < 0 ? 0 : static_cast<std::size_t>(M));
  s.clock.begin(0);
  s.clear(g_, d_field, clear == Clear::all);  // before any buffer below is rewritten
  s.clock.end(0);
  if (Mi == 0) {
    RBC_CUDA_CHECK(cudaMemsetAsync(s.T.data(), 0, sizeof(int)));
    s.record = Impl::Record::gather;
    s.touched_valid = true;
    return;
  }
  const int n = ibm::kStencilNodes * Mi;
  const std::size_t runs_max = std::min<std::size_t>(n, N);
  for (DeviceBuffer<std::uint32_t>* b : {&s.key, &s.key_sorted, &s.slot_sorted}) reserve(*b, n);
  if (n > s.identity_n) {  // the slot identity, written once per size (SortPairs leaves it intact)
    reserve(s.slot, n);
    k::iota<<<blocks(n, k::kMarkerBlock), k::kMarkerBlock>>>(s.slot.data(), n);
    RBC_CUDA_CHECK_LAUNCH();
    s.identity_n = n;
  }
  reserve(s.D, n);
  reserve(s.node, runs_max);
  reserve(s.start, runs_max);

  // 1. the fixed-point scale; contributions, slot order
  s.clock.begin(1);
  s.scale.compute(d_X, d_F, Mi);
  k::for_each_slot<<<blocks(Mi, k::kSlotMarkers), k::kSlotBlock>>>(d_X, Mi, g_, s.rule, s.kernel,
                                                                   k::WriteContribution{s.key.data(), s.D.data()});
  RBC_CUDA_CHECK_LAUNCH();

  s.clock.next(1);
  // 2. stable sort by node on the bits a node index can use; then the runs. s.slot still holds
  //    the identity 0 .. n-1 (SortPairs leaves its input intact), so the value UniqueByKey keeps
  //    for each run, the first of its run, is the run's first position in the sorted order.
  int end_bit = 1;
  while (end_bit < 32 && ((N - 1) >> end_bit) != 0) ++end_bit;
  std::size_t sort_bytes = 0, unique_bytes = 0;
  RBC_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, sort_bytes, s.key.data(), s.key_sorted.data(),
                                                 s.slot.data(), s.slot_sorted.data(), n, 0, end_bit));
  RBC_CUDA_CHECK(cub::DeviceSelect::UniqueByKey(nullptr, unique_bytes, s.key_sorted.data(), s.slot.data(),
                                                s.node.data(), s.start.data(), s.T.data(), n));
  std::size_t temp_bytes = std::max({sort_bytes, unique_bytes, std::size_t{1}});  // non-null pointer
  reserve(s.temp, temp_bytes);
  temp_bytes = s.temp.size();
  RBC_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(s.temp.data(), temp_bytes, s.key.data(), s.key_sorted.data(),
                                                 s.slot.data(), s.slot_sorted.data(), n, 0, end_bit));
  temp_bytes = s.temp.size();
  RBC_CUDA_CHECK(cub::DeviceSelect::UniqueByKey(s.temp.data(), temp_bytes, s.key_sorted.data(), s.slot.data(),
                                                s.node.data(), s.start.data(), s.T.data(), n));

  s.clock.next(2);
  // 3. gather, one thread per touched node (the launch covers min(64 M, N) >= T)
  const unsigned run_blocks = blocks(runs_max, k::kRunBlock);
  k::gather_runs<<<run_blocks, k::kRunBlock>>>(s.node.data(), s.start.data(), s.T.data(), n, s.slot_sorted.data(),
                                              s.D.data(), d_F, s.scale.device(), N, d_field);
  RBC_CUDA_CHECK_LAUNCH();
  s.clock.end(3);
  s.record = Impl::Record::gather;
  s.record_blocks = run_blocks;
  s.touched_valid = true;
}

void GpuImmersedBoundary::spread_atomic(const Vec3* d_X, const Vec3* d_F, int M, double* d_field, Clear clear) {
  Impl& s = *d_;
  const int Mi = marker_count(M < 0 ? 0 : static_cast<std::size_t>(M));
  s.clear(g_, d_field, clear == Clear::all);
  s.touched_valid = false;
  s.record = Impl::Record::atomic;
  s.record_M = Mi;
  if (Mi == 0) return;
  reserve(s.prev_X, Mi);
  RBC_CUDA_CHECK(cudaMemcpyAsync(s.prev_X.data(), d_X, Mi * sizeof(Vec3), cudaMemcpyDeviceToDevice));
  const std::size_t N = g_.nodes();
  if (s.acc.size() != 3 * N) {
    RBC_CUDA_CHECK(cudaStreamSynchronize(0));
    s.acc.resize(3 * N);
    RBC_CUDA_CHECK(cudaMemset(s.acc.data(), 0, 3 * N * sizeof(unsigned long long)));
  }
  s.scale.compute(d_X, d_F, Mi);
  const unsigned nb = blocks(Mi, k::kSlotMarkers);
  k::for_each_slot<<<nb, k::kSlotBlock>>>(d_X, Mi, g_, s.rule, s.kernel, k::AtomicSpread{d_F, s.acc.data(), N, s.scale.device()});
  RBC_CUDA_CHECK_LAUNCH();
  k::for_each_slot<<<nb, k::kSlotBlock>>>(d_X, Mi, g_, s.rule, s.kernel, k::FixedToField{s.acc.data(), d_field, N, s.scale.device()});
  RBC_CUDA_CHECK_LAUNCH();
}

void GpuImmersedBoundary::set_wall_spreading(ibm::WallSpreading rule) { d_->rule = rule; }
void GpuImmersedBoundary::set_delta_kernel(ibm::DeltaKernel kernel) {
  d_->kernel = kernel;
  d_->scale.set_delta_kernel(kernel);
}

void GpuImmersedBoundary::set_phase_timing(bool on) {
  d_->clock.clear();
  d_->clock.on = on;
}

std::vector<GpuImmersedBoundary::Phase> GpuImmersedBoundary::phase_times() const {
  static const char* const names[4] = {"clear previous", "contributions (key, D)", "radix sort + runs",
                                       "gather per touched node"};
  std::vector<Phase> out;
  for (int k = 0; k < 4; ++k) out.push_back({names[k], d_->clock.total(k)});
  return out;
}

std::vector<std::size_t> GpuImmersedBoundary::touched_nodes() const {
  std::vector<std::size_t> out;
  if (!d_->touched_valid) return out;
  int T = 0;
  RBC_CUDA_CHECK(cudaMemcpy(&T, d_->T.data(), sizeof(int), cudaMemcpyDeviceToHost));
  std::vector<std::uint32_t> nodes(static_cast<std::size_t>(T));  // only the T written (initcheck)
  if (T > 0)
    RBC_CUDA_CHECK(cudaMemcpy(nodes.data(), d_->node.data(), nodes.size() * sizeof(std::uint32_t), cudaMemcpyDeviceToHost));
  out.assign(nodes.begin(), nodes.end());
  return out;
}

// ---- host wrappers ------------------------------------------------------------------------

void GpuImmersedBoundary::interpolate_velocities(const std::vector<double>& u, const WallSpeeds& walls,
                                                 const std::vector<Vec3>& X, std::vector<Vec3>& v) {
  if (u.size() != 3 * g_.nodes()) throw std::invalid_argument("velocity field size != 3*nodes");
  ibm::check_markers_in_channel(g_, X);
  const int M = marker_count(X.size());
  d_->h_u.upload(ibm::packed_velocity(u));
  d_->h_X.upload(X);
  d_->h_v.resize(X.size());
  interpolate(d_->h_u.data(), walls, d_->h_X.data(), M, d_->h_v.data());
  d_->h_v.download(v);
}

void GpuImmersedBoundary::spread_forces(const std::vector<Vec3>& X, const std::vector<Vec3>& F,
                                        std::vector<double>& field) {
  spread_host(X, F, field, false);
}

void GpuImmersedBoundary::spread_forces_atomic(const std::vector<Vec3>& X, const std::vector<Vec3>& F,
                                               std::vector<double>& field) {
  spread_host(X, F, field, true);
}

void GpuImmersedBoundary::spread_host(const std::vector<Vec3>& X, const std::vector<Vec3>& F,
                                      std::vector<double>& field, bool atomic) {
  if (F.size() != X.size()) throw std::invalid_argument("spread: F.size() != X.size()");
  ibm::check_markers_in_channel(g_, X);
  const int M = marker_count(X.size());
  d_->h_X.upload(X);
  d_->h_F.upload(F);
  d_->h_field.resize(3 * g_.nodes());
  if (atomic)
    spread_atomic(d_->h_X.data(), d_->h_F.data(), M, d_->h_field.data(), Clear::all);
  else
    spread(d_->h_X.data(), d_->h_F.data(), M, d_->h_field.data(), Clear::all);
  d_->h_field.download(field);
  d_->record = Impl::Record::none;  // the record refers to the staging field: next device call clears all
}

void GpuImmersedBoundary::advance_markers(const std::vector<double>& u, const WallSpeeds& walls,
                                          NodeIntegrator integrator, double dt, std::vector<Vec3>& X) {
  if (u.size() != 3 * g_.nodes()) throw std::invalid_argument("velocity field size != 3*nodes");
  ibm::check_markers_in_channel(g_, X);
  const int M = marker_count(X.size());
  d_->h_u.upload(ibm::packed_velocity(u));
  d_->h_X.upload(X);
  advance(d_->h_u.data(), walls, integrator, dt, d_->h_X.data(), M);
  d_->h_X.download(X);
}

}  // namespace rbc::gpu
