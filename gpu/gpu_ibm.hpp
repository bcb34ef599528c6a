#pragma once
// CUDA immersed-boundary stages (host header: no CUDA types). The kernels (gpu/ibm_kernels.cuh)
// call the same core/ibm/ functions as reference/ibm_*.cpp, in the same order:
//   interpolation  v(X_m) = sum_k D u                    (eq. delta_f; interpolate_velocity)
//   spreading      f(x_n) = sum_m F_m D(x_n - X_m)       (eq. delta_f; sorted gather)
//   node update    dX/dt = v(X), Euler or RK4            (advance_position)
// Verification build: bitwise equal to reference::interpolate_velocities, spread_forces /
// ForceSpreader and advance_markers. docs/method/03-immersed-boundary.md, docs/gpu.md.
//
// Device-pointer API (coupled solver): arguments are device pointers; work is queued on the
// default stream without a host synchronisation (except when internal buffers grow). The
// device path does not check the markers (the host wrappers do, as the reference); a marker
// beyond the channel gives meaningless values but never an access outside the arrays
// (mirror_row clamps, x and z wrap).
#include <cstddef>
#include <memory>
#include <vector>

#include "core/ibm/marker_stencil.hpp"
#include "core/ibm/node_update.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu {

using ibm::NodeIntegrator;

class GpuImmersedBoundary {
 public:
  // all: zero the whole field first. touched: zero only the nodes the previous spread call
  // (gather or atomic) wrote, as reference::ForceSpreader::Clear::touched; the caller promises
  // nothing else wrote to the field since. The first call always clears all.
  enum class Clear { all, touched };

  // Throws std::length_error if g.nodes() >= 2^32 (node keys are 32-bit).
  explicit GpuImmersedBoundary(const Grid& g);
  ~GpuImmersedBoundary();
  GpuImmersedBoundary(GpuImmersedBoundary&&) noexcept;
  GpuImmersedBoundary& operator=(GpuImmersedBoundary&&) noexcept;
  GpuImmersedBoundary(const GpuImmersedBoundary&) = delete;
  GpuImmersedBoundary& operator=(const GpuImmersedBoundary&) = delete;

  const Grid& grid() const { return g_; }
  // How spreading treats stencil rows beyond a wall (default adjoint; core/ibm/marker_stencil.hpp).
  void set_wall_spreading(ibm::WallSpreading rule);
  // The delta kernel of interpolation and spreading (default cosine4; core/ibm/delta_kernel.hpp).
  void set_delta_kernel(ibm::DeltaKernel kernel);

  // ---- device-pointer API -----------------------------------------------------------------
  // d_u: packed velocity u[n] (DeviceFluid::device_velocity). d_v[m] = interpolated velocity at
  // d_X[m], m < M.
  void interpolate(const Vec3* d_u, WallSpeeds walls, const Vec3* d_X, int M, Vec3* d_v);

  // d_field (SoA, 3 * nodes) = spread of d_F at d_X: the reference's gather, with its fixed-point
  // sums (core/ibm/fixed_point_force.hpp), bitwise equal to it and independent of the thread
  // schedule in either build.
  // Work O(M): 64 M contributions sorted by node (stable radix sort), one thread per touched
  // node. Throws std::length_error if 64 M > INT_MAX.
  void spread(const Vec3* d_X, const Vec3* d_F, int M, double* d_field, Clear clear = Clear::touched);

  // The same fixed-point contributions, added with 64-bit integer atomicAdd into a 3 N
  // accumulator, then converted at each touched node (atomicExch). Integer sums are exact, so
  // this is bitwise equal to spread() and the reference too, whatever the schedule.
  void spread_atomic(const Vec3* d_X, const Vec3* d_F, int M, double* d_field, Clear clear = Clear::touched);

  // d_X[m] <- Euler or RK4 update on the frozen field d_u (advance_position, same stages).
  void advance(const Vec3* d_u, WallSpeeds walls, NodeIntegrator integrator, double dt, Vec3* d_X, int M);
  // The node update's register cap, a benchmark switch (the same bits): its kernel launched with
  // registers for 1 (the compiler's choice), 4 or 8 blocks of 128 threads per SM. Nsight Compute
  // found it at 136 registers, 18.75% occupancy (docs/gpu-performance.md, "Latest").
  void set_node_update_blocks(int blocks_per_sm);
  // How the node update reads a node's packed velocity, a benchmark switch (the same doubles, so
  // the same bits): three 8-byte loads, or two aligned 16-byte ones (ibm_kernels::PackedVelocityPairs;
  // Nsight Compute found the node update bound by L1 throughput, docs/gpu-performance.md).
  enum class VelocityLoads { scalar, pairs };
  void set_velocity_loads(VelocityLoads loads);

  // ---- host wrappers (tests; same semantics and checks as the reference functions) --------
  // = reference::interpolate_velocities (throws as check_markers_in_channel); u is SoA as there
  // (packed before the upload).
  void interpolate_velocities(const std::vector<double>& u, const WallSpeeds& walls,
                              const std::vector<Vec3>& X, std::vector<Vec3>& v);
  // = reference::spread_forces: field resized to 3 * nodes, whole field cleared first.
  void spread_forces(const std::vector<Vec3>& X, const std::vector<Vec3>& F, std::vector<double>& field);
  // Same through spread_atomic (whole field cleared first).
  void spread_forces_atomic(const std::vector<Vec3>& X, const std::vector<Vec3>& F, std::vector<double>& field);
  // = reference::advance_markers.
  void advance_markers(const std::vector<double>& u, const WallSpeeds& walls, NodeIntegrator integrator,
                       double dt, std::vector<Vec3>& X);

  // CUDA events around the phases of the gather spread() (benchmarks): total ms per phase since
  // set_phase_timing(true); phase_times synchronises.
  struct Phase {
    const char* name;
    double ms;
  };
  void set_phase_timing(bool on);
  std::vector<Phase> phase_times() const;

  // Nodes written by the last gather spread(), ascending (= ForceSpreader::touched_nodes());
  // empty after an atomic spread. Copies from the device (synchronises).
  std::vector<std::size_t> touched_nodes() const;

 private:
  void spread_host(const std::vector<Vec3>& X, const std::vector<Vec3>& F, std::vector<double>& field, bool atomic);
  struct Impl;
  Grid g_;
  std::unique_ptr<Impl> d_;
};

}  // namespace rbc::gpu
