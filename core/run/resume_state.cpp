#include "core/run/resume_state.hpp"

#include <filesystem>
#include <iostream>

#include "core/input_error.hpp"

namespace rbc::run {

namespace fs = std::filesystem;

LoopState resume_state(const std::string& dir, const std::string& scene_toml, const std::string& ts_path,
                       FluidSolver& solver, CellStages* cells, cells::WallLayer* layer) {
  const ResumePoint rp = choose_checkpoint(dir);
  if (!rp.fallback.empty()) std::cerr << "resume: " << rp.fallback << "; going on from " << rp.file.path << "\n";
  LoopState st = read_checkpoint(rp.file, scene_toml, solver, cells, layer);
  std::error_code ec;
  const auto have = fs::file_size(ts_path, ec);
  if (ec || have < static_cast<std::uintmax_t>(st.ts_bytes))
    throw InputError("resume: " + ts_path + " holds " +
                     (ec ? std::string("nothing") : std::to_string(have) + " bytes") + ", the checkpoint " +
                     rp.file.path + " needs its first " + std::to_string(st.ts_bytes) + " bytes");
  if (!rp.fallback.empty() && fs::exists(fs::path(dir) / kCheckpointFile)) {  // else the next write keeps it
    fs::remove(fs::path(dir) / kCheckpointFile);
    std::cerr << "resume: removed the damaged " << (fs::path(dir) / kCheckpointFile).string() << "\n";
  }
  fs::resize_file(ts_path, static_cast<std::uintmax_t>(st.ts_bytes));  // drop rows past the checkpoint
  return st;
}

}  // namespace rbc::run
