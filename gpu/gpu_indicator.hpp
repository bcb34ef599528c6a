#pragma once
// CUDA interior indicator and relaxation-time field (host header: no CUDA types): the loops of
// reference/interior_indicator.cpp on the device, calling the same core/cells functions
// (column_crossing, interval_overlap, relaxation_time), so the verification build gives the
// reference's I and tau bit for bit.
//  1. per-cell bounding boxes (device min/max), their column and row ranges on the host, as
//     InteriorIndicator::add_cell computes them;
//  2. I = 0 and tau = relaxation_time(tau0, lambda, 0) on the boxes of the previous rebuild;
//  3. each triangle's (x, z) column range, clamped to its cell's box;
//  4. one thread per (cell, column): the crossings of that column with the cell's triangles
//     (ranges read from shared-memory tiles), sorted by (y, sign) as the reference's std::sort,
//     the winding walk, I += overlap clipped to 1. Cells whose boxes share a node run in
//     successive launches in cell order (greedy batches), so a node receives its cells'
//     contributions in the reference's cell order;
//  5. tau = relaxation_time(tau0, lambda, I) on the new boxes.
// The nodes the reference's touched lists hold are exactly the boxes of steps 2 and 5, so tau
// matches reference::update_relaxation_times on every node. Work scales with the cells' boxes
// times their triangles; no pass over the lattice.
#include <memory>
#include <vector>

#include "core/lbm/grid.hpp"
#include "core/membrane/tri_mesh.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu {

class GpuInteriorIndicator {
 public:
  // Uploads the mesh; allocates I (nodes) on the device, zero.
  GpuInteriorIndicator(const Grid& g, const membrane::TriMesh& mesh);
  ~GpuInteriorIndicator();
  GpuInteriorIndicator(const GpuInteriorIndicator&) = delete;
  GpuInteriorIndicator& operator=(const GpuInteriorIndicator&) = delete;

  // Rebuild from d_X (ncells * nn nodes, unwrapped lattice coordinates, device) and update
  // d_tau (nodes, device) on the affected nodes. Synchronises once (the boxes come to the host).
  // Throws std::invalid_argument as InteriorIndicator::update (cell wider than the box) and
  // std::runtime_error if a column crosses a cell more than kMaxCrossings times.
  void update(const Vec3* d_X, int ncells, double tau0, double lambda, double* d_tau);
  const double* d_field() const;  // I, device

  // Host wrappers (tests): upload X, update, download.
  void update(const std::vector<Vec3>& X, double tau0, double lambda, std::vector<double>& tau);
  std::vector<double> field() const;

  static constexpr int kMaxCrossings = 64;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace rbc::gpu
