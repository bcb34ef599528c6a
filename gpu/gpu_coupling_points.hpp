#pragma once
// CUDA retracted coupling points (core/ibm/coupling_point.hpp, decision 55; host header, no CUDA
// types): the loops of reference/coupling_points.cpp on device buffers, one thread per (cell,
// node), the normal summed in the CSR incidence order (gpu/node_area_normal.cuh). Verification
// build: bit-for-bit reference::coupling_points.
#include <memory>
#include <vector>

#include "core/membrane/membrane_reference.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu {

class GpuCouplingPoints {
 public:
  // Uploads the triangles and the node -> element incidence lists once.
  explicit GpuCouplingPoints(const membrane::MembraneReference& ref);
  ~GpuCouplingPoints();
  GpuCouplingPoints(GpuCouplingPoints&&) noexcept;
  GpuCouplingPoints& operator=(GpuCouplingPoints&&) noexcept;

  // d_Y[g] = d_X[g] - r_d n[g] for M = ncells * nn nodes (default stream, no synchronisation).
  void points(const Vec3* d_X, int M, double r_d, Vec3* d_Y) const;
  // d_X[g] += d_Y1[g] - d_Y0[g] (ibm::moved_with).
  static void move_with(const Vec3* d_Y0, const Vec3* d_Y1, int M, Vec3* d_X);

  // Host vectors (tests): upload, points, download.
  std::vector<Vec3> points(const std::vector<Vec3>& X, double r_d) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbc::gpu
