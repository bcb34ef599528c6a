// Interior indicator and relaxation-time field (paper II.B).
// Sum of I over the lattice = midpoint rule in (x, z) of the exact chord length through the
// polyhedron; compared with the polyhedron's own volume (reference::cell_volume), so only the
// indicator's quadrature error is measured.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cells_test_util.hpp"
#include "core/cells/viscosity_contrast.hpp"
#include "core/membrane/icosphere.hpp"
#include "reference/interior_indicator.hpp"
#include "reference/membrane_volume.hpp"

using namespace rbc;
using namespace rbc::cells;
using namespace rbc::cells::testing;
using namespace rbc::reference;

namespace {

// Relative quadrature error bound for a sphere of radius R [dx]: the lattice sum of exact chord
// lengths of a true sphere, over 40 random offsets, has max |error| * R^2 = 0.37, 0.50, 0.37, 0.46,
// 0.37 for R = 4, 8, 12, 16, 32 (mean error ~ 0: the midpoint rule is unbiased over offsets).
constexpr double kQuad = 0.6;

double total(const std::vector<double>& I) {
  double s = 0;
  for (double v : I) s += v;
  return s;
}
membrane::TriMesh sphere_at(int level, double R, Vec3 c) {
  membrane::TriMesh m = membrane::make_icosphere(level, R);
  for (Vec3& p : m.x) p += c;
  return m;
}

// Closed axis-aligned box [lo, lo + n] (n integer), every face split into unit squares, each cut
// along a diagonal: nodes and edges lie exactly on column centre lines when lo.x, lo.z = k + 0.5.
membrane::TriMesh grid_box(Vec3 lo, int nx, int ny, int nz) {
  membrane::TriMesh m;
  auto node = [&m](Vec3 p) {
    for (int i = 0; i < m.num_nodes(); ++i)
      if (m.x[i].x == p.x && m.x[i].y == p.y && m.x[i].z == p.z) return i;
    m.x.push_back(p);
    return m.num_nodes() - 1;
  };
  // Face with origin o, in-plane steps u (nu times) and w (nw times); u x w points outward.
  auto face = [&](Vec3 o, Vec3 u, int nu, Vec3 w, int nw) {
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nw; ++j) {
        const int a = node(o + double(i) * u + double(j) * w), b = node(o + double(i + 1) * u + double(j) * w);
        const int c = node(o + double(i + 1) * u + double(j + 1) * w), d = node(o + double(i) * u + double(j + 1) * w);
        m.elements.push_back({{a, b, c}});
        m.elements.push_back({{a, c, d}});
      }
  };
  const Vec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};
  const Vec3 hi = lo + Vec3{double(nx), double(ny), double(nz)};
  face(lo, Y, ny, X, nx);                  // y-x order: normal -z
  face(Vec3{lo.x, lo.y, hi.z}, X, nx, Y, ny);  // normal +z
  face(lo, Z, nz, Y, ny);                  // normal -x
  face(Vec3{hi.x, lo.y, lo.z}, Y, ny, Z, nz);  // normal +x
  face(lo, X, nx, Z, nz);                  // normal -y
  face(Vec3{lo.x, hi.y, lo.z}, Z, nz, X, nx);  // normal +y
  return m;
}

}  // namespace

TEST(InteriorIndicator, SphereVolumeByMidpointQuadrature) {
  // Same offset from the lattice for every radius; level 4 for R <= 8, level 5 for R = 12
  // (node spacing <= 0.4 dx, as in the paper: mesh size ~ lattice spacing).
  const Grid g{40, 40, 40};
  std::printf("  R   level  sum(I)        V_mesh        rel. error   order (vs previous R)\n");
  double prev = 0, prevR = 0;
  for (double R : {4.0, 8.0, 12.0}) {
    const int level = R > 10 ? 5 : 4;
    const membrane::TriMesh m = sphere_at(level, R, {19.83, 20.37, 20.11});
    InteriorIndicator ind(g);
    ind.update(m, m.x);
    const double V = cell_volume(m, m.x.data()), S = total(ind.field());
    const double err = std::fabs(S / V - 1);
    std::printf("  %4.0f %3d   %.6f  %.6f   %.3e   %s%.2f\n", R, level, S, V, err, prevR > 0 ? "" : "-",
                prevR > 0 ? std::log(prev / err) / std::log(R / prevR) : 0.0);
    EXPECT_LT(err, kQuad / (R * R));
    for (double v : ind.field()) ASSERT_TRUE(v >= 0.0 && v <= 1.0);
    prev = err;
    prevR = R;
  }
}

