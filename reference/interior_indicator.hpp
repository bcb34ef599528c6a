#pragma once
// Interior indicator for the viscosity contrast (paper II.B; docs/method/05-cell-observables.md):
// I(node) = fraction of the node's lattice cell [x, x+1] x [y, y+1] x [z, z+1] inside a membrane,
// integrated exactly in y and by the midpoint rule in x and z. Column by column: the line
// (X, Z) = (x + 0.5, z + 0.5) is intersected with the triangles (core/cells/column_crossing.hpp,
// watertight), crossings are sorted in Y, the winding number gives the inside intervals, and
// each node gets the overlap of [y, y + 1] with them.
//  - Work scales with each cell's bounding box: triangles are binned to the columns they cover;
//    only nodes in the box (wrapped in x, z; clipped to the walls in y) are written.
//  - Several cells: contributions are summed in cell order and clipped to 1 (exact union for
//    cells that do not overlap, as membranes do not).
//  - Deterministic: columns of one cell are independent (parallel), cells run in order.
#include <cstddef>
#include <vector>

#include "core/lbm/grid.hpp"
#include "core/membrane/tri_mesh.hpp"
#include "core/vec3.hpp"

namespace rbc::reference {

class InteriorIndicator {
 public:
  explicit InteriorIndicator(Grid grid);

  // Rebuild from all cells in x (x.size() / mesh.num_nodes() cells, unwrapped lattice coordinates).
  // Nodes written by the previous update are reset to 0 first. Throws std::domain_error if a
  // cell's box is wider than the periodic box in x or z: the scene's checks exclude that for a
  // valid placement, so a run meets it only when a membrane has diverged.
  void update(const membrane::TriMesh& mesh, const std::vector<Vec3>& x);

  const Grid& grid() const { return grid_; }
  const std::vector<double>& field() const { return I_; }            // Grid::index order
  const std::vector<std::size_t>& touched() const { return touched_; }  // sorted, last update
  const std::vector<std::size_t>& previously_touched() const { return previous_; }

 private:
  void add_cell(const membrane::TriMesh& mesh, const Vec3* x);

  Grid grid_;
  std::vector<double> I_;
  std::vector<unsigned char> mark_;
  std::vector<std::size_t> touched_, previous_;
};

// tau = cells::relaxation_time(tau0, lambda, I) on the nodes touched by the last two updates
// (so nodes the cells have left return to tau0). tau has grid().nodes() entries.
void update_relaxation_times(const InteriorIndicator& indicator, double tau0, double lambda, std::vector<double>& tau);

}  // namespace rbc::reference
