// Clearance and soft overlap of scaled, rotated cells (core/cells/packing_geometry.hpp).
#include "core/cells/packing_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"

namespace rbc::cells {

namespace {

using Mat = std::array<double, 9>;

// Spacing of the distance table [a0]: its interpolation error near the surface is
// ~ h^2 kappa / 8 ~ 1e-5 a0 for the rim curvature kappa ~ 3.4 / a0 of the Evans-Fung cell.
constexpr double kTableSpacing = 0.005;
constexpr int kLeafNodes = 8;
constexpr int kTableSamples = 20000;

Mat mul_tn(const Mat& A, const Mat& B) {  // A^T B, row-major
  Mat C{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[3 * i + j] = A[i] * B[j] + A[3 + i] * B[3 + j] + A[6 + i] * B[6 + j];
  return C;
}

// The mesh nodes of the other cell's frame: M = k R for the relative rotation R, k = s_a / s_b.
Mat scaled(const Mat& R, double k) {
  Mat M;
  for (int q = 0; q < 9; ++q) M[q] = k * R[q];
  return M;
}

Mat transpose(const Mat& A) { return {A[0], A[3], A[6], A[1], A[4], A[7], A[2], A[5], A[8]}; }

}  // namespace

PackingGeometry::PackingGeometry(const membrane::TriMesh& mesh, const PackingBox& box, double gap,
                                 double wall_clearance, double buffer)
    : box_(box),
      gap_(gap),
      wall_(wall_clearance),
      buffer_(buffer),
      // The band covers need = (g + buffer) / s + margin down to kMinScale, plus 0.3 a0 for the
      // hierarchy's spheres to clear as a whole.
      dist_(mesh, (gap + buffer) / kMinScale + 0.3, kTableSpacing) {
  std::vector<double> zero(mesh.x.size(), 0.0);
  tree_ = build_sphere_tree(mesh.x, zero, kLeafNodes);
  for (int k : tree_.order) pts_.push_back(mesh.x[k]);
  R_ = dist_.bounding_radius();
  // Headroom over the measured values: 1.25 on the protrusion (sampled on a 1/6 barycentric grid,
  // the maximum of a smooth bump between samples is within 25 % of the sampled one), 2 on the
  // table error (a sampled maximum), 1e-9 a0 for round-off of the transforms (lengths <= ~20 a0).
  margin_ = 1.25 * dist_.mesh_protrusion(mesh) +
            2.0 * dist_.table_error(-0.02, dist_.band() - 0.05, kTableSamples) + 1e-9;
  slack_ = kTableSpacing / 8;               // extra on sphere tests: the O(h^2) interpolation error
  wall_eps_ = 1e-12 * std::max(1.0, box.H);  // round-off of y = c.y + s (Q m).y
  range_ = 2 * (R_ + margin_) + gap_ + buffer_;
  if (box.Lx < range_ || box.Lz < range_) {
    std::ostringstream o;
    o << "random packing: box " << box.Lx << " x " << box.H << " x " << box.Lz
      << " a0 is narrower than one cell plus the gap (" << range_ << " a0) in x or z; allowed: Lx, Lz >= "
      << range_;
    throw InputError(o.str());
  }
}

Vec3 PackingGeometry::wrapped(Vec3 c) const {
  if (c.x < 0) c.x += box_.Lx;
  if (c.x >= box_.Lx) c.x -= box_.Lx;  // also catches -tiny + Lx rounding to Lx
  if (c.z < 0) c.z += box_.Lz;
  if (c.z >= box_.Lz) c.z -= box_.Lz;
  return c;
}

template <class Far, class Leaf>
bool PackingGeometry::walk_tree(Far&& far, Leaf&& leaf) const {
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const SphereNode& n = tree_.nodes[stack[--top]];
    if (far(n)) continue;
    if (n.left >= 0) {
      stack[top++] = n.right;
      stack[top++] = n.left;
      continue;
    }
    for (int i = n.begin; i < n.end; ++i)
      if (!leaf(i)) return false;
  }
  return true;
}

template <class Leaf>
bool PackingGeometry::for_nodes_near_walls(const PackedCell& a, double lo, double hi, Leaf&& leaf) const {
  return walk_tree([&](const SphereNode& n) {
    const double yc = a.c.y + a.s * apply(a.Q, n.c).y, r = a.s * n.r;
    return yc - r >= lo && yc + r <= hi;
  }, leaf);
}

bool PackingGeometry::wall_clear(const PackedCell& a) const {
  const double lo = wall_ + wall_eps_, hi = box_.H - wall_ - wall_eps_;
  if (a.c.y - a.s * R_ >= lo && a.c.y + a.s * R_ <= hi) return true;
  const double ay = a.Q[5];  // axis . e_y
  if (a.c.y + a.s * dist_.support(ay) <= hi && a.c.y - a.s * dist_.support(-ay) >= lo) return true;
  // The support bound covers the whole ring of each profile point; decide on the nodes.
  return for_nodes_near_walls(a, lo, hi, [&](int i) {
    const double y = a.c.y + a.s * apply(a.Q, pts_[i]).y;
    return y >= lo && y <= hi;
  });
}

template <class F>
bool PackingGeometry::for_images(const PackedCell& a, const PackedCell& b, double reach, F&& f) const {
  double dx = a.c.x - b.c.x, dz = a.c.z - b.c.z;
  const double dy = a.c.y - b.c.y;
  if (dx > 0.5 * box_.Lx) dx -= box_.Lx;
  if (dx < -0.5 * box_.Lx) dx += box_.Lx;
  if (dz > 0.5 * box_.Lz) dz -= box_.Lz;
  if (dz < -0.5 * box_.Lz) dz += box_.Lz;
  if (dy * dy >= reach * reach) return true;
  for (int kx = -1; kx <= 1; ++kx) {
    const double ex = dx + kx * box_.Lx;
    if (std::fabs(ex) >= reach) continue;
    for (int kz = -1; kz <= 1; ++kz) {
      const double ez = dz + kz * box_.Lz;
      if (std::fabs(ez) >= reach || ex * ex + dy * dy + ez * ez >= reach * reach) continue;
      if (!f(Vec3{ex, dy, ez})) return false;
    }
  }
  return true;
}

bool PackingGeometry::pair_clear(const PackedCell& a, const PackedCell& b) const {
  const double reach = (a.s + b.s) * (R_ + margin_) + gap_;
  return for_images(a, b, reach, [&](Vec3 d) { return offset_clear(d, a, b); });
}

bool PackingGeometry::offset_clear(Vec3 d, const PackedCell& a, const PackedCell& b) const {
  const Mat R = mul_tn(b.Q, a.Q);  // Q_b^T Q_a
  const double kab = a.s / b.s, kba = b.s / a.s;
  if (!nodes_clear(scaled(R, kab), (1.0 / b.s) * apply_transpose(b.Q, d), gap_ / b.s + margin_, kab)) return false;
  return nodes_clear(scaled(transpose(R), kba), (-1.0 / a.s) * apply_transpose(a.Q, d), gap_ / a.s + margin_, kba);
}

bool PackingGeometry::nodes_clear(const Mat& M, Vec3 u, double need, double k) const {
  return walk_tree([&](const SphereNode& n) { return dist_.lookup(apply(M, n.c) + u) - k * n.r >= need + slack_; },
                   [&](int i) { return dist_.lookup(apply(M, pts_[i]) + u) >= need; });
}

void PackingGeometry::wall_overlap(const PackedCell& a, CellLoad& la, OverlapSum& sum) const {
  const double lo = wall_ + buffer_, hi = box_.H - wall_ - buffer_;
  if (a.c.y - a.s * R_ >= lo && a.c.y + a.s * R_ <= hi) return;
  for_nodes_near_walls(a, lo, hi, [&](int i) {
    const Vec3 rm = a.s * apply(a.Q, pts_[i]);
    const double y = a.c.y + rm.y;
    const double f = y < lo ? lo - y : (y > hi ? hi - y : 0.0);  // along +y from the bottom wall
    if (f == 0) return true;
    const double hard = std::fabs(f) - buffer_ + wall_eps_;
    sum.worst = std::max(sum.worst, hard);
    la.worst = std::max(la.worst, hard);
    const Vec3 F{0, f, 0};
    la.F += F;
    la.T += cross(rm, F);
    sum.energy += 0.5 * f * f;
    return true;
  });
}

void PackingGeometry::pair_overlap(const PackedCell& a, const PackedCell& b, CellLoad& la, CellLoad& lb,
                                   OverlapSum& sum) const {
  const double reach = (a.s + b.s) * (R_ + margin_) + gap_ + buffer_;
  for_images(a, b, reach, [&](Vec3 d) {
    nodes_overlap(a, b, d, la, lb, sum);
    nodes_overlap(b, a, -d, lb, la, sum);
    return true;
  });
}

void PackingGeometry::nodes_overlap(const PackedCell& a, const PackedCell& b, Vec3 d, CellLoad& la, CellLoad& lb,
                                    OverlapSum& sum) const {
  const double k = a.s / b.s;
  const Mat M = scaled(mul_tn(b.Q, a.Q), k);
  const Vec3 u = (1.0 / b.s) * apply_transpose(b.Q, d);
  const double hard = gap_ / b.s + margin_, need = hard + buffer_ / b.s;
  walk_tree([&](const SphereNode& n) { return dist_.lookup(apply(M, n.c) + u) - k * n.r >= need + slack_; },
            [&](int i) {
      Vec3 grad;
      const double sd = dist_.lookup_gradient(apply(M, pts_[i]) + u, grad);
      if (sd >= need) return true;
      const double v = b.s * (need - sd);  // [a0]
      sum.worst = std::max(sum.worst, b.s * (hard - sd));
      la.worst = std::max(la.worst, b.s * (hard - sd));
      lb.worst = std::max(lb.worst, b.s * (hard - sd));
      // Lab gradient of the lab distance: Q_b grad_p sd (p = Q_b^T (x - c_b) / s_b, sd_lab = s_b sd).
      const Vec3 F = v * apply(b.Q, grad);
      const Vec3 ra = a.s * apply(a.Q, pts_[i]), rb = d + ra;  // the node from a's and from b's centre
      la.F += F;
      la.T += cross(ra, F);
      lb.F -= F;
      lb.T -= cross(rb, F);
      sum.energy += 0.5 * v * v;
      return true;
    });
}

}  // namespace rbc::cells
