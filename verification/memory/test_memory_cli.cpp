// Memory through the command line (docs/memory.md): a scene that cannot fit is refused before
// anything is allocated or written (exit 2, the keys that drive the need named, the run directory
// absent or as it was); within 10% of the limit the run warns and goes on; an allocation that
// fails anyway is reported with the same figures and leaves no file (exit 1); and the host
// estimate is within 5% of the peak resident memory of three short runs on each CPU backend.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/memory/memory_model.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "verification/reliability/file_text.hpp"

namespace fs = std::filesystem;
using rbc::test::slurp;
using rbc::test::spit;

namespace {

struct Child {
  int rc = -1;
  std::string out;       // stdout and stderr
  double peak_rss = 0;   // bytes: the child's ru_maxrss (the VmHWM it ended with)
  double seconds = 0;
};

// argv[0] is run as it is (no shell), with env added to the environment; wait4 gives its rusage.
Child run_child(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env = {}) {
  const fs::path log = fs::temp_directory_path() / ("rbcrheo_mem_" + std::to_string(::getpid()) + "_" +
                                                    ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                                                    ".log");
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    ::execv(a[0], a.data());
    ::_exit(127);
  }
  Child c;
  int st = 0;
  rusage ru{};
  ::wait4(pid, &st, 0, &ru);
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  c.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  c.peak_rss = 1024.0 * ru.ru_maxrss;  // KiB on Linux (getrusage(2))
  c.out = slurp(log);
  return c;
}

std::vector<std::string> rbcrheo(std::vector<std::string> args) {
  args.insert(args.begin(), RBCRHEO_EXE);
  return args;
}
// The same under `ulimit -v KiB` (RLIMIT_AS), by a bash -c wrapper that execs rbcrheo.
std::vector<std::string> under_ulimit(double bytes, const std::vector<std::string>& args) {
  std::string cmd = "ulimit -v " + std::to_string(static_cast<long long>(bytes / 1024)) + " && exec '" RBCRHEO_EXE "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  return {"/bin/bash", "-c", cmd};
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rbcrheo_mem_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// `rbcrheo info SCENE --json --backend B`: host_memory_gb, in bytes (the binary's own backend,
// the fast CPU solver or the reference's loops where it has none).
double info_host_bytes(const std::string& scene, const std::string& backend) {
  const Child c = run_child(rbcrheo({"info", scene, "--json", "--backend", backend}));
  const auto at = c.out.find("\"host_memory_gb\":");
  if (c.rc != 0 || at == std::string::npos) return -1;
  return 1e9 * std::strtod(c.out.c_str() + at + 17, nullptr);
}

// 262,144,000 lattice nodes at a0 = 16: 88 GB on the fast CPU solver (336 B/node: f*, f*_next and
// the oscillatory run's velocity profile, in the time loop).
const char* kHuge = "name = \"huge\"\n[domain]\na0_nodes = 16\nH = 40.0\nLx = 40.0\nLz = 40.0\n[output]\nvtk = false\n";

// The three scenes of the peak test, a handful of steps each (docs/memory.md, "Measured"):
// cell-free 64^3 (its peak: the time loop, f* and f*_next); one capsule at a0 = 8 with the final VTK snapshot
// (the time loop with the snapshot's copies); 100 RBCs at mesh level 2 with time-series rows (the
// time loop with the membrane arrays and the observables).
const char* kCellFree = "name = \"free\"\n[domain]\na0_nodes = 8\nH = 8.0\nLx = 8.0\nLz = 8.0\n[shear]\nt_end = 0.002\n"
                        "[output]\nvtk = false\n";
const char* kCapsule = "name = \"capsule\"\n[domain]\na0_nodes = 8\nH = 6.0\nLx = 6.0\nLz = 6.0\n[shear]\nt_end = 0.002\n"
                       "[cells]\ncount = 1\n[output]\nvtk = true\n";
const char* kHundred = "name = \"hundred\"\n[domain]\na0_nodes = 4\nH = 8.0\nLx = 16.0\nLz = 16.0\n[shear]\n"
                       "mode = \"steady\"\nt_end = 0.01\nsample_interval = 0.0025\n[cells]\ncount = 100\n"
                       "mesh_level = 2\n[output]\nvtk = false\n";

// Runs a scene on both CPU backends; the estimate is within 5% of the peak resident memory.
// 5%: the brief's bound for the model; the arrays it counts are exact, what remains is the
// program's size and freed heap memory malloc keeps, a few MB (measured within 2.4%,
// docs/memory.md, "Measured").
void expect_estimate_near_peak(const std::string& name, const char* toml) {
  const fs::path d = scratch(name);
  const std::string scene = (d / "scene.toml").string();
  spit(scene, toml);
  for (const std::string backend : {"cpu", "reference"}) {
    const double estimate = info_host_bytes(scene, backend);
    ASSERT_GT(estimate, 0) << backend;
    const Child c = run_child(rbcrheo({"run", scene, "--backend", backend, "--quiet", "--out", (d / backend).string()}));
    ASSERT_EQ(c.rc, 0) << c.out;
    std::printf("[ memory   ] %s --backend %s: estimate %.1f MB, peak resident (VmHWM) %.1f MB, %+.2f%% (%.1f s)\n",
                name.c_str(), backend.c_str(), estimate * 1e-6, c.peak_rss * 1e-6, 100 * (estimate / c.peak_rss - 1),
                c.seconds);
    EXPECT_NEAR(estimate, c.peak_rss, 0.05 * c.peak_rss) << backend;
  }
  fs::remove_all(d);
}

}  // namespace

