#pragma once
// Clearance and soft overlap of scaled, rotated cells in the packing box (periodic in x and z,
// walls at y = 0 and H), for the random packing (core/cells/random_packing.cpp).
//
// A cell is its reference mesh scaled by s about its centre c and rotated by Q: node = c + s Q m.
// The constraints are those of the finished packing at every scale: membranes of two cells at
// least g apart, every node at least w from each wall.
//
// Pair test (pair_clear): in b's frame at b's unit scale a node m of a sits at
//   p = Q_b^T (d + s_a Q_a m) / s_b,   d = c_a - c_b (one periodic image),
// and must have sd_b(p) >= g / s_b + margin, sd_b the tabulated signed distance to b's profile
// surface (core/cells/axisymmetric_distance.hpp); the same with a and b swapped. The nodes are
// visited through their bounding-sphere hierarchy (core/cells/sphere_tree.hpp): sd is 1-Lipschitz,
// so a sphere (centre q, radius r) with sd(q) - r >= need is clear as a whole. `margin` covers how
// far the flat triangles stand out of the profile surface (mesh_protrusion) and the table's
// overestimate (table_error), both measured, so a pair that passes also passes the exact check
// (nodes against triangles, packing_check.cpp). Walls (wall_clear): the support function of the
// nodes first, then the nodes themselves.
//
// Soft overlap (pair_overlap, wall_overlap): every node within g + buffer (+ margin) of the other
// cell, or within w + buffer of a wall, is pushed out with the force v grad sd (v the depth of
// the violation, energy v^2 / 2): the penalty energy whose minimisation removes the overlaps.
// `worst` reports the largest violation of the hard constraints themselves (< 0: none).
#include <array>
#include <vector>

#include "core/cells/axisymmetric_distance.hpp"
#include "core/cells/quaternion.hpp"
#include "core/cells/random_packing.hpp"
#include "core/cells/sphere_tree.hpp"
#include "core/membrane/tri_mesh.hpp"
#include "core/vec3.hpp"

namespace rbc::cells {

struct PackedCell {
  Vec3 c;                   // centre [a0]
  Quat q;                   // orientation
  std::array<double, 9> Q;  // rotation_matrix(q)
  double s = 1;             // scale
};

struct CellLoad {
  Vec3 F, T;          // force and torque about the centre of the penalty
  double worst = -1;  // this cell's largest hard violation [a0]
};

struct OverlapSum {
  double energy = 0;
  double worst = -1;  // largest hard violation [a0] (< 0: every constraint met)
};

class PackingGeometry {
 public:
  // The distance table covers the gap down to this scale (its band is (g + buffer) / kMinScale +
  // 0.3 a0); smaller cells are never used.
  static constexpr double kMinScale = 0.25;

  // Throws rbc::InputError for a shape the distance table refuses, or a box narrower in x or z than
  // one cell plus the gap (a cell must not reach its own periodic image).
  PackingGeometry(const membrane::TriMesh& mesh, const PackingBox& box, double gap, double wall_clearance,
                  double buffer);

  double bounding_radius() const { return R_; }  // [a0] max |node|
  double margin() const { return margin_; }      // [a0] at unit scale
  void widen_margin(double by) {
    margin_ += by;
    range_ += 2 * by;
  }
  double range() const { return range_; }  // [a0] centre distance beyond which a pair never interacts

  bool wall_clear(const PackedCell& a) const;
  bool pair_clear(const PackedCell& a, const PackedCell& b) const;  // every periodic image of b

  void wall_overlap(const PackedCell& a, CellLoad& la, OverlapSum& sum) const;
  void pair_overlap(const PackedCell& a, const PackedCell& b, CellLoad& la, CellLoad& lb, OverlapSum& sum) const;

  Vec3 wrapped(Vec3 c) const;  // x into [0, Lx), z into [0, Lz) (for steps shorter than the box)

 private:
  template <class F>
  bool for_images(const PackedCell& a, const PackedCell& b, double reach, F&& f) const;
  // Calls leaf(i) for the nodes i of a whose bounding spheres (sphere tree) reach outside
  // lo <= y <= hi; stops and returns false as soon as leaf returns false.
  template <class Leaf>
  bool for_nodes_near_walls(const PackedCell& a, double lo, double hi, Leaf&& leaf) const;
  // Depth first through the sphere tree, left before right: a node for which far(node) is true is
  // skipped with its subtree; leaf(i) is called for the nodes i of the leaves reached, and the walk
  // stops and returns false as soon as it returns false.
  template <class Far, class Leaf>
  bool walk_tree(Far&& far, Leaf&& leaf) const;
  bool offset_clear(Vec3 d, const PackedCell& a, const PackedCell& b) const;
  bool nodes_clear(const std::array<double, 9>& M, Vec3 u, double need, double k) const;
  void nodes_overlap(const PackedCell& a, const PackedCell& b, Vec3 d, CellLoad& la, CellLoad& lb,
                     OverlapSum& sum) const;

  PackingBox box_;
  double gap_, wall_, buffer_;
  AxisymmetricDistance dist_;
  SphereTree tree_;        // over the mesh nodes
  std::vector<Vec3> pts_;  // the nodes in tree order
  double R_ = 0, margin_ = 0, slack_ = 0, wall_eps_ = 0, range_ = 0;
};

}  // namespace rbc::cells
