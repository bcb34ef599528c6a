#pragma once
// Resume (docs/reliability.md): the loop state of DIR's checkpoint (checkpoint.prev.bin when
// checkpoint.bin is damaged, saying so), with the fluid, the cells and the wall layer restored,
// then timeseries.csv cut back to the checkpoint's rows. Refusals change nothing.
#include <string>

#include "core/cells/wall_layer.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/run/cell_stages.hpp"
#include "core/run/checkpoint.hpp"

namespace rbc::run {

LoopState resume_state(const std::string& dir, const std::string& scene_toml, const std::string& ts_path,
                       FluidSolver& solver, CellStages* cells, cells::WallLayer* layer);

}  // namespace rbc::run
