#include "core/run/vtk_snapshot.hpp"

#include <cstdio>

#include "core/io/membrane_vtp.hpp"
#include "core/io/vtk_writer.hpp"

namespace rbc::run {

namespace {
std::string snapshot_file(const char* stem, std::size_t index, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06zu.%s", stem, index, ext);
  return name;
}
}  // namespace

void write_vtk_snapshot(const std::string& dir, int index, double strain, FluidSolver& solver, const LatticeUnits& u,
                        CellStages* cells, const WallSpeeds& walls, const std::vector<membrane::Tri>& triangles,
                        bool with_force, std::vector<std::pair<double, std::string>>& snapshots) {
  std::vector<double> rho, vel, I, F;
  solver.macroscopic(rho, vel);
  for (double& v : vel) v /= u.U_wall;  // velocity over the wall-speed amplitude
  std::vector<io::VtkField> fields{{"rho", 1, &rho}, {"u_over_Uwall", 3, &vel}};
  if (cells && !(I = cells->indicator_field()).empty()) fields.push_back({"indicator", 1, &I});
  if (cells && with_force) {
    F = cells->force_field(solver);
    if (F.empty()) F.assign(3 * solver.grid().nodes(), 0.0);  // nothing spread yet
    fields.push_back({"force", 3, &F});
  }
  const std::string name = snapshot_file("fields", index, "vti");
  io::write_vti(dir + "/" + name, solver.grid(), u.a0, fields);
  if (cells) {
    const Grid& g = solver.grid();
    io::write_membrane_vtp(dir + "/" + snapshot_file("cells", index, "vtp"), triangles,
                           cells->membrane_snapshot(solver, walls),
                           {static_cast<double>(u.a0), g.nx, g.ny, g.nz, u.U_wall});
  }
  snapshots.emplace_back(strain, name);
  std::vector<io::PvdDataSet> sets;
  for (std::size_t k = 0; k < snapshots.size(); ++k) {  // snapshot k is fields_k.vti (and cells_k.vtp)
    sets.push_back({snapshots[k].first, 0, snapshots[k].second});
    if (cells) sets.push_back({snapshots[k].first, 1, snapshot_file("cells", k, "vtp")});
  }
  io::write_pvd(dir + "/fields.pvd", sets);
}

}  // namespace rbc::run
