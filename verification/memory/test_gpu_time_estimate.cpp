// The GPU time estimate of `rbcrheo info` (core/memory/gpu_time_estimate.hpp): its figures are
// data/perf/gpu_step_model.csv's (the file scripts/gpu_time_to_solution.py reads), and its step
// time is the model's formula worked by hand on made-up figures.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/memory/gpu_time_estimate.hpp"

namespace {

// quantity -> value of a CSV whose first two columns are quantity,value.
std::map<std::string, double> model_file(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, double> v;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::string q, x;
    if (std::getline(r, q, ',') && std::getline(r, x, ',')) v[q] = std::stod(x);
  }
  return v;
}

}  // namespace

TEST(GpuTimeEstimate, CoefficientsAreTheModelFiles) {
  const auto v = model_file(std::string(RBC_SOURCE_DIR) + "/data/perf/gpu_step_model.csv");
  ASSERT_FALSE(v.empty()) << "data/perf/gpu_step_model.csv";
  const rbc::memory::GpuStepFigures f;
  const std::map<std::string, double> code = {
      {"fluid_step_fp64", f.fluid_step_fp64},     {"fluid_step_fp32", f.fluid_step_fp32},
      {"fluid_step_fp32_arithmetic", f.fluid_step_fp32_arithmetic},
      {"fluid_nodes", f.fluid_nodes},             {"coupled_step_fp64", f.coupled_step_fp64},
      {"coupled_markers", f.coupled_markers},     {"run_step_fp64", f.run_step_fp64},
      {"run_nodes", f.run_nodes},                 {"run_markers", f.run_markers}};
  for (const auto& [q, x] : code) {
    ASSERT_TRUE(v.count(q)) << q << " missing from the model file";
    EXPECT_EQ(v.at(q), x) << q << ": the file and the code disagree (update both)";
  }
}

// Made-up figures: t_node = 1e-6 ms, t_marker = (11 - 1)/1e5 = 1e-4 ms, a run of 1e5 nodes and
// 1e4 markers at 1.6 ms, so t_0 = 1.6 - 0.1 - 1.0 = 0.5 ms; FP32 storage at 3/4 of the lattice
// part, FP32 arithmetic at 1/2 (the figures of test_time_to_solution_script.py).
TEST(GpuTimeEstimate, StepTimeIsTheModelsFormula) {
  rbc::memory::GpuStepFigures f;
  f.fluid_step_fp64 = 1.0, f.fluid_step_fp32 = 0.75, f.fluid_step_fp32_arithmetic = 0.5, f.fluid_nodes = 1e6;
  f.coupled_step_fp64 = 11.0, f.coupled_markers = 1e5;
  f.run_step_fp64 = 1.6, f.run_nodes = 1e5, f.run_markers = 1e4;
  const double N = 2e6, M = 3e4;
  // Tolerance: a few roundings of values near 1 (double precision).
  EXPECT_NEAR(rbc::memory::gpu_step_ms(f, "fp64", N, M), 0.5 + 1e-6 * N + 1e-4 * M, 1e-12);
  EXPECT_NEAR(rbc::memory::gpu_step_ms(f, "fp32", N, M), 0.5 + 0.75e-6 * N + 1e-4 * M, 1e-12);
  EXPECT_NEAR(rbc::memory::gpu_step_ms(f, "fp32-arithmetic", N, M), 0.5 + 0.5e-6 * N + 1e-4 * M, 1e-12);
}
