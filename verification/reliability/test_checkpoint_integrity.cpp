// Checkpoints protect themselves (core/run/checkpoint.hpp; docs/reliability.md): the file has the
// documented layout (header CRC, five tagged blocks each with its CRC-32C); one changed byte in
// any block, the header, or a cut or lengthened file is refused, naming the file and what failed;
// the last two checkpoints are kept, a failed write keeps both; a resume falls back to the older
// one when the newer fails and still ends byte for byte as the run that never stopped.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "verification/reliability/file_text.hpp"
#include "core/io/checked_file.hpp"
#include "core/io/crc32c.hpp"
#include "core/run/checkpoint.hpp"
#include "core/run/run_driver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "reference/cell_system.hpp"
#include "reference/lbm_solver.hpp"

namespace fs = std::filesystem;
using namespace rbc;

namespace {

using test::slurp;
using test::spit;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rbcrheo_integrity_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// The default scene's RBC, 1 strain (480 steps), a checkpoint every 0.25: at steps 120, 240, 360.
scene::Scene scene_with(const std::vector<std::string>& extra) {
  std::vector<std::string> sets = {"shear.t_end=1", "output.vtk=false"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return scene::load_scene("default", sets);
}

run::RunResult run_in(const scene::Scene& s, const fs::path& dir, bool resume, long long stop_after = 0) {
  omp_set_num_threads(1);  // results are thread-independent (test_cells_threads); one thread times steadily
  const auto u = derive_units(s);
  reference::LbmSolver solver(u.grid, u.tau0);
  reference::CellSystem cells(s, u);
  run::initialise_at_rest(solver);
  run::RunOptions opt{dir.string(), 1, false};
  opt.resume = resume;
  opt.stop_after_steps = stop_after;
  return run::run_scene(s, u, solver, opt, &cells);
}

std::string damaged_message(const std::string& path) {
  try {
    run::verify_checkpoint(path);
  } catch (const run::CheckpointDamaged& e) {
    return e.what();
  }
  return "";
}

long long loop_step(const fs::path& file) {  // LoopState::n, the first field of block LOOP
  const auto v = run::verify_checkpoint(file.string());
  long long n;
  std::memcpy(&n, slurp(file).data() + v.blocks.at(1).first, sizeof n);
  return n;
}

const char* kTags[] = {"SCEN", "LOOP", "FLUI", "CELL", "WALL"};

}  // namespace

// The layout of checkpoint.hpp, read by hand: magic, version 3, the header's CRC-32C, then the
// five blocks (u64 length, tag, payload, CRC-32C of tag and payload) and nothing after them.
TEST(CheckpointIntegrity, FileHasTheDocumentedLayout) {
  const fs::path d = fresh("layout");
  run_in(scene_with({"output.checkpoint_interval=0.25"}), d, false);
  const std::string f = slurp(d / "checkpoint.bin");
  ASSERT_GT(f.size(), 16u);
  EXPECT_EQ(f.substr(0, 8), std::string("RBCCKPT\0", 8));
  std::uint32_t version, hcrc;
  std::memcpy(&version, f.data() + 8, 4);
  std::memcpy(&hcrc, f.data() + 12, 4);
  EXPECT_EQ(version, 3u);
  EXPECT_EQ(hcrc, io::crc32c(f.data(), 12));
  std::size_t at = 16;
  for (const char* tag : kTags) {
    ASSERT_LE(at + 12, f.size()) << tag;
    std::uint64_t length;
    std::memcpy(&length, f.data() + at, 8);
    EXPECT_EQ(f.substr(at + 8, 4), tag);
    ASSERT_LE(at + 12 + length + 4, f.size()) << tag;
    std::uint32_t crc;
    std::memcpy(&crc, f.data() + at + 12 + length, 4);
    EXPECT_EQ(crc, io::crc32c(f.data() + at + 8, 4 + length)) << tag;
    at += 12 + length + 4;
  }
  EXPECT_EQ(at, f.size());
  EXPECT_NO_THROW(run::verify_checkpoint((d / "checkpoint.bin").string()));
  fs::remove_all(d);
}

TEST(CheckpointIntegrity, AnyChangedByteIsRefusedNamingWhatFailed) {
  const fs::path d = fresh("flip");
  run_in(scene_with({"output.checkpoint_interval=0.25"}), d, false);
  const fs::path good = d / "checkpoint.bin", bad = d / "bad.bin";
  const std::string f = slurp(good);
  const auto v = run::verify_checkpoint(good.string());
  ASSERT_EQ(v.blocks.size(), 5u);
  auto with = [&](std::string s) {
    spit(bad, s);
    return damaged_message(bad.string());
  };
  for (int k = 0; k < 5; ++k) {  // first, middle and last payload byte, and the stored CRC
    const auto [off, len] = v.blocks[k];
    ASSERT_GT(len, 0u) << kTags[k];
    for (std::uint64_t at : {off, off + len / 2, off + len - 1, off + len}) {
      std::string s = f;
      s[at] = static_cast<char>(s[at] ^ 0x01);
      const std::string msg = with(s);
      EXPECT_NE(msg.find(bad.string() + ": checksum of block " + kTags[k]), std::string::npos) << at << ": " << msg;
    }
    std::string s = f;  // the tag
    s[off - 1] = 'x';
    EXPECT_NE(with(s).find(std::string("block ") + kTags[k]), std::string::npos) << kTags[k];
    s = f;  // the length: past the end, or the wrong bytes under the checksum
    s[off - 6] = static_cast<char>(s[off - 6] ^ 0x10);
    EXPECT_NE(with(s).find(std::string("block ") + kTags[k]), std::string::npos) << kTags[k];
  }
  std::string s = f;
  s[2] = 'X';
  EXPECT_NE(with(s).find("not an rbcrheo checkpoint"), std::string::npos);
  s = f;
  s[13] = static_cast<char>(s[13] ^ 0x01);
  EXPECT_NE(with(s).find("checksum of the header"), std::string::npos) << with(s);
  s = f;  // version 1 (no checksums yet), as an older rbcrheo wrote it
  s[8] = 1;
  EXPECT_NE(with(s).find("format version 1, this rbcrheo reads version 3"), std::string::npos) << with(s);
  s = f;  // a later version with its header checksum in order
  const std::uint32_t v4 = 4;
  std::memcpy(&s[8], &v4, 4);
  const std::uint32_t c3 = io::crc32c(s.data(), 12);
  std::memcpy(&s[12], &c3, 4);
  EXPECT_NE(with(s).find("format version 4"), std::string::npos) << with(s);
  EXPECT_NE(with(f.substr(0, f.size() - 1)).find("block WALL"), std::string::npos);  // cut short
  EXPECT_NE(with(f.substr(0, v.blocks[2].first + 100)).find("block FLUI"), std::string::npos);
  EXPECT_NE(with(f.substr(0, 10)).find("cut short in its header"), std::string::npos);
  EXPECT_NE(with(f + "x").find("1 bytes after the last block"), std::string::npos);
  EXPECT_EQ(with(f), "");  // the unchanged copy passes
  fs::remove_all(d);
}

// checkpoint.bin is the newest (step 360), checkpoint.prev.bin the one before (240); a write that
// fails leaves both as they were and no temporary.
TEST(CheckpointIntegrity, KeepsTheLastTwoAndAFailedWriteKeepsBoth) {
  const fs::path d = fresh("two");
  const auto s = scene_with({"output.checkpoint_interval=0.25"});
  run_in(s, d, false);
  EXPECT_EQ(loop_step(d / "checkpoint.bin"), 360);
  EXPECT_EQ(loop_step(d / "checkpoint.prev.bin"), 240);
  const std::string a = slurp(d / "checkpoint.bin"), b = slurp(d / "checkpoint.prev.bin");
  const auto u = derive_units(s);
  reference::LbmSolver solver(u.grid, u.tau0);
  run::initialise_at_rest(solver);
  ::setenv("RBCRHEO_TEST_WRITE_FAULT", "checkpoint.bin", 1);
  std::string msg;
  try {
    run::write_checkpoint(d.string(), s.to_toml(), run::LoopState{}, solver, nullptr, nullptr);
  } catch (const io::WriteError& e) {
    msg = e.what();
  }
  ::unsetenv("RBCRHEO_TEST_WRITE_FAULT");
  EXPECT_NE(msg.find("cannot write " + (d / "checkpoint.bin").string()), std::string::npos) << msg;
  EXPECT_EQ(slurp(d / "checkpoint.bin"), a);
  EXPECT_EQ(slurp(d / "checkpoint.prev.bin"), b);
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  fs::remove_all(d);
}

TEST(CheckpointIntegrity, ChooseFallsBackToTheOlderOne) {
  const fs::path d = fresh("choose");
  run_in(scene_with({"output.checkpoint_interval=0.25"}), d, false);
  const fs::path cur = d / "checkpoint.bin", prev = d / "checkpoint.prev.bin";
  const std::string a = slurp(cur), b = slurp(prev);
  auto r = run::choose_checkpoint(d.string());
  EXPECT_EQ(r.file.path, cur.string());
  EXPECT_TRUE(r.fallback.empty());
  std::string s = a;
  s[s.size() / 2] ^= 0x40;
  spit(cur, s);
  r = run::choose_checkpoint(d.string());
  EXPECT_EQ(r.file.path, prev.string());
  EXPECT_NE(r.fallback.find(cur.string() + ": checksum of block FLUI"), std::string::npos) << r.fallback;
  fs::remove(cur);
  r = run::choose_checkpoint(d.string());  // killed between the two renames of a write
  EXPECT_EQ(r.file.path, prev.string());
  EXPECT_NE(r.fallback.find("missing"), std::string::npos) << r.fallback;
  spit(cur, s);
  spit(prev, b.substr(0, 100));
  try {
    run::choose_checkpoint(d.string());
    ADD_FAILURE() << "two damaged checkpoints accepted";
  } catch (const run::CheckpointDamaged& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(cur.string() + ": checksum of block FLUI"), std::string::npos) << m;
    EXPECT_NE(m.find(prev.string() + ": "), std::string::npos) << m;
  }
  fs::remove(cur);
  fs::remove(prev);
  try {
    run::choose_checkpoint(d.string());
    ADD_FAILURE() << "no checkpoint accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint_interval"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

// Run B checkpoints at 120, 240, 360 and is stopped at step 400; its checkpoint.bin is damaged.
// The resume goes on from checkpoint.prev.bin (step 240), cuts timeseries.csv back to that
// checkpoint's rows and ends with the uninterrupted run's timeseries.csv and phi_y.csv, byte for
// byte; the damaged file is gone, so the next checkpoint keeps the good older one.
TEST(CheckpointIntegrity, ResumeFromTheOlderCheckpointIsIdentical) {
  const fs::path a = fresh("older_a"), b = fresh("older_b");
  run_in(scene_with({}), a, false);
  const auto ckpt = scene_with({"output.checkpoint_interval=0.25"});
  ASSERT_TRUE(run_in(ckpt, b, false, 400).stopped);
  const std::string rows_at_stop = slurp(b / "timeseries.csv");
  std::string s = slurp(b / "checkpoint.bin");
  s[s.size() - 3] ^= 0x01;  // block WALL's checksum
  spit(b / "checkpoint.bin", s);
  const auto r = run_in(ckpt, b, true);
  EXPECT_EQ(r.resumed_from_step, 240);
  // At the stop the file held rows past step 240: kept, they would be there twice.
  const double every = derive_units(ckpt).sample_every;
  EXPECT_GT(std::count(rows_at_stop.begin(), rows_at_stop.end(), '\n'), 1 + static_cast<long>(240 / every));
  EXPECT_EQ(slurp(a / "timeseries.csv").compare(0, rows_at_stop.size(), rows_at_stop), 0);
  for (const char* f : {"timeseries.csv", "phi_y.csv"}) EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  EXPECT_EQ(loop_step(b / "checkpoint.bin"), 360);       // written again by the resumed run
  EXPECT_EQ(loop_step(b / "checkpoint.prev.bin"), 240);  // the good one it started from
  fs::remove_all(a);
  fs::remove_all(b);
}
