#pragma once
// Checkpoints of a run (scene key output.checkpoint_interval, SIGTERM/SIGINT; `rbcrheo resume
// DIR`; docs/reliability.md). A checkpoint holds what the time loop of core/run/run_driver.cpp
// carries from one step to the next, so a resumed run writes the same timeseries.csv, phi_y.csv
// and summary values, bit for bit, as a run that was never stopped. The last two are kept:
// checkpoint.bin and checkpoint.prev.bin; a new one is written whole under a temporary name
// (core/io/atomic_file.hpp), then checkpoint.bin becomes checkpoint.prev.bin and the new one
// checkpoint.bin. Both backends write and read the same file (host byte order):
//   header  "RBCCKPT\0", u32 format version (2), u32 CRC-32C of these 12 bytes
//   blocks  in this order, each u64 payload length, 4-byte tag, payload, u32 CRC-32C of tag
//           and payload (core/io/crc32c.hpp):
//     SCEN  the resolved scene (a resume must use the same one)
//     LOOP  the loop state below
//     FLUI  the fluid's populations
//     CELL  u8 has-cells, then the cell stages' records (CellStages::save_state)
//     WALL  u8 has-layer, then the wall layer's sums (cells::WallLayer::save)
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/cells/wall_layer.hpp"
#include "core/input_error.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/run/cell_stages.hpp"
#include "core/run/phase_clock.hpp"

namespace rbc::run {

struct LoopState {
  long long n = 0;                  // the next step to run
  double next_sample = 0, next_vtk = -1, next_checkpoint = -1;  // in steps
  int vtk_index = 0;
  std::vector<std::pair<double, std::string>> snapshots;  // (strain, file) of fields.pvd
  WallExchange previous{};          // the walls' momentum of the last step (half of the next row)
  std::vector<double> t_s, gd_s, tw_s, mu_s;               // the rows, for the summary's analysis
  std::vector<double> t_prof;       // cell-free oscillatory runs: the velocity profile's samples
  std::vector<std::vector<double>> u_prof;
  CellObservables last{};
  long long ts_bytes = 0;           // length of timeseries.csv at the checkpoint
  double wall_seconds = 0;          // time-loop seconds before this invocation
  std::array<double, PhaseClock::kCount> phase_seconds{};
  long long cell_cycle_start = 0;   // the step the cell stages last updated at (cells.update_every)
};

inline const char* kCheckpointFile = "checkpoint.bin";
inline const char* kPreviousCheckpointFile = "checkpoint.prev.bin";
inline constexpr std::uint32_t kCheckpointVersion = 3;  // 3: + the cell update cycle

// A checkpoint that fails its format version or a checksum (or is cut short): what() names the
// file and what failed. Bad input of `rbcrheo resume` (exit 2).
struct CheckpointDamaged : InputError {
  using InputError::InputError;
};

// Writes DIR/checkpoint.bin, keeping the one before as DIR/checkpoint.prev.bin until the new one
// is complete. io::WriteError on a failed write (the previous checkpoints stay as they were).
void write_checkpoint(const std::string& dir, const std::string& scene_toml, const LoopState& st,
                      FluidSolver& fluid, CellStages* cells, const cells::WallLayer* layer);

// A checkpoint file whose header, version and every block's checksum passed: where the blocks'
// payloads are.
struct VerifiedCheckpoint {
  std::string path;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> blocks;  // payload offset, length
};
// Reads the whole file once (in pieces; nothing is restored). CheckpointDamaged if it fails.
VerifiedCheckpoint verify_checkpoint(const std::string& path);

// The checkpoint a resume of DIR starts from: checkpoint.bin, or checkpoint.prev.bin when
// checkpoint.bin is damaged or missing (fallback says why, for stderr). InputError naming each
// file and what failed when neither is usable.
struct ResumePoint {
  VerifiedCheckpoint file;
  std::string fallback;  // empty: checkpoint.bin
};
ResumePoint choose_checkpoint(const std::string& dir);

// Restores the fluid's populations, the cells (in place of CellStages::start) and the layer from
// a verified checkpoint, and returns the loop state. InputError if it was written for another
// scene than scene_toml (checked before anything is restored).
LoopState read_checkpoint(const VerifiedCheckpoint& file, const std::string& scene_toml, FluidSolver& fluid,
                          CellStages* cells, cells::WallLayer* layer);

}  // namespace rbc::run
