// The promises of docs/reliability.md through the command line: a failed write of any output file
// exits 1 naming the file and the cause, with no summary.json and no temporary left; a damaged
// checkpoint is refused (exit 2, the run directory unchanged) or, when only the newer one is,
// the resume falls back to the older and ends identical to the run that never stopped; a
// finished run's resume changes nothing; --out never mixes two runs; SIGTERM / SIGINT stop a
// run with a checkpoint and exit 3, and the resume ends byte for byte as the uninterrupted run.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "verification/reliability/file_text.hpp"

namespace fs = std::filesystem;

namespace {

struct Cmd {
  int rc;
  std::string out;  // stdout and stderr
};

using rbc::test::slurp;
using rbc::test::spit;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rbcrheo_rel_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// env: "NAME=value " assignments put before the command (a shell runs it).
Cmd rbcrheo(const std::string& args, const std::string& env = "") {
  const fs::path log = fs::temp_directory_path() /
                       ("rbcrheo_rel_" + std::to_string(::getpid()) + "_" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".log");
  const int st = std::system((env + std::string(RBCRHEO_EXE) + " " + args + " > '" + log.string() + "' 2>&1").c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(log)};
}

// Every file of a run directory and its bytes: "unchanged" is equality of two of these.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir)) m[e.path().filename().string()] = slurp(e.path());
  return m;
}
bool has_temporary(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

// The default scene's RBC in SAOS at f_in = 2 for one strain unit (480 steps, 2 periods): every
// file a run writes, VTK and a checkpoint (at step 240) included.
const std::string kAllFiles = "run default --set shear.f_in=2 --set shear.t_end=1 --set output.vtk=true "
                              "--set output.checkpoint_interval=0.5 --threads 1 --quiet ";

}  // namespace

// A write that fails (injected ENOSPC, RBCRHEO_TEST_WRITE_FAULT) in any output file: exit 1, the
// message names the file and strerror, no summary.json, no temporary file left.
TEST(ReliabilityCli, AFailedWriteOfAnyFileStopsTheRun) {
  const fs::path d = scratch("writes");
  Cmd c = rbcrheo(kAllFiles + "--out " + (d / "good").string());
  ASSERT_EQ(c.rc, 0) << c.out;
  const char* files[] = {"scene.toml",   "cells_initial.csv", "timeseries.csv", "checkpoint.bin",
                         "fields_000000.vti", "cells_000000.vtp", "fields.pvd", "profile.csv",
                         "phi_y.csv",    "summary.json"};
  for (const char* f : files) ASSERT_TRUE(fs::exists(d / "good" / f)) << f << " is not written by the scene";
  for (const char* f : files) {
    const fs::path out = d / (std::string("fail_") + f);
    c = rbcrheo(kAllFiles + "--out " + out.string(), std::string("RBCRHEO_TEST_WRITE_FAULT=") + f + " ");
    EXPECT_EQ(c.rc, 1) << f << ": " << c.out;
    EXPECT_NE(c.out.find("cannot write " + (out / f).string()), std::string::npos) << f << ": " << c.out;
    EXPECT_NE(c.out.find("No space left on device"), std::string::npos) << f << ": " << c.out;
    EXPECT_FALSE(fs::exists(out / "summary.json")) << f;
    if (std::string(f) != "timeseries.csv") EXPECT_FALSE(fs::exists(out / f)) << f << " half-written";
    EXPECT_FALSE(has_temporary(out)) << f;
  }
  fs::remove_all(d);
}

