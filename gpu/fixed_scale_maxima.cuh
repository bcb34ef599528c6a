#pragma once
// The two maxima behind the fixed-point scale (core/ibm/fixed_point_force.hpp), reduced over a
// block and then across blocks with integer atomicMax (order-free): most[0] = the most markers
// in one bin, most[1] = the bits of max |F_m,a| (non-negative doubles, inf and NaN order like
// their bit patterns). gpu/device_fixed_scale.cu and gpu/gpu_tiled_spreading.cu call it.
#include <cuda_runtime.h>

namespace rbc::gpu {

// Every thread of the block calls it (a thread without a marker passes 0, 0); blockDim.x is a
// multiple of 32 and at most 1024.
__device__ inline void reduce_scale_maxima(unsigned long long count, unsigned long long fbits,
                                           unsigned long long* most) {
  __shared__ unsigned long long c[32], a[32];
  for (int o = 16; o > 0; o /= 2) {
    count = max(count, __shfl_xor_sync(0xffffffffu, count, o));
    fbits = max(fbits, __shfl_xor_sync(0xffffffffu, fbits, o));
  }
  const int w = threadIdx.x / 32, nw = blockDim.x / 32;
  if (threadIdx.x % 32 == 0) c[w] = count, a[w] = fbits;
  __syncthreads();
  if (threadIdx.x == 0) {
    for (int k = 1; k < nw; ++k) count = max(count, c[k]), fbits = max(fbits, a[k]);
    // The plain reads only skip atomics that cannot raise the maxima.
    if (count > most[0]) atomicMax(most, count);
    if (fbits > most[1]) atomicMax(most + 1, fbits);
  }
}

}  // namespace rbc::gpu