TEST(InteriorIndicator, WatertightWhenColumnsRunThroughVerticesAndEdges) {
  // Box 4 x 5 x 6 with its x and z faces on column centre lines: the symbolic perturbation
  // (p -> p + (eps, eps^2)) takes the columns at lo.x and lo.z, not those at hi.x, hi.z,
  // so the midpoint rule is exact: sum(I) = 120.
  const Grid g{16, 12, 16};
  const membrane::TriMesh m = grid_box({3.5, 2.25, 5.5}, 4, 5, 6);
  InteriorIndicator ind(g);
  ind.update(m, m.x);
  EXPECT_NEAR(total(ind.field()), 120.0, 1e-12);
  EXPECT_DOUBLE_EQ(ind.field()[g.index(4, 3, 7)], 1.0);
  EXPECT_DOUBLE_EQ(ind.field()[g.index(4, 2, 7)], 0.75);  // y in [2, 3], inside from 2.25
  EXPECT_DOUBLE_EQ(ind.field()[g.index(3, 3, 7)], 1.0);   // column X = 3.5 on the face: taken
  EXPECT_DOUBLE_EQ(ind.field()[g.index(7, 3, 7)], 0.0);   // column X = 7.5 on the face: not taken
}

TEST(InteriorIndicator, PeriodicWrapWallClipAndReset) {
  const Grid g{24, 20, 28};
  const double R = 5.0;
  // Across the x and z boundaries: same field as the image shifted by (nx, 0, nz), same volume.
  const membrane::TriMesh a = sphere_at(4, R, {0.3, 10.2, 27.6});
  const membrane::TriMesh b = sphere_at(4, R, {0.3 + 24.0, 10.2, 27.6 - 28.0});
  InteriorIndicator ia(g), ib(g);
  ia.update(a, a.x);
  ib.update(b, b.x);
  const double V = cell_volume(a, a.x.data());
  EXPECT_NEAR(total(ia.field()) / V, 1.0, kQuad / (R * R));
  for (size_t n = 0; n < g.nodes(); ++n) ASSERT_NEAR(ia.field()[n], ib.field()[n], 1e-12);
  // Touched nodes: the box of the cell only.
  EXPECT_LT(ia.touched().size(), size_t(12 * 12 * 12));
  // Cut by the wall y = 0 (centre at y = 2): the spherical cap below is removed.
  const membrane::TriMesh c = sphere_at(4, R, {12.0, 2.0, 14.0});
  InteriorIndicator ic(g);
  ic.update(c, c.x);
  const double h = R - 2.0, cap = kPi * h * h * (3 * R - h) / 3.0, inside = 4.0 / 3.0 * kPi * R * R * R - cap;
  EXPECT_NEAR(total(ic.field()) / inside, 1.0, kQuad / (R * R) + 3e-3);  // + level-4 mesh volume error
  // Two cells, then one moved: the nodes it left return to 0, the sum follows the volumes.
  std::vector<Vec3> two = a.x;
  two.insert(two.end(), c.x.begin(), c.x.end());
  InteriorIndicator i2(g);
  i2.update(a, two);
  EXPECT_NEAR(total(i2.field()), total(ia.field()) + total(ic.field()), 1e-9);
  for (Vec3& p : two) p += Vec3{0.0, 6.0, 0.0};
  i2.update(a, two);
  EXPECT_NEAR(total(i2.field()) / (2 * V), 1.0, kQuad / (R * R));
  EXPECT_EQ(i2.field()[g.index(12, 0, 14)], 0.0);
  EXPECT_THROW(i2.update(sphere_at(3, 13.0, {10, 10, 10}), sphere_at(3, 13.0, {10, 10, 10}).x), std::domain_error);
}

TEST(ViscosityContrast, RelaxationTimeFieldAndStaleness) {
  const double tau0 = 0.9, lambda = 5.0;
  EXPECT_DOUBLE_EQ(relaxation_time(tau0, lambda, 0.0), tau0);
  EXPECT_DOUBLE_EQ(relaxation_time(tau0, lambda, 1.0), 0.5 + lambda * (tau0 - 0.5));  // nu_in = lambda nu0
  EXPECT_DOUBLE_EQ(relaxation_time(tau0, 1.0, 0.37), tau0);
  EXPECT_DOUBLE_EQ(indicator_staleness(0.004, 25), 0.1);
  EXPECT_EQ(indicator_update_interval(0.004, 0.1), 25);
  EXPECT_EQ(indicator_update_interval(0.5, 0.1), 1);
  EXPECT_LE(indicator_staleness(0.003, indicator_update_interval(0.003, 0.1)), 0.1);
  // Field: tau follows I on the touched nodes; nodes left behind return to tau0.
  const Grid g{20, 20, 20};
  membrane::TriMesh m = sphere_at(3, 4.0, {10, 10, 10});
  InteriorIndicator ind(g);
  std::vector<double> tau(g.nodes(), tau0);
  ind.update(m, m.x);
  update_relaxation_times(ind, tau0, lambda, tau);
  EXPECT_DOUBLE_EQ(tau[g.index(10, 10, 10)], 0.5 + lambda * (tau0 - 0.5));
  for (Vec3& p : m.x) p.x += 6.0;
  ind.update(m, m.x);
  update_relaxation_times(ind, tau0, lambda, tau);
  EXPECT_DOUBLE_EQ(tau[g.index(8, 10, 10)], tau0);
  EXPECT_DOUBLE_EQ(tau[g.index(16, 10, 10)], 0.5 + lambda * (tau0 - 0.5));
  for (size_t n = 0; n < g.nodes(); ++n) ASSERT_DOUBLE_EQ(tau[n], relaxation_time(tau0, lambda, ind.field()[n]));
}