// Both checkpoints damaged: exit 2 naming each file and the block whose checksum failed, the run
// directory unchanged. The older one whole again: the resume says it falls back, goes on from
// step 240, and ends with the uninterrupted run's timeseries.csv and phi_y.csv, byte for byte.
TEST(ReliabilityCli, DamagedCheckpointIsRefusedOrTheOlderOneUsed) {
  const fs::path d = scratch("damaged"), a = d / "a", b = d / "b";
  const std::string common = "run default --set shear.t_end=1 --set output.vtk=false --threads 1 --quiet ";
  ASSERT_EQ(rbcrheo(common + "--out " + a.string()).rc, 0);
  ASSERT_EQ(rbcrheo(common + "--set output.checkpoint_interval=0.25 --out " + b.string()).rc, 0);
  fs::remove(b / "summary.json");  // as if stopped after its last checkpoint (step 360)
  const std::string newer = slurp(b / "checkpoint.bin"), older = slurp(b / "checkpoint.prev.bin");
  std::string bad_newer = newer, bad_older = older;
  bad_newer[newer.size() / 2] ^= 0x08;  // inside the populations
  bad_older[60] ^= 0x08;                // inside the scene's text
  spit(b / "checkpoint.bin", bad_newer);
  spit(b / "checkpoint.prev.bin", bad_older);
  const auto before = contents(b);
  Cmd c = rbcrheo("resume " + b.string() + " --quiet --threads 1");
  EXPECT_EQ(c.rc, 2) << c.out;
  EXPECT_NE(c.out.find((b / "checkpoint.bin").string() + ": checksum of block FLUI"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find((b / "checkpoint.prev.bin").string() + ": checksum of block SCEN"), std::string::npos) << c.out;
  EXPECT_EQ(contents(b), before) << "a refused resume changed the run directory";
  // A checkpoint of another format version: refused, named.
  std::string v1 = newer;
  v1[8] = 1;
  spit(b / "checkpoint.bin", v1);
  c = rbcrheo("resume " + b.string() + " --quiet --threads 1");
  EXPECT_EQ(c.rc, 2) << c.out;
  EXPECT_NE(c.out.find("format version 1"), std::string::npos) << c.out;
  // Only the newer one damaged: fall back.
  spit(b / "checkpoint.bin", bad_newer);
  spit(b / "checkpoint.prev.bin", older);
  c = rbcrheo("resume " + b.string() + " --quiet --threads 1");
  ASSERT_EQ(c.rc, 0) << c.out;
  EXPECT_NE(c.out.find("going on from " + (b / "checkpoint.prev.bin").string()), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("resumed at step 240"), std::string::npos) << c.out;
  for (const char* f : {"timeseries.csv", "phi_y.csv"}) EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  c = rbcrheo("compare " + b.string() + " " + a.string());
  EXPECT_EQ(c.rc, 0) << c.out;
  fs::remove_all(d);
}

// `resume` of a finished run (summary.json there): says so, exit 0, not one byte changed.
TEST(ReliabilityCli, ResumeOfAFinishedRunChangesNothing) {
  const fs::path d = scratch("finished"), r = d / "r";
  ASSERT_EQ(rbcrheo("run default --set shear.t_end=1 --set output.checkpoint_interval=0.25 --set output.vtk=false "
                    "--threads 1 --quiet --out " + r.string())
                .rc,
            0);
  const auto before = contents(r);
  const Cmd c = rbcrheo("resume " + r.string() + " --quiet --threads 1");
  EXPECT_EQ(c.rc, 0) << c.out;
  EXPECT_NE(c.out.find("has finished (summary.json is there): nothing to do"), std::string::npos) << c.out;
  EXPECT_EQ(c.out.find("resumed at step"), std::string::npos) << c.out;
  EXPECT_EQ(contents(r), before);
  fs::remove_all(d);
}

// `run --out DIR` on an earlier run: exit 2 naming DIR, nothing changed; with --overwrite the
// old files are gone (no stale checkpoint beside the new run). A non-empty directory that holds
// no run is never emptied, and a file is no run directory.
TEST(ReliabilityCli, RunDirectoriesAreNeverMixed) {
  const fs::path d = scratch("mixed"), r = d / "r";
  const std::string common = "run default --set cells.count=0 --set output.vtk=false --threads 1 --quiet ";
  ASSERT_EQ(rbcrheo(common + "--set shear.t_end=1 --set output.checkpoint_interval=0.25 --out " + r.string()).rc, 0);
  ASSERT_TRUE(fs::exists(r / "checkpoint.bin"));
  const auto before = contents(r);
  Cmd c = rbcrheo(common + "--set shear.t_end=0.5 --out " + r.string());
  EXPECT_EQ(c.rc, 2) << c.out;
  EXPECT_NE(c.out.find("--out " + r.string() + ": not empty"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("--overwrite"), std::string::npos) << c.out;
  EXPECT_EQ(contents(r), before);
  c = rbcrheo(common + "--set shear.t_end=0.5 --overwrite --out " + r.string());
  ASSERT_EQ(c.rc, 0) << c.out;
  EXPECT_FALSE(fs::exists(r / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(r / "checkpoint.prev.bin"));
  EXPECT_NE(slurp(r / "scene.toml").find("t_end = 0.5"), std::string::npos);
  const fs::path other = d / "notes";
  fs::create_directories(other);
  spit(other / "notes.txt", "mine\n");
  c = rbcrheo(common + "--set shear.t_end=0.5 --overwrite --out " + other.string());
  EXPECT_EQ(c.rc, 2) << c.out;
  EXPECT_NE(c.out.find("holds no scene.toml"), std::string::npos) << c.out;
  EXPECT_EQ(slurp(other / "notes.txt"), "mine\n");
  c = rbcrheo(common + "--set shear.t_end=0.5 --out " + (other / "notes.txt").string());
  EXPECT_EQ(c.rc, 2) << c.out;
  EXPECT_NE(c.out.find("not a directory"), std::string::npos) << c.out;
  fs::create_directories(d / "empty");  // an empty directory is fine
  EXPECT_EQ(rbcrheo(common + "--set shear.t_end=0.5 --out " + (d / "empty").string()).rc, 0);
  fs::remove_all(d);
}

// A run in the background is sent SIGTERM (checkpoint_interval = 0: no checkpoint otherwise) or
// SIGINT (checkpoints every 3 strain units as well) once timeseries.csv holds some rows: it exits 3
// with a checkpoint and no summary.json; `resume` ends with the uninterrupted run's timeseries.csv
// and phi_y.csv, byte for byte (`rbcrheo compare` exit 0 too). The default scene's RBC, 10 strain
// units (4,800 steps, a row every 24); the signal comes after about 20 of the 200 rows.
TEST(ReliabilityCli, SignalStopsWithACheckpointAndResumesIdentically) {
  const fs::path d = scratch("signal"), a = d / "a";
  const std::vector<std::string> common = {"run", "default", "--set", "shear.t_end=10", "--set", "output.vtk=false",
                                           "--threads", "1"};
  std::string line;
  for (const auto& s : common) line += s + " ";
  ASSERT_EQ(rbcrheo(line + "--quiet --out " + a.string()).rc, 0);
  for (const auto& [sig, interval] : {std::pair<int, const char*>{SIGTERM, "0"}, {SIGINT, "3"}}) {
    const fs::path b = d / (sig == SIGTERM ? "term" : "int"), log = d / (b.filename().string() + ".log");
    std::vector<std::string> args = common;
    for (const char* s : {"--set", "output.progress_seconds=0.05", "--set"}) args.push_back(s);
    args.push_back(std::string("output.checkpoint_interval=") + interval);
    args.push_back("--out");
    args.push_back(b.string());
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::signal(SIGTERM, SIG_DFL);  // not ignored, whatever started the test (a background job ignores SIGINT)
      ::signal(SIGINT, SIG_DFL);
      std::vector<char*> argv = {const_cast<char*>(RBCRHEO_EXE)};
      for (auto& s : args) argv.push_back(s.data());
      argv.push_back(nullptr);
      ::execv(RBCRHEO_EXE, argv.data());
      ::_exit(127);
    }
    int status = 0;
    bool exited = false;
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::error_code ec;
      if (fs::file_size(b / "timeseries.csv", ec) > 3000 && !ec) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_FALSE(exited) << "the run ended before the signal: " << slurp(log);
    ::kill(pid, sig);
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << slurp(log);
    EXPECT_EQ(WEXITSTATUS(status), 3) << slurp(log);
    EXPECT_NE(slurp(log).find(sig == SIGTERM ? "stopped by SIGTERM" : "stopped by SIGINT"), std::string::npos)
        << slurp(log);
    EXPECT_TRUE(fs::exists(b / "checkpoint.bin"));
    EXPECT_FALSE(fs::exists(b / "summary.json"));
    const Cmd c = rbcrheo("resume " + b.string() + " --quiet --threads 1");
    ASSERT_EQ(c.rc, 0) << c.out;
    const auto at = c.out.find("resumed at step ");
    ASSERT_NE(at, std::string::npos) << c.out;
    const long long step = std::atoll(c.out.c_str() + at + 16);
    EXPECT_GT(step, 0);
    EXPECT_LT(step, 4800);
    for (const char* f : {"timeseries.csv", "phi_y.csv"}) EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
    EXPECT_EQ(rbcrheo("compare " + b.string() + " " + a.string()).rc, 0);
  }
  fs::remove_all(d);
}
