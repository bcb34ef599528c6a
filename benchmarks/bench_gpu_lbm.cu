// GPU LBM throughput against a 16-byte copy kernel measured in the same process.
// Byte model per node and step (two lattices, SoA, each population read once, written once):
//   FP64: 2 * 19 * 8 = 304 B;  FP32 storage: 2 * 19 * 4 = 152 B;
//   + tau field 8 B; + force field 24 B; walls: 24 B per wall node (2/ny of the nodes).
//   TRT moves the same bytes as BGK (tau- is computed per node from tau+ and Lambda).
// Flop model: ~ 270 FP64 flop/node (moments, 19 equilibria, relaxation), 0.9 flop/B: memory bound.
// Timing: CUDA events around 20 steps after 10 warm-up steps, median of 15 repeats.
// Launch shapes (gpu/lbm_kernels.cuh LaunchShape): the FP32-storage step with fewer registers
// (more blocks per SM) or two nodes per thread, the candidates for its latency bound (docs/gpu-performance.md
// "FP32 storage"); each is checked bit for bit against the default shape 128/-/1 before it is timed.
#include <benchmark/benchmark.h>
#include <cuda_runtime.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "benchmarks/bench_provenance.hpp"
#include "core/lbm/d3q19.hpp"
#include "core/run/run_driver.hpp"
#include "gpu/cuda_check.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/gpu_lbm_solver.hpp"
#include "gpu/lbm_kernels.cuh"
#include "benchmarks/gpu_timing.cuh"

using namespace rbc;

