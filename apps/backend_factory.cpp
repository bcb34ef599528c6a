#include "apps/backend_factory.hpp"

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

std::unique_ptr<FluidSolver> make_fluid_solver(const std::string& backend, const Grid& g, double tau0) {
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
    return gpu::make_lbm_solver(g, tau0);
#else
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
  if (backend == "cpu") cells->use_spreading(std::make_unique<cpu::GatherSpreader>(u.grid, cells->wall_rule()));
#endif
  return cells;
}

}  // namespace rbc::app