// Under `ulimit -v` 4 GB the 128 GB scene exits 2 at once: the message names the need, the limit
// and the keys; the run directory is never made; the process never grew (its peak resident
// memory stays that of the program: 64 MB is ten times rbcrheo info's, and 2,000 times less than
// allocating the lattice would take).
TEST(MemoryCli, TooLargeSceneIsRefusedUnderUlimitBeforeAllocating) {
  const fs::path d = scratch("huge");
  spit(d / "huge.toml", kHuge);
  const fs::path out = d / "out";
  const Child c = run_child(under_ulimit(4e9, {"run", (d / "huge.toml").string(), "--out", out.string()}));
  EXPECT_EQ(c.rc, 2) << c.out;
  for (const char* k : {"rbcrheo: error: not enough memory", "88.09 GB of host memory", "--backend cpu",
                        "RLIMIT_AS (ulimit -v)", "domain.a0_nodes = 16", "domain.Lx x H x Lz = 40 x 40 x 40 a0",
                        "cells.count = 0", "cells.phi = 0", "allowed:"})
    EXPECT_NE(c.out.find(k), std::string::npos) << k << " in " << c.out;
  EXPECT_EQ(c.out.find("bad_alloc"), std::string::npos) << c.out;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_LT(c.peak_rss, 64e6);
  fs::remove_all(d);
}

// RBCRHEO_MEMORY_LIMIT_BYTES: the same refusal on any machine, for run and for resume; an empty
// --out stays empty, a run directory to resume stays as it was.
TEST(MemoryCli, InjectedLimitRefusesRunAndResumeAndWritesNothing) {
  const fs::path d = scratch("inject");
  spit(d / "free.toml", kCellFree);
  const fs::path out = d / "out";
  fs::create_directories(out);
  const std::vector<std::pair<std::string, std::string>> limit = {{"RBCRHEO_MEMORY_LIMIT_BYTES", "50000000"}};
  Child c = run_child(rbcrheo({"run", (d / "free.toml").string(), "--out", out.string()}), limit);
  EXPECT_EQ(c.rc, 2) << c.out;
  for (const char* k : {"not enough memory", "RBCRHEO_MEMORY_LIMIT_BYTES: 50.0 MB", "262,144 lattice nodes",
                        "domain.a0_nodes = 8", "domain.Lx x H x Lz = 8 x 8 x 8 a0"})
    EXPECT_NE(c.out.find(k), std::string::npos) << k << " in " << c.out;
  EXPECT_TRUE(fs::is_empty(out));
  // A run directory to resume (its scene.toml, no checkpoint yet): refused before it is read.
  spit(out / "scene.toml", slurp(d / "free.toml"));
  c = run_child(rbcrheo({"resume", out.string()}), limit);
  EXPECT_EQ(c.rc, 2) << c.out;
  EXPECT_NE(c.out.find("not enough memory"), std::string::npos) << c.out;
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator{}), 1);
  // A value that is no number of bytes is refused by name.
  c = run_child(rbcrheo({"run", (d / "free.toml").string(), "--out", (d / "x").string()}),
                {{"RBCRHEO_MEMORY_LIMIT_BYTES", "4GB"}});
  EXPECT_EQ(c.rc, 2) << c.out;
  EXPECT_NE(c.out.find("RBCRHEO_MEMORY_LIMIT_BYTES = \"4GB\""), std::string::npos) << c.out;
  EXPECT_FALSE(fs::exists(d / "x"));
  fs::remove_all(d);
}

