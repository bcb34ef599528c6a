#pragma once
// Wall-clock seconds per phase of the time loop (core/run/run_driver.cpp), for the summary's
// `phase_seconds` and the end-of-run line. Host clock: on the GPU backend a kernel launch returns
// at once, so its time is charged to the phase that next waits for the device (the sampled
// observables and downloads); bench_gpu_coupled's CUDA events give the device stage times.
#include <array>
#include <chrono>

namespace rbc::run {

class PhaseClock {
 public:
  enum Phase { kFluid, kForces, kNodeUpdate, kViscosity, kObservables, kOutput, kCount };
  static constexpr const char* kNames[kCount] = {"fluid",           "membrane_and_spreading", "node_update",
                                                 "viscosity_field", "observables",            "output"};
  PhaseClock() : last_(std::chrono::steady_clock::now()) {}
  // Resumed runs (core/run/checkpoint.hpp) go on from the seconds of the earlier invocations.
  explicit PhaseClock(const std::array<double, kCount>& earlier) : PhaseClock() { seconds_ = earlier; }
  const std::array<double, kCount>& all() const { return seconds_; }
  // Charges the time since the previous lap to phase p.
  void lap(Phase p) {
    const auto t = std::chrono::steady_clock::now();
    seconds_[p] += std::chrono::duration<double>(t - last_).count();
    last_ = t;
  }
  double seconds(int p) const { return seconds_[p]; }

 private:
  std::chrono::steady_clock::time_point last_;
  std::array<double, kCount> seconds_{};
};

}  // namespace rbc::run
