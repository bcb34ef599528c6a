#pragma once
// Chooses the solver behind the FluidSolver and CellStages interfaces: "cpu" (the fast CPU
// solver, derived from the reference and equal to it bit for bit; the default), "reference"
// (the readable OpenMP loops) or "gpu" (CUDA).
#include <memory>
#include <string>
#include <vector>

#include "core/lbm/fluid_solver.hpp"
#include "core/memory/available_memory.hpp"
#include "core/run/cell_stages.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"

namespace rbc::app {

// The backend's name checked (InputError for an unknown one, or gpu in a build without CUDA) and
// the loops whose host arrays it allocates (core/memory/memory_model.hpp): "cpu" is the
// reference's in a build without the fast CPU solver (not x86-64). estimate_only: gpu is allowed
// in a build without CUDA too (`rbcrheo info --backend gpu` estimates for another machine).
std::string host_loops(const std::string& backend, bool estimate_only = false);
// --backend gpu: the device's free memory as a limit (cudaMemGetInfo after the context is made,
// and RBCRHEO_DEVICE_MEMORY_LIMIT_BYTES when set; docs/memory.md); the other backends: none.
// Throws as make_fluid_solver when there is no device.
std::vector<memory::MemoryLimit> device_memory_limits(const std::string& backend);

// The scene keys only some backends take: gpu.precision = "fp32" or "fp32-arithmetic" needs --backend
// gpu, and "fp32-arithmetic" BGK (InputError).
void check_backend_keys(const scene::Scene& s, const std::string& backend);

// precision: gpu.precision ("fp64", "fp32" or "fp32-arithmetic"; the host backends store FP64,
// check_backend_keys).
std::unique_ptr<FluidSolver> make_fluid_solver(const std::string& backend, const Grid& g, double tau0,
                                               const std::string& precision = "fp64");
// The cell stages of a scene with cells on that backend (call after make_fluid_solver, which
// rejects an unknown or unavailable backend).
std::unique_ptr<run::CellStages> make_cell_stages(const std::string& backend, const scene::Scene& s,
                                                  const LatticeUnits& u);

}  // namespace rbc::app
