#pragma once
// A scene's GPU time from the step-time model of docs/gpu-performance.md ("Time to solution"):
//   t_step = t_0 + t_node N + t_marker M,
// N lattice nodes, M membrane nodes. The coefficients are derived as scripts/gpu_time_to_solution.py
// derives them from the measured figures of data/perf/gpu_step_model.csv (an H100 80GB HBM3):
// t_node = the fluid step with its force, tau and u fields over its nodes; t_marker = the rest of
// the phi = 0.41 coupled step over its markers; t_0 = what a whole run of a small scene spent per
// step beyond those. FP32 storage and FP32 arithmetic take t_node from their own fluid pass.
// t_0 is a coupled run's (its per-step synchronisations belong to the cell stages), so for a
// cell-free scene the estimate is an upper bound.
// `GpuTimeEstimate.CoefficientsAreTheModelFiles` holds the figures below to that file.
#include <string>

#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"

namespace rbc::memory {

// The measured figures (ms, nodes), as data/perf/gpu_step_model.csv names them.
struct GpuStepFigures {
  double fluid_step_fp64 = 1.3527, fluid_step_fp32 = 1.6685, fluid_step_fp32_arithmetic = 0.7793;
  double fluid_nodes = 10485760;
  double coupled_step_fp64 = 7.8295, coupled_markers = 1721664;
  double run_step_fp64 = 1.62934, run_nodes = 983040, run_markers = 165636;
};

// Milliseconds per coupled step of N lattice nodes and M membrane nodes in a gpu.precision
// ("fp64", "fp32" or "fp32-arithmetic").
double gpu_step_ms(const GpuStepFigures& f, const std::string& precision, double N, double M);

// The scene's whole run on the GPU [minutes]: total steps times gpu_step_ms.
double gpu_minutes_estimate(const scene::Scene& s, const LatticeUnits& u);

}  // namespace rbc::memory
