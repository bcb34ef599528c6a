#include "core/memory/gpu_time_estimate.hpp"

#include "core/memory/memory_model.hpp"

namespace rbc::memory {

double gpu_step_ms(const GpuStepFigures& f, const std::string& precision, double N, double M) {
  const double t_node = f.fluid_step_fp64 / f.fluid_nodes;  // ms per lattice node and step
  const double t_marker = (f.coupled_step_fp64 - f.fluid_step_fp64) / f.coupled_markers;
  const double t_0 = f.run_step_fp64 - t_node * f.run_nodes - t_marker * f.run_markers;
  const double fluid = precision == "fp32"              ? f.fluid_step_fp32
                       : precision == "fp32-arithmetic" ? f.fluid_step_fp32_arithmetic
                                                        : f.fluid_step_fp64;
  return t_0 + fluid / f.fluid_nodes * N + t_marker * M;
}

double gpu_minutes_estimate(const scene::Scene& s, const LatticeUnits& u) {
  const MemoryCounts c = memory_counts(s, u);
  return static_cast<double>(u.total_steps) * gpu_step_ms(GpuStepFigures{}, s.precision, c.lattice_nodes, c.markers()) /
         6e4;
}

}  // namespace rbc::memory
