#pragma once
// The summation order of every per-cell sum (centroid, volume, area, dV/ds of the volume
// projection), the same on both backends (docs/decisions.md, decision 33):
//   1. lane k < L adds the terms k, k + L, k + 2L, ... in ascending order, from zero;
//   2. the L lane partials are combined by halving: p[k] = p[k] + p[k + h], h = L/2, ..., 1.
// A GPU block of L threads computes exactly this (gpu/block_lane_sum.cuh): one lane per thread
// and a shared-memory tree, so a cell's sum is parallel and still bit-for-bit the host's. The
// order does not depend on the thread count of either backend. T needs T{} = 0 and operator+.
#include "core/platform.hpp"

namespace rbc {

constexpr int kSumLanes = 256;  // = the GPU block size of the per-cell kernels

// sum_{i < n} term(i) in the lane order above (host; also usable by one device thread).
template <class T, class Term>
RBC_HD_INLINE T lane_sum(int n, Term term) {
  T p[kSumLanes];
  for (int k = 0; k < kSumLanes; ++k) p[k] = T{};
  for (int i = 0; i < n; ++i) p[i % kSumLanes] = p[i % kSumLanes] + term(i);
  for (int h = kSumLanes / 2; h >= 1; h /= 2)
    for (int k = 0; k < h; ++k) p[k] = p[k] + p[k + h];
  return p[0];
}

}  // namespace rbc
