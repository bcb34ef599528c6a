// gpu/device_fixed_scale.hpp
#include "core/ibm/delta_kernel.hpp"
#include "core/ibm/marker_bins.hpp"
#include "gpu/cuda_check.hpp"
#include "gpu/device_fixed_scale.hpp"
#include "gpu/fixed_scale_maxima.cuh"

namespace rbc::gpu {

namespace {

constexpr int kBlock = 256;

// Count each marker into its bin; the block's maxima of the counts and of |F_m|_inf.
__global__ void __launch_bounds__(kBlock)
count_and_max(const Vec3* __restrict__ X, const Vec3* __restrict__ F, int M, Grid g, int* __restrict__ bins,
              unsigned long long* __restrict__ most) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  unsigned long long c = 0, a = 0;
  if (m < M) {
    c = atomicAdd(bins + ibm::stencil_bin(ibm::marker_stencil(X[m]), g), 1) + 1;
    a = static_cast<unsigned long long>(__double_as_longlong(ibm::max_abs_component(F[m])));
  }
  reduce_scale_maxima(c, a, most);
}

__global__ void finish_kernel(Grid g, double phi_max, unsigned long long* __restrict__ most,
                              ibm::FixedScale* __restrict__ s) {
  const double Fmax = __longlong_as_double(static_cast<long long>(most[1]));
  *s = ibm::fixed_scale(Fmax, ibm::reach_bound(static_cast<long long>(most[0]), g, phi_max));
  most[2] = most[0];         // kept for this call's scatter (last_most_per_bin)
  most[0] = 0, most[1] = 0;  // ready for the next call
}

__global__ void __launch_bounds__(kBlock) clear_bins(const Vec3* __restrict__ X, int M, Grid g, int* __restrict__ bins) {
  const int m = blockIdx.x * blockDim.x + threadIdx.x;
  if (m < M) bins[ibm::stencil_bin(ibm::marker_stencil(X[m]), g)] = 0;
}

}  // namespace

DeviceFixedScale::DeviceFixedScale(const Grid& g) : g_(g) {
  most_.resize(3);
  RBC_CUDA_CHECK(cudaMemset(most_.data(), 0, 3 * sizeof(unsigned long long)));
  scale_.resize(1);
  // The device writes FixedScale member by member; zero its padding too, so that a download copies
  // only initialised bytes (compute-sanitizer initcheck, docs/reliability.md).
  RBC_CUDA_CHECK(cudaMemset(scale_.data(), 0, sizeof(ibm::FixedScale)));
}

void DeviceFixedScale::compute(const Vec3* d_X, const Vec3* d_F, int M) {
  const unsigned nb = static_cast<unsigned>((static_cast<long long>(M) + kBlock - 1) / kBlock);
  if (bin_markers_.size() == 0) {  // allocated on first use: one int per lattice node
    bin_markers_.resize(ibm::bin_count(g_));
    RBC_CUDA_CHECK(cudaMemset(bin_markers_.data(), 0, bin_markers_.size() * sizeof(int)));
  }
  if (M > 0) {
    count_and_max<<<nb, kBlock>>>(d_X, d_F, M, g_, bin_markers_.data(), most_.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
  finish();
  if (M > 0) {
    clear_bins<<<nb, kBlock>>>(d_X, M, g_, bin_markers_.data());
    RBC_CUDA_CHECK_LAUNCH();
  }
}

void DeviceFixedScale::finish() {
  finish_kernel<<<1, 1>>>(g_, ibm::max_weight(kernel_), most_.data(), scale_.data());
  RBC_CUDA_CHECK_LAUNCH();
}

ibm::FixedScale DeviceFixedScale::download() const {
  ibm::FixedScale s;
  RBC_CUDA_CHECK(cudaMemcpy(&s, scale_.data(), sizeof s, cudaMemcpyDeviceToHost));
  return s;
}

}  // namespace rbc::gpu
