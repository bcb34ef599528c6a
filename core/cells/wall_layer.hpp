#pragma once
// How the cells fill the gap (paper app. A, Fig. A1, and Fig. 12), from the membrane nodes of
// one sample, for both backends (host side, from the positions the cell stages report):
//  - phi_y: the effective volume fraction profile, the area fraction of the plane through each
//    lattice row j (Y_j = j + 1/2) covered by cells, phi_y[j] = Σ_cells A(Y_j) / (nx nz), with
//    A the exact cross-section of the triangulated membrane (core/cells/cross_section.hpp). The
//    midpoint sum Σ_j phi_y[j] / ny is the volume fraction up to O(dx^2) (docs/method/05).
//  - the cell-depleted peripheral layer (CDPL; Takeishi et al. 2014, cited in app. A): the x-z
//    plane is cut into bins of about 1 a0 (round(Lx) x round(Lz), at least 1); in each bin that
//    holds membrane nodes, the distance from each wall to the nearest node; the layer thickness
//    of a wall is the mean over those bins, in a0.
// WallLayer averages both over the samples of a window (the run driver's t >= t_end / 2).
#include <istream>
#include <ostream>
#include <vector>

#include "core/lbm/grid.hpp"
#include "core/membrane/tri_mesh.hpp"
#include "core/vec3.hpp"

namespace rbc::cells {

// phi_y[j] on the ny row planes; X: all cells' nodes (lattice units, unwrapped), cell c's nodes
// at [c n, (c+1) n), n = the reference mesh's node count; tri: the reference mesh's triangles.
std::vector<double> phi_profile(const std::vector<Vec3>& X, const std::vector<membrane::Tri>& tri, int n,
                                const Grid& g);

struct DepletedLayer {
  double bottom, top;  // thickness at y = -H/2 and y = +H/2 [a0]
  int bins_bottom, bins_top;  // x-z bins that hold nodes (the same bins for both walls)
};
// CDPL of one sample; a0: lattice nodes per a0; bins_x, bins_z: the x-z bins.
DepletedLayer depleted_layer(const std::vector<Vec3>& X, const Grid& g, double a0, int bins_x, int bins_z);

class WallLayer {
 public:
  WallLayer(const Grid& g, double a0, double Lx, double Lz, std::vector<membrane::Tri> tri, int nodes_per_cell);
  void add_sample(const std::vector<Vec3>& X);
  // The sums so far, for checkpoints (core/run/checkpoint.hpp).
  void save(std::ostream& out) const;
  void restore(std::istream& in);

  int samples() const { return samples_; }
  int bins_x() const { return bins_x_; }
  int bins_z() const { return bins_z_; }
  std::vector<double> y_a0() const;          // row planes, from the mid-plane [a0]
  std::vector<double> phi_mean() const;      // time mean of phi_y
  std::vector<double> phi_std() const;       // its standard deviation over the samples
  double volume_fraction() const;            // Σ_j phi_mean[j] / ny
  double cdpl_bottom() const { return samples_ ? sum_bottom_ / samples_ : 0.0; }
  double cdpl_top() const { return samples_ ? sum_top_ / samples_ : 0.0; }
  double cdpl() const { return 0.5 * (cdpl_bottom() + cdpl_top()); }
  double cdpl_std() const;                   // of the per-sample mean of both walls
  // Distance from the wall of the maximum of phi_mean in each half of the gap, averaged over the
  // two halves [a0] (the paper's delta y_max, Fig. 12).
  double dy_max() const;

 private:
  Grid g_;
  double a0_;
  int bins_x_, bins_z_, n_;
  std::vector<membrane::Tri> tri_;
  int samples_ = 0;
  std::vector<double> sum_, sum2_;
  double sum_bottom_ = 0, sum_top_ = 0, sum_cdpl2_ = 0;
};

}  // namespace rbc::cells
