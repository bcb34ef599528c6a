#pragma once
// The per-cell sum of core/lane_sum.hpp computed by one block of kSumLanes threads: thread k
// is lane k (terms k, k + L, ... ascending), then a halving tree through shared memory. Same
// additions, same operands as rbc::lane_sum, so the same bits. Every thread of the block must
// call it; the result is returned in every thread.
#include "core/lane_sum.hpp"

namespace rbc::gpu {

// stage: shared memory for kSumLanes values of T.
template <class T, class Term>
__device__ T block_lane_sum(int n, Term term, T* stage) {
  T p{};
  for (int i = threadIdx.x; i < n; i += kSumLanes) p = p + term(i);
  stage[threadIdx.x] = p;
  __syncthreads();
  for (int h = kSumLanes / 2; h >= 1; h /= 2) {
    if (threadIdx.x < h) stage[threadIdx.x] = stage[threadIdx.x] + stage[threadIdx.x + h];
    __syncthreads();
  }
  const T r = stage[0];
  __syncthreads();  // stage may be reused by the caller's next sum
  return r;
}

}  // namespace rbc::gpu
