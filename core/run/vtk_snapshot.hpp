#pragma once
// One VTK snapshot of a run (docs/run-directory.md): the fluid's fields_N.vti (rho, u/U_wall;
// with viscosity contrast the indicator I; with output.vtk_force the spread force density),
// with cells the membranes' cells_N.vtp (core/io/membrane_vtp.hpp), then fields.pvd listing
// every snapshot so far, so that ParaView opens one file and plays the run.
#include <string>
#include <utility>
#include <vector>

#include "core/lbm/fluid_solver.hpp"
#include "core/membrane/tri_mesh.hpp"
#include "core/run/cell_stages.hpp"
#include "core/scene/units.hpp"

namespace rbc::run {

// snapshots: (strain, fields file) of the earlier snapshots, index k for fields_k / cells_k;
// this one is appended. cells may be nullptr (cell-free); triangles: one cell's mesh.
void write_vtk_snapshot(const std::string& dir, int index, double strain, FluidSolver& solver, const LatticeUnits& u,
                        CellStages* cells, const WallSpeeds& walls, const std::vector<membrane::Tri>& triangles,
                        bool with_force, std::vector<std::pair<double, std::string>>& snapshots);

}  // namespace rbc::run