namespace {
const Grid kGrid{256, 160, 256};  // the paper's box at 16 nodes per radius: 10.5 M nodes
constexpr int kSteps = 20, kWarm = 10, kRepeats = 15;

struct Result {
  double ms_per_step = 0, bytes_per_node = 0;
};
std::map<std::string, Result> g_results;
std::map<std::string, double> g_deviation;  // FP32 arithmetic against FP64 arithmetic (run_shape)

template <class F>
double time_events(F&& fn, int reps) { return bench::time_events(fn, reps, kWarm, kRepeats); }

void BM_Copy16(benchmark::State& st) {
  // Same footprint as one FP64 lattice read + one written: 2 x 152 B per node.
  const double bytes = 2.0 * d3q19::Q * 8 * kGrid.nodes();
  double ms = 0;
  for (auto _ : st) {
    ms = bench::time_copy16(static_cast<std::size_t>(bytes), kSteps, kWarm, kRepeats);
    st.SetIterationTime(ms * 1e-3);
  }
  st.counters["GB/s"] = bytes / (ms * 1e-3) * 1e-9;
  g_results["copy16"] = {ms, bytes / kGrid.nodes()};
}

void run_lbm(benchmark::State& st, const std::string& key, gpu::Storage storage, bool tau_field, bool force_field,
             double bytes_per_node, bool trt = false) {
  auto s = gpu::make_lbm_solver(kGrid, 1.0, storage);
  run::initialise_at_rest(*s);
  if (trt) s->set_collision({lbm::CollisionModel::trt, 3.0 / 16.0});
  if (tau_field) s->set_tau_field(std::vector<double>(kGrid.nodes(), 0.8));
  if (force_field) s->set_force_field(std::vector<double>(3 * kGrid.nodes(), 1e-7));
  double ms = 0;
  for (auto _ : st) {
    ms = time_events([&](int reps) {
      for (int r = 0; r < reps; ++r) s->step({0.01, -0.01});
    }, kSteps);
    st.SetIterationTime(ms * 1e-3);
  }
  st.counters["MLUPS"] = kGrid.nodes() / (ms * 1e-3) * 1e-6;
  st.counters["GB/s"] = kGrid.nodes() * bytes_per_node / (ms * 1e-3) * 1e-9;
  st.counters["B/node"] = bytes_per_node;
  g_results[key] = {ms, bytes_per_node};
}

// The bare FP32-storage step (no force, uniform tau, moving walls) launched with Shape, from a
// random state near rest; the same state stepped with the default shape must give the same bits.
// kArith: the FP32-arithmetic step (core/lbm/bgk_shifted.hpp) instead, which rounds otherwise:
// after 3 steps it must be within 1e-5 of the FP64-arithmetic step, relative to the largest
// stored deviation (float roundings of the deviation, about 6e-7 a collision on the host:
// ShiftedBgk.FloatKeepsTheDigitsOfTheDeviation); the deviation found is printed.
template <class Shape, bool kArith = false>
void run_shape(benchmark::State& st, const std::string& key) {
  using S = float;
  const std::size_t N = kGrid.nodes();
  std::vector<S> f0(d3q19::Q * N);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> dev(-1e-3f, 1e-3f);  // f_i - w_i, a sheared fluid's size
  for (auto& v : f0) v = dev(rng);
  gpu::DeviceBuffer<S> a(f0.size()), b(f0.size());
  gpu::DeviceBuffer<double> wall_m(6 * static_cast<std::size_t>(kGrid.nz) * kGrid.nx);
  gpu::StepParams p{};
  p.g = kGrid;
  p.tau0 = 1.0;
  p.uw_top = 0.01;
  p.uw_bottom = -0.01;
  p.wall_m = wall_m.data();
  // arith: std::true_type for FP32 arithmetic, std::false_type for the reference's FP64 arithmetic
  auto steps = [&](auto shape, auto arith, int k) {
    using Sh = decltype(shape);
    for (int r = 0; r < k; ++r) {
      gpu::stream_collide<S, false, false, false, Sh, decltype(arith)::value>
          <<<Sh::grid(kGrid), Sh::block()>>>(a.data(), b.data(), p);
      a.swap(b);
    }
    RBC_CUDA_CHECK_LAUNCH();
  };
  std::vector<S> want, got;
  a.upload(f0);
  steps(gpu::DefaultShape{}, std::false_type{}, 3);
  a.download(want);
  a.upload(f0);
  steps(Shape{}, std::bool_constant<kArith>{}, 3);
  a.download(got);
  if (kArith) {
    double dev = 0, scale = 0;
    for (std::size_t k = 0; k < want.size(); ++k) {
      dev = std::max(dev, std::abs(static_cast<double>(got[k]) - want[k]));
      scale = std::max(scale, std::abs(static_cast<double>(want[k])));
    }
    st.counters["rel_dev"] = dev / scale;
    g_deviation[key] = dev / scale;
    if (!(dev <= 1e-5 * scale)) {
      st.SkipWithError((key + ": beyond 1e-5 of the FP64-arithmetic step").c_str());
      return;
    }
  } else if (std::memcmp(want.data(), got.data(), want.size() * sizeof(S)) != 0) {
    st.SkipWithError((key + ": not bit for bit the default shape").c_str());
    return;
  }
  double ms = 0;
  for (auto _ : st) {
    ms = time_events([&](int reps) { steps(Shape{}, std::bool_constant<kArith>{}, reps); }, kSteps);
    st.SetIterationTime(ms * 1e-3);
  }
  st.counters["MLUPS"] = N / (ms * 1e-3) * 1e-6;
  st.counters["GB/s"] = N * 152.0 / (ms * 1e-3) * 1e-9;
  g_results[key] = {ms, 152};
}

void BM_LbmFp64(benchmark::State& st) { run_lbm(st, "fp64", gpu::Storage::fp64, false, false, 304); }
void BM_LbmFp64TauField(benchmark::State& st) { run_lbm(st, "fp64+tau", gpu::Storage::fp64, true, false, 312); }
void BM_LbmFp64ForceField(benchmark::State& st) { run_lbm(st, "fp64+force", gpu::Storage::fp64, false, true, 328); }
void BM_LbmFp32Storage(benchmark::State& st) { run_lbm(st, "fp32-storage", gpu::Storage::fp32, false, false, 152); }
// The coupled step's fluid pass in FP32 storage: populations 152 B, tau 8 B, force 24 B read.
void BM_LbmFp32TauForce(benchmark::State& st) { run_lbm(st, "fp32+tau+F", gpu::Storage::fp32, true, true, 184); }
// TRT (core/lbm/trt_collision.hpp): the same bytes; tau- costs one division more per node.
void BM_LbmTrtFp64(benchmark::State& st) { run_lbm(st, "trt-fp64", gpu::Storage::fp64, false, false, 304, true); }
void BM_LbmTrtFp64TauForce(benchmark::State& st) {
  run_lbm(st, "trt-fp64+tau+F", gpu::Storage::fp64, true, true, 336, true);
}
void BM_LbmFp64TauForce(benchmark::State& st) { run_lbm(st, "fp64+tau+F", gpu::Storage::fp64, true, true, 336); }
// <threads per block, blocks per SM the registers must allow, nodes per thread>
void BM_Fp32Shape128(benchmark::State& st) { run_shape<gpu::LaunchShape<128, 1, 1>>(st, "fp32 128/-/1"); }
void BM_Fp32Shape128x6(benchmark::State& st) { run_shape<gpu::LaunchShape<128, 6, 1>>(st, "fp32 128/6/1"); }
void BM_Fp32Shape128x8(benchmark::State& st) { run_shape<gpu::LaunchShape<128, 8, 1>>(st, "fp32 128/8/1"); }
void BM_Fp32Shape256x4(benchmark::State& st) { run_shape<gpu::LaunchShape<256, 4, 1>>(st, "fp32 256/4/1"); }
void BM_Fp32Shape128n2(benchmark::State& st) { run_shape<gpu::LaunchShape<128, 1, 2>>(st, "fp32 128/-/2"); }
void BM_Fp32Shape64n2(benchmark::State& st) { run_shape<gpu::LaunchShape<64, 1, 2>>(st, "fp32 64/-/2"); }
// FP32 arithmetic on the shifted populations (core/lbm/bgk_shifted.hpp), FluidX3D's FP32/FP32
void BM_Fp32Arith128(benchmark::State& st) { run_shape<gpu::LaunchShape<128, 1, 1>, true>(st, "fp32a 128/-/1"); }
void BM_Fp32Arith128x8(benchmark::State& st) { run_shape<gpu::LaunchShape<128, 8, 1>, true>(st, "fp32a 128/8/1"); }
void BM_Fp32Arith256x4(benchmark::State& st) { run_shape<gpu::LaunchShape<256, 4, 1>, true>(st, "fp32a 256/4/1"); }
const char* const kShapes[] = {"fp32 128/-/1", "fp32 128/6/1", "fp32 128/8/1", "fp32 256/4/1", "fp32 128/-/2",
                               "fp32 64/-/2",  "fp32a 128/-/1", "fp32a 128/8/1", "fp32a 256/4/1"};
}  // namespace

