// CPU LBM throughput (the reference's plain loops and the fast CPU backend) beside a copy kernel in the same process.
// Byte model (docs/performance.md): a two-lattice D3Q19 FP64 step reads and writes 19 doubles per
// node, 2 * 19 * 8 = 304 B/node; uniform tau and no force add nothing. Flop model: ~ 270
// flop/node (moments 76, equilibria 19 x 11, relaxation 19 x 3). The copy kernel moves the same
// 152 B/node in and out (read + write counted), with the same threads.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <vector>

#include "benchmarks/bench_provenance.hpp"
#include "core/lbm/d3q19.hpp"
#include "reference/lbm_solver.hpp"
#ifdef RBC_HAVE_FAST_CPU
#include "cpu/fast_lbm_solver.hpp"
#endif
#include "core/run/run_driver.hpp"

using namespace rbc;

namespace {
// 3.5 M nodes: the two lattices take 1.08 GB, twice the 512 MB L3 of the EPYC host this was
// tuned on, so both the copy kernel and the LBM step stream from DRAM.
const Grid kGrid{192, 96, 192};
constexpr double kBytesPerNode = 2 * 19 * 8;
std::map<int, double> g_copy_gbs;  // threads -> copy GB/s measured in this process
struct Interleaved {
  double fraction, lbm_gbs, copy_gbs, nt_copy_gbs, nt_fraction;
};
std::map<int, Interleaved> g_interleaved;  // threads -> medians of back-to-back pairs

// STREAM "copy" b[k] = a[k] with ordinary cached stores, like the LBM step's stores. GCC would
// otherwise turn the loop into memmove, whose non-temporal stores skip the write-allocate read
// that every ordinary store pays, and the two kernels would not count bytes alike.
__attribute__((optimize("no-tree-loop-distribute-patterns"))) void copy_array(const double* a, double* b,
                                                                              std::size_t n) {
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) b[k] = a[k];
}

// The same copy with non-temporal stores (glibc memcpy streams arrays this large): it moves
// only the 16 B/element it is credited with, as the LBM step's streaming stores do. Printed
// beside the STREAM-style copy so the reader sees both ceilings.
void copy_array_streaming(const double* a, double* b, std::size_t n) {
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::size_t k0 = n * t / nt, k1 = n * (t + 1) / nt;
    std::memcpy(b + k0, a + k0, (k1 - k0) * sizeof(double));
  }
}

void BM_CopyKernel(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  omp_set_num_threads(threads);
  const std::size_t n = d3q19::Q * kGrid.nodes();
  std::vector<double> a(n), b(n);
#pragma omp parallel for schedule(static)  // first touch by the threads that use the pages
  for (std::size_t k = 0; k < n; ++k) a[k] = 1.0, b[k] = 0.0;
  for (auto _ : st) {
    copy_array(a.data(), b.data(), n);
    benchmark::DoNotOptimize(b.data());
    std::swap(a, b);
  }
  const double bytes = 2.0 * n * sizeof(double) * st.iterations();
  st.counters["GB/s"] = benchmark::Counter(bytes * 1e-9, benchmark::Counter::kIsRate);
  st.counters["B/node"] = kBytesPerNode;
}

// The readable reference (plain loops) and the fast CPU backend derived from it (the same bits).
template <class Solver>
void BM_LbmStep(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  omp_set_num_threads(threads);
  Solver s(kGrid, 1.0);
  run::initialise_at_rest(s);
  for (int k = 0; k < 2; ++k) s.step({0.01, -0.01});  // warm-up: first touch, page faults
  for (auto _ : st) s.step({0.01, -0.01});
  const double lups = static_cast<double>(kGrid.nodes()) * st.iterations();
  st.counters["MLUPS"] = benchmark::Counter(lups * 1e-6, benchmark::Counter::kIsRate);
  st.counters["GB/s"] = benchmark::Counter(lups * kBytesPerNode * 1e-9, benchmark::Counter::kIsRate);
  st.counters["B/node"] = kBytesPerNode;
  st.counters["flop/node"] = 270;
}

// The backend a CPU run uses by default (--backend cpu).
#ifdef RBC_HAVE_FAST_CPU
using FastSolver = cpu::FastLbmSolver;
#else
using FastSolver = reference::LbmSolver;
#endif

