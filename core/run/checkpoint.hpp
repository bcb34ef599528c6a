#pragma once
// Checkpoints of a run (scene key output.checkpoint_interval; `rbcrheo resume DIR`). DIR/
// checkpoint.bin holds what the time loop of core/run/run_driver.cpp carries from one step to
// the next, so a resumed run writes the same timeseries.csv, phi_y.csv and summary values, bit
// for bit, as a run that was never stopped. It is written between steps to checkpoint.bin.tmp and
// then renamed, so an interrupted write leaves the previous checkpoint whole. Layout (host byte
// order): magic and version, the resolved scene (a resume must use the same one), the loop
// state below, the fluid's populations, the cell stages' records (CellStages::save_state) and
// the wall layer's sums.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/cells/wall_layer.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/run/cell_stages.hpp"
#include "core/run/phase_clock.hpp"

namespace rbc::run {

struct LoopState {
  long long n = 0;                  // the next step to run
  double next_sample = 0, next_vtk = -1, next_checkpoint = -1;  // in steps
  int vtk_index = 0;
  std::vector<std::pair<double, std::string>> snapshots;  // (strain, file) of fields.pvd
  WallExchange previous{};          // the exchange of the last step (half of the next row)
  std::vector<double> t_s, gd_s, tw_s, mu_s;               // the rows, for the summary's analysis
  std::vector<double> t_prof;       // cell-free oscillatory runs: the velocity profile's samples
  std::vector<std::vector<double>> u_prof;
  CellObservables last{};
  long long ts_bytes = 0;           // length of timeseries.csv at the checkpoint
  double wall_seconds = 0;          // time-loop seconds before this invocation
  std::array<double, PhaseClock::kCount> phase_seconds{};
};

inline const char* kCheckpointFile = "checkpoint.bin";

void write_checkpoint(const std::string& dir, const std::string& scene_toml, const LoopState& st,
                      FluidSolver& fluid, CellStages* cells, const cells::WallLayer* layer);

// Restores the fluid's populations, the cells (in place of CellStages::start) and the layer, and
// returns the loop state. rbc::InputError if DIR has no checkpoint or it was written for
// another scene; std::runtime_error if it is damaged.
LoopState read_checkpoint(const std::string& dir, const std::string& scene_toml, FluidSolver& fluid,
                          CellStages* cells, cells::WallLayer* layer);

}  // namespace rbc::run
