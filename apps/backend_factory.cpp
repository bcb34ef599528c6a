#include "apps/backend_factory.hpp"

#include <stdexcept>

#include "core/input_error.hpp"
#include "core/run/provenance.hpp"
#include "reference/cell_system.hpp"
#include "reference/lbm_solver.hpp"
#ifdef RBC_HAVE_FAST_CPU
#include "cpu/fast_lbm_solver.hpp"
#include "cpu/gather_spreading.hpp"
#endif
#ifdef RBC_HAVE_CUDA
#include "gpu/device_cell_system.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#endif

namespace rbc::app {

std::string host_loops(const std::string& backend, bool estimate_only) {
  (void)estimate_only;  // used only in a build without CUDA
  if (backend == "reference" || backend == "gpu") {
#ifndef RBC_HAVE_CUDA
    if (backend == "gpu" && !estimate_only)
      throw InputError("--backend gpu: this build has no CUDA backend (configure with a CUDA compiler); allowed: cpu, reference");
#endif
    return backend;
  }
  if (backend == "cpu") {
#ifdef RBC_HAVE_FAST_CPU
    return "cpu";
#else
    return "reference";  // no x86-64 clones: the reference is the CPU backend
#endif
  }
  throw InputError("--backend " + backend + ": unknown backend; allowed: cpu, reference, gpu");
}

std::vector<memory::MemoryLimit> device_memory_limits(const std::string& backend) {
  std::vector<memory::MemoryLimit> out;
  if (host_loops(backend) != "gpu") return out;
#ifdef RBC_HAVE_CUDA
  std::string why;
  if (!gpu::device_available(&why)) throw std::runtime_error("--backend gpu: " + why);
  const gpu::DeviceMemory m = gpu::device_memory();
  out.push_back({"free device memory (cudaMemGetInfo, " + gpu::device_description() + ")",
                 static_cast<double>(m.total), static_cast<double>(m.total - m.free), false});
#endif
  if (auto l = memory::environment_limit("RBCRHEO_DEVICE_MEMORY_LIMIT_BYTES")) out.push_back(*l);
  return out;
}

void check_backend_keys(const scene::Scene& s, const std::string& backend) {
  if (s.precision == "fp32-arithmetic" && s.collision == "trt")  // core/lbm/bgk_shifted.hpp: BGK only
    throw InputError("scene keys gpu.precision = \"fp32-arithmetic\" and fluid.collision = \"trt\": the FP32 "
                     "arithmetic has BGK only (allowed with fp32-arithmetic: fluid.collision = \"bgk\"); use "
                     "gpu.precision = \"fp32\" or \"fp64\" for TRT (docs/gpu-performance.md, \"Performance\"; decision 56)");
  if (s.precision != "fp64" && backend != "gpu")
    throw InputError("scene key gpu.precision = \"" + s.precision + "\": only --backend gpu stores the populations in " +
                     "FP32; --backend " + backend + " stores FP64 (allowed with " + backend +
                     ": \"fp64\"); run it with --backend gpu, or set gpu.precision = \"fp64\" (docs/gpu.md, "
                     "FP32 storage)");
}

std::unique_ptr<FluidSolver> make_fluid_solver(const std::string& backend, const Grid& g, double tau0,
                                               const std::string& precision) {
  if (backend == "reference") return std::make_unique<reference::LbmSolver>(g, tau0);
  if (backend == "cpu") {  // derived from the reference, the same bits (docs/performance.md)
#ifdef RBC_HAVE_FAST_CPU
    return std::make_unique<cpu::FastLbmSolver>(g, tau0);
#else
    return std::make_unique<reference::LbmSolver>(g, tau0);  // no x86-64 clones: the reference is the CPU backend
#endif
  }
  if (backend == "gpu") {
#ifdef RBC_HAVE_CUDA
    run::set_device_description(gpu::device_description());  // summary.json's provenance
    return gpu::make_lbm_solver(g, tau0, gpu::storage_for_precision(precision));
#else
    (void)precision;  // gpu.precision: only the CUDA backend reads it
    throw InputError("--backend gpu: this build has no CUDA backend (configure with a CUDA compiler); allowed: cpu, reference");
#endif
  }
  throw InputError("--backend " + backend + ": unknown backend; allowed: cpu, reference, gpu");
}

std::unique_ptr<run::CellStages> make_cell_stages(const std::string& backend, const scene::Scene& s,
                                                  const LatticeUnits& u) {
#ifdef RBC_HAVE_CUDA
  if (backend == "gpu") return std::make_unique<gpu::DeviceCellSystem>(s, u);
#endif
  auto cells = std::make_unique<reference::CellSystem>(s, u);
#ifdef RBC_HAVE_FAST_CPU
  if (backend == "cpu") cells->use_spreading(std::make_unique<cpu::GatherSpreader>(u.grid, cells->wall_rule(), cells->delta_kernel()));
#endif
  return cells;
}

}  // namespace rbc::app