// The shared machine's bandwidth drifts between benchmarks (the copy kernel alone varies by 40%
// from run to run), so the fraction is also measured interleaved: each repetition times one copy
// and one LBM step back to back, and the counter is the median of the per-pair fractions.
void BM_InterleavedFraction(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  omp_set_num_threads(threads);
  const std::size_t n = d3q19::Q * kGrid.nodes();
  std::vector<double> a(n), b(n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) a[k] = 1.0, b[k] = 0.0;
  FastSolver s(kGrid, 1.0);
  run::initialise_at_rest(s);
  for (int k = 0; k < 2; ++k) s.step({0.01, -0.01});
  std::vector<double> fractions, lbm_gbs, copy_gbs, nt_gbs, nt_fractions;
  const auto gbs = [](double bytes, auto t0, auto t1) {
    return bytes / std::chrono::duration<double>(t1 - t0).count() * 1e-9;
  };
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    copy_array(a.data(), b.data(), n);
    const auto t1 = std::chrono::steady_clock::now();
    s.step({0.01, -0.01});
    const auto t2 = std::chrono::steady_clock::now();
    copy_array_streaming(b.data(), a.data(), n);
    const auto t3 = std::chrono::steady_clock::now();
    const double copy = gbs(2.0 * n * sizeof(double), t0, t1);
    const double lbm = gbs(kGrid.nodes() * kBytesPerNode, t1, t2);
    const double nt = gbs(2.0 * n * sizeof(double), t2, t3);
    copy_gbs.push_back(copy);
    lbm_gbs.push_back(lbm);
    nt_gbs.push_back(nt);
    fractions.push_back(lbm / copy);
    nt_fractions.push_back(lbm / nt);
    benchmark::DoNotOptimize(a.data());
    benchmark::DoNotOptimize(b.data());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  st.counters["fraction"] = median(fractions);
  st.counters["LBM GB/s"] = median(lbm_gbs);
  st.counters["copy GB/s"] = median(copy_gbs);
  st.counters["NT copy GB/s"] = median(nt_gbs);
  g_interleaved[threads] = {median(fractions), median(lbm_gbs), median(copy_gbs), median(nt_gbs),
                            median(nt_fractions)};
}

// Reports the fraction of the copy bandwidth once both have run (Google Benchmark runs
// registered benchmarks in order: copy first).
class RooflineReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      const auto it = r.counters.find("GB/s");
      if (it == r.counters.end()) continue;
      const int threads = std::atoi(r.run_name.args.c_str());
      if (r.run_name.function_name == "BM_CopyKernel") g_copy_gbs[threads] = it->second.value;
      if (r.run_name.function_name == "BM_ReferenceLbmStep" && g_copy_gbs.count(threads))
        lines_.push_back({threads, r.counters.at("MLUPS").value, it->second.value, g_copy_gbs[threads]});
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nreference LBM vs copy roofline (%dx%dx%d = %.2f M nodes, FP64, 304 B/node, %.2f GB moved per step):\n",
                kGrid.nx, kGrid.ny, kGrid.nz, kGrid.nodes() * 1e-6, kGrid.nodes() * kBytesPerNode * 1e-9);
    std::printf("  %7s %10s %12s %12s %10s\n", "threads", "MLUPS", "LBM GB/s", "copy GB/s", "fraction");
    for (const auto& l : lines_)
      std::printf("  %7d %10.2f %12.2f %12.2f %9.1f%%\n", l.threads, l.mlups, l.gbs, l.copy, 100 * l.gbs / l.copy);
    std::printf("interleaved (copy, step, streaming copy back to back; medians of 31 triples):\n");
    std::printf("  %7s %12s %12s %10s %15s %12s\n", "threads", "LBM GB/s", "copy GB/s", "fraction",
                "NT copy GB/s", "of NT copy");
    for (const auto& [t, v] : g_interleaved)
      std::printf("  %7d %12.2f %12.2f %9.1f%% %15.2f %11.1f%%\n", t, v.lbm_gbs, v.copy_gbs,
                  100 * v.fraction, v.nt_copy_gbs, 100 * v.nt_fraction);
  }

 private:
  struct Line {
    int threads;
    double mlups, gbs, copy;
  };
  std::vector<Line> lines_;
};
}  // namespace

BENCHMARK(BM_CopyKernel)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();
BENCHMARK(BM_LbmStep<reference::LbmSolver>)->Name("BM_ReferenceLbmStep")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
#ifdef RBC_HAVE_FAST_CPU
BENCHMARK(BM_LbmStep<cpu::FastLbmSolver>)->Name("BM_FastCpuLbmStep")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
#endif
BENCHMARK(BM_InterleavedFraction)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(31)->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  rbc::bench::add_provenance_context("host CPU");
  RooflineReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
  return 0;
}
