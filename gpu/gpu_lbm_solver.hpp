#pragma once
// CUDA lattice-Boltzmann solver behind the FluidSolver interface (host header: no CUDA types).
#include <cstddef>
#include <memory>
#include <string>

#include "core/lbm/fluid_solver.hpp"

namespace rbc::gpu {

// Storage precision of the populations, and the arithmetic: FP64 for fp64 and fp32 (the core/
// functions the reference runs); fp32_arithmetic stores as fp32 and collides in float on the
// shifted populations (core/lbm/bgk_shifted.hpp; BGK only, docs/gpu-performance.md "Performance").
enum class Storage { fp64, fp32, fp32_arithmetic };
// The storage of the scene key gpu.precision ("fp64", "fp32", "fp32-arithmetic"; docs/scenes.md),
// which the scene schema has checked: anything else is FP64.
inline Storage storage_for_precision(const std::string& precision) {
  return precision == "fp32" ? Storage::fp32 : precision == "fp32-arithmetic" ? Storage::fp32_arithmetic : Storage::fp64;
}

// Device-side access to the GPU solver's own fields, for the GPU cell stages (no host copies).
// Pointers are device memory, valid until the solver is destroyed; kernels using them must run
// on the default stream (as the solver's).
class DeviceFluid {
 public:
  virtual ~DeviceFluid();
  // The SoA force field (3 * nodes) the next steps use; switches the solver to ForceMode::field.
  // Zero on the first call; afterwards it holds what the caller last wrote.
  virtual double* device_force_field() = 0;
  // Velocity of the current populations, packed u[n] = (ux, uy, uz) (nodes entries; the values of
  // FluidSolver::macroscopic): written by step() when expect_macroscopic_every_step(true) (with
  // the force field that step used), otherwise computed on this call. Packed so that the
  // interpolation reads one 24-byte record per stencil entry instead of three arrays.
  virtual const Vec3* device_velocity() = 0;
  // Per-node relaxation time (nodes); switches to the tau field, initialised to tau0 on first use.
  virtual double* device_tau_field() = 0;
};

// The device view of a solver made by make_lbm_solver; nullptr for any other solver.
DeviceFluid* device_fluid(FluidSolver& solver);

std::unique_ptr<FluidSolver> make_lbm_solver(const Grid& g, double tau0, Storage storage = Storage::fp64);

// True when a CUDA device can be used; otherwise `why` says what is missing.
bool device_available(std::string* why = nullptr);
// Free and total memory of device 0 [bytes] (cudaMemGetInfo, after the context is created, so the
// context's own memory is no longer free): what `rbcrheo run --backend gpu` checks the scene's
// device estimate against (core/memory/memory_check.hpp, docs/memory.md).
struct DeviceMemory {
  std::size_t free = 0, total = 0;
};
DeviceMemory device_memory();
// "NVIDIA H100 80GB HBM3 (sm_90, 132 SMs, 79.1 GiB)"
std::string device_description();
// The build's agreement policy: "verification (--fmad=false, 0 ULP)" or "fast (FMA allowed)".
std::string build_policy();

}  // namespace rbc::gpu
