#pragma once
// CUDA events around the stages of a pipeline, summed when read (benchmarks and stage
// breakdowns; no event is recorded while off). Stages are numbered 0 .. N-1 by the caller.
#include <cuda_runtime.h>

#include <utility>
#include <vector>

#include "gpu/cuda_check.hpp"

namespace rbc::gpu {

template <int N>
struct StageClock {
  bool on = false;
  std::vector<std::pair<cudaEvent_t, cudaEvent_t>> marks[N];
  void begin(int k) {
    if (!on) return;
    cudaEvent_t e;
    RBC_CUDA_CHECK(cudaEventCreate(&e));
    RBC_CUDA_CHECK(cudaEventRecord(e));
    marks[k].push_back({e, nullptr});
  }
  void end(int k) {
    if (!on) return;
    cudaEvent_t e;
    RBC_CUDA_CHECK(cudaEventCreate(&e));
    RBC_CUDA_CHECK(cudaEventRecord(e));
    marks[k].back().second = e;
  }
  // From the end of stage k's mark to the start of the next: end(k) then begin(k + 1).
  void next(int k) {
    end(k);
    begin(k + 1);
  }
  double total(int k) const {  // ms, synchronises
    double ms = 0;
    for (const auto& [a, b] : marks[k]) {
      float t = 0;
      RBC_CUDA_CHECK(cudaEventSynchronize(b));
      RBC_CUDA_CHECK(cudaEventElapsedTime(&t, a, b));
      ms += t;
    }
    return ms;
  }
  void clear() {
    for (auto& v : marks)
      for (auto& [a, b] : v) cudaEventDestroy(a), cudaEventDestroy(b);
    for (auto& v : marks) v.clear();
  }
  ~StageClock() { clear(); }
};

}  // namespace rbc::gpu
