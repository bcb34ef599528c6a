// CUDA retracted coupling points (gpu/gpu_coupling_points.hpp).
#include <stdexcept>
#include <string>

#include "core/ibm/coupling_point.hpp"
#include "gpu/cuda_check.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/gpu_coupling_points.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#include "gpu/node_area_normal.cuh"

namespace rbc::gpu {

namespace {

constexpr int kBlock = 256;
unsigned blocks(long long n) { return static_cast<unsigned>((n + kBlock - 1) / kBlock); }

// reference::coupling_points: Y = X - r_d n, n from the cell's own nodes.
__global__ void __launch_bounds__(kBlock) points_kernel(NodeIncidence m, int nn, const Vec3* __restrict__ X, int M,
                                                        double r_d, Vec3* __restrict__ Y) {
  const int g = blockIdx.x * blockDim.x + threadIdx.x;
  if (g >= M) return;
  const Vec3* xc = X + (g / nn) * nn;
  Y[g] = ibm::coupling_point(X[g], node_area_normal(m, xc, g % nn).normal(), r_d);
}

// reference::move_with_coupling_points.
__global__ void __launch_bounds__(kBlock) move_kernel(const Vec3* __restrict__ Y0, const Vec3* __restrict__ Y1, int M,
                                                      Vec3* __restrict__ X) {
  const int g = blockIdx.x * blockDim.x + threadIdx.x;
  if (g < M) X[g] = ibm::moved_with(X[g], Y0[g], Y1[g]);
}

}  // namespace

struct GpuCouplingPoints::Impl {
  int nn = 0;
  DeviceBuffer<membrane::Tri> tri;
  DeviceBuffer<int> ie_off, ie_ent;
  NodeIncidence view() const { return NodeIncidence{tri.data(), ie_off.data(), ie_ent.data()}; }
};

GpuCouplingPoints::GpuCouplingPoints(const membrane::MembraneReference& ref) : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!device_available(&why)) throw std::runtime_error("gpu coupling points: " + why);
  const membrane::MeshTopology& t = ref.topology;
  if (static_cast<int>(t.node_elements.offset.size()) != t.num_nodes + 1)
    throw std::invalid_argument("gpu coupling points: inconsistent MembraneReference");
  impl_->nn = t.num_nodes;
  impl_->tri.upload(ref.mesh.elements);
  impl_->ie_off.upload(t.node_elements.offset);
  impl_->ie_ent.upload(t.node_elements.entry);
}
GpuCouplingPoints::~GpuCouplingPoints() = default;
GpuCouplingPoints::GpuCouplingPoints(GpuCouplingPoints&&) noexcept = default;
GpuCouplingPoints& GpuCouplingPoints::operator=(GpuCouplingPoints&&) noexcept = default;

void GpuCouplingPoints::points(const Vec3* d_X, int M, double r_d, Vec3* d_Y) const {
  if (M <= 0) return;
  if (M % impl_->nn != 0) throw std::invalid_argument("gpu coupling points: nodes not a multiple of the mesh's");
  points_kernel<<<blocks(M), kBlock>>>(impl_->view(), impl_->nn, d_X, M, r_d, d_Y);
  RBC_CUDA_CHECK_LAUNCH();
}

void GpuCouplingPoints::move_with(const Vec3* d_Y0, const Vec3* d_Y1, int M, Vec3* d_X) {
  if (M <= 0) return;
  move_kernel<<<blocks(M), kBlock>>>(d_Y0, d_Y1, M, d_X);
  RBC_CUDA_CHECK_LAUNCH();
}

std::vector<Vec3> GpuCouplingPoints::points(const std::vector<Vec3>& X, double r_d) const {
  DeviceBuffer<Vec3> dX, dY;
  dX.upload(X);
  dY.resize(X.size());
  points(dX.data(), static_cast<int>(X.size()), r_d, dY.data());
  std::vector<Vec3> Y;
  dY.download(Y);
  return Y;
}

}  // namespace rbc::gpu
