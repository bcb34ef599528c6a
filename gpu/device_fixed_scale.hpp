#pragma once
// The fixed-point scale of one spreading call on the device (core/ibm/fixed_point_force.hpp):
// max |F_m,a| and the most markers in one bin (core/ibm/marker_bins.hpp), reduced with integer
// atomics (maxima and counts: order-free), then fixed_scale in one thread. The same value as
// reference::ForceSpreader's; it stays on the device (no host synchronisation).
#include <cstddef>

#include "core/ibm/delta_kernel.hpp"
#include "core/ibm/fixed_point_force.hpp"
#include "core/lbm/grid.hpp"
#include "core/vec3.hpp"
#include "gpu/device_buffer.hpp"

namespace rbc::gpu {

class DeviceFixedScale {
 public:
  explicit DeviceFixedScale(const Grid& g);
  // The kernel whose largest weight bounds a node's reach (core/ibm/delta_kernel.hpp max_weight).
  void set_delta_kernel(ibm::DeltaKernel k) { kernel_ = k; }
  // Queue the scale of markers d_X with forces d_F (device pointers, M >= 0).
  void compute(const Vec3* d_X, const Vec3* d_F, int M);
  // For a caller that bins the markers itself (gpu/gpu_tiled_spreading.cu): it atomicMax-es
  // the most markers in one bin into maxima()[0] and the bits of max |F_m,a| into maxima()[1]
  // (reduce_maxima), then finish() makes the scale and zeroes the maxima.
  unsigned long long* maxima() { return most_.data(); }
  void finish();
  const ibm::FixedScale* device() const { return scale_.data(); }
  // The most markers in one bin of the last finished call (device; the tiles' digit guard).
  const unsigned long long* last_most_per_bin() const { return most_.data() + 2; }
  ibm::FixedScale download() const;  // synchronises (tests)

 private:
  Grid g_;
  ibm::DeltaKernel kernel_ = ibm::DeltaKernel::cosine4;
  DeviceBuffer<int> bin_markers_;            // per bin, zero between calls (compute() only)
  DeviceBuffer<unsigned long long> most_;    // [0]: most markers in a bin, [1]: bits of Fmax, [2]: [0] of the last call
  DeviceBuffer<ibm::FixedScale> scale_;
};

}  // namespace rbc::gpu