BENCHMARK(BM_Copy16)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LbmFp64)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LbmFp64TauField)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LbmFp64ForceField)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LbmFp32Storage)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LbmFp32TauForce)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LbmFp64TauForce)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LbmTrtFp64)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LbmTrtFp64TauForce)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fp32Shape128)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fp32Shape128x6)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fp32Shape128x8)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fp32Shape256x4)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fp32Shape128n2)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fp32Shape64n2)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fp32Arith128)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fp32Arith128x8)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fp32Arith256x4)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  std::string why;
  if (!gpu::device_available(&why)) {
    std::printf("bench_gpu_lbm: skipped, %s\n", why.c_str());
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  rbc::bench::add_provenance_context(gpu::device_description());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const double copy_gbs = g_results["copy16"].bytes_per_node * kGrid.nodes() / (g_results["copy16"].ms_per_step * 1e-3) * 1e-9;
  std::printf("\nGPU LBM, %dx%dx%d (%.1f M nodes), %s, build: %s\n", kGrid.nx, kGrid.ny, kGrid.nz, kGrid.nodes() * 1e-6,
              gpu::device_description().c_str(), gpu::build_policy().c_str());
  std::printf("timing: CUDA events, %d warm-up, median of %d repeats of %d steps\n", kWarm, kRepeats, kSteps);
  std::printf("  %-16s %10s %8s %10s %10s %9s\n", "variant", "ms/step", "B/node", "MLUPS", "GB/s", "of copy");
  std::printf("  %-16s %10.4f %8.0f %10s %10.1f %8.1f%%\n", "copy16", g_results["copy16"].ms_per_step,
              g_results["copy16"].bytes_per_node, "-", copy_gbs, 100.0);
  for (const char* k : {"fp64", "fp64+tau", "fp64+force", "fp32-storage", "fp32+tau+F", "fp64+tau+F", "trt-fp64", "trt-fp64+tau+F"}) {
    const Result& r = g_results[k];
    const double gbs = r.bytes_per_node * kGrid.nodes() / (r.ms_per_step * 1e-3) * 1e-9;
    std::printf("  %-16s %10.4f %8.0f %10.0f %10.1f %8.1f%%\n", k, r.ms_per_step, r.bytes_per_node,
                kGrid.nodes() / (r.ms_per_step * 1e-3) * 1e-6, gbs, 100 * gbs / copy_gbs);
  }
  std::printf("FP32-storage launch shapes (threads/block, blocks/SM the registers allow, nodes/thread;\n"
              "bare step, each bit for bit the default shape 128/-/1; the solver's FP32 shape is 128/8/1;\n"
              "fp32a: FP32 arithmetic on the shifted populations, its deviation from FP64 arithmetic beside it):\n");
  for (const char* k : kShapes) {
    if (!g_results.count(k)) {
      std::printf("  %-16s not timed (see the error above)\n", k);
      continue;
    }
    const Result& r = g_results[k];
    const double gbs = r.bytes_per_node * kGrid.nodes() / (r.ms_per_step * 1e-3) * 1e-9;
    std::printf("  %-16s %10.4f %8.0f %10.0f %10.1f %8.1f%%", k, r.ms_per_step, r.bytes_per_node,
                kGrid.nodes() / (r.ms_per_step * 1e-3) * 1e-6, gbs, 100 * gbs / copy_gbs);
    if (g_deviation.count(k)) std::printf("   deviation %.2e of max |g| after 3 steps", g_deviation[k]);
    std::printf("\n");
  }
  return 0;
}