// A need at 95% of the limit warns and runs; at 105% it is refused, unless RBCRHEO_MEMORY_CHECK=warn
// (then it warns and runs: the injected limit binds nothing). The need is the estimate less the
// program, resident before the check (core/memory/memory_check.cpp).
TEST(MemoryCli, WithinTenPercentWarnsAndRuns) {
  const fs::path d = scratch("warn");
  spit(d / "free.toml", kCellFree);
  const auto s = rbc::scene::load_scene(d / "free.toml");
  const auto e = rbc::memory::host_memory_estimate(s, rbc::derive_units(s), "reference");
  const double need = e.total - e.program;
  auto limit = [](double bytes) {
    return std::vector<std::pair<std::string, std::string>>{
        {"RBCRHEO_MEMORY_LIMIT_BYTES", std::to_string(static_cast<long long>(bytes))}};
  };
  const std::vector<std::string> args = {"run", (d / "free.toml").string(), "--backend", "reference", "--quiet"};
  auto with_out = [&](const std::string& o) {
    auto a = rbcrheo(args);
    a.insert(a.end(), {"--out", (d / o).string()});
    return a;
  };
  Child c = run_child(with_out("close"), limit(need / 0.95));
  EXPECT_EQ(c.rc, 0) << c.out;
  EXPECT_NE(c.out.find("warning: memory: the scene needs about"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("within 10% of the limit"), std::string::npos) << c.out;
  EXPECT_TRUE(fs::exists(d / "close" / "summary.json"));
  c = run_child(with_out("over"), limit(need / 1.05));
  EXPECT_EQ(c.rc, 2) << c.out;
  EXPECT_FALSE(fs::exists(d / "over"));
  auto env = limit(need / 1.05);
  env.emplace_back("RBCRHEO_MEMORY_CHECK", "warn");
  c = run_child(with_out("forced"), env);
  EXPECT_EQ(c.rc, 0) << c.out;
  EXPECT_NE(c.out.find("RBCRHEO_MEMORY_CHECK=warn, so the run goes on"), std::string::npos) << c.out;
  fs::remove_all(d);
}

// An allocation that fails after the check (here: RBCRHEO_MEMORY_CHECK=warn and `ulimit -v` at
// the estimate, below the time loop's address space but above the initial state's, since level-3
// membranes outweigh the lattice): exit 1, the figures and keys named, no bare std::bad_alloc,
// and the run directory the run had made and written into is gone.
TEST(MemoryCli, AllocationThatFailsAnywayLeavesNoFiles) {
  const fs::path d = scratch("fault");
  std::string toml = kHundred;
  toml.replace(toml.find("mesh_level = 2"), 14, "mesh_level = 3");
  spit(d / "hundred.toml", toml);
  const std::string scene = (d / "hundred.toml").string();
  const double estimate = info_host_bytes(scene, "cpu");
  ASSERT_GT(estimate, 0);
  const fs::path out = d / "out";
  const Child c = run_child(under_ulimit(estimate, {"run", scene, "--quiet", "--out", out.string()}),
                            {{"RBCRHEO_MEMORY_CHECK", "warn"}});
  EXPECT_EQ(c.rc, 1) << c.out;
  for (const char* k : {"rbcrheo: failure: out of memory: an allocation failed (std::bad_alloc)",
                        "of host memory (--backend cpu", "the run directory " , "was removed",
                        "domain.a0_nodes = 4", "cells.count = 100", "cells.mesh_level = 3"})
    EXPECT_NE(c.out.find(k), std::string::npos) << k << " in " << c.out;
  EXPECT_EQ(c.out.find("rbcrheo: failure: std::bad_alloc"), std::string::npos) << c.out;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(d);
}

TEST(MemoryCli, EstimateIsWithinFivePercentOfThePeakCellFree) { expect_estimate_near_peak("cell-free", kCellFree); }
TEST(MemoryCli, EstimateIsWithinFivePercentOfThePeakOneCapsule) { expect_estimate_near_peak("capsule", kCapsule); }
TEST(MemoryCli, EstimateIsWithinFivePercentOfThePeakHundredCells) { expect_estimate_near_peak("hundred", kHundred); }

// `rbcrheo info` prints both estimates and the GPU time estimate (core/memory/gpu_time_estimate.hpp);
// --json has host_memory_gb for the backend asked, gpu_memory_gb and gpu_minutes_estimate.
TEST(MemoryCli, InfoPrintsHostAndDeviceEstimates) {
  const fs::path d = scratch("info");
  spit(d / "capsule.toml", kCapsule);
  Child c = run_child(rbcrheo({"info", (d / "capsule.toml").string()}));
  EXPECT_EQ(c.rc, 0) << c.out;
  for (const char* k : {"host memory estimate [GB]", "--backend cpu:", "membrane nodes (1 cell of 2,562)",
                        "GPU memory estimate [GB]", "GPU time estimate [min]", "gpu.precision = fp64"})
    EXPECT_NE(c.out.find(k), std::string::npos) << k << " in " << c.out;
  c = run_child(rbcrheo({"info", (d / "capsule.toml").string(), "--json", "--backend", "reference"}));
  EXPECT_EQ(c.rc, 0) << c.out;
  for (const char* k : {"\"gpu_memory_gb\":", "\"gpu_minutes_estimate\":", "\"host_memory_gb\":",
                        "\"host_memory_backend\":\"reference\""})
    EXPECT_NE(c.out.find(k), std::string::npos) << k << " in " << c.out;
  c = run_child(rbcrheo({"info", (d / "capsule.toml").string(), "--backend", "quantum"}));
  EXPECT_EQ(c.rc, 2) << c.out;
  fs::remove_all(d);
}
