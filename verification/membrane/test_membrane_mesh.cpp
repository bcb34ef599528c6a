// Meshes: icosahedral subdivision (counts, closed and outward oriented), sphere and
// Evans-Fung geometry vs exact values, quality, and bad-input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "core/membrane/evans_fung.hpp"
#include "core/membrane/icosphere.hpp"
#include "core/membrane/mesh_order.hpp"
#include "core/membrane/mesh_quality.hpp"
#include "core/membrane/mesh_topology.hpp"

using namespace rbc::membrane;

namespace {

// Exact area and volume of the Evans-Fung surface of revolution, parametrised by r = sin(phi),
// z = (s/2) cos(phi) P(sin^2 phi) (smooth in phi), composite Simpson with n intervals.
void evans_fung_exact(const EvansFungShape& sh, double& area, double& volume) {
  const double scale = sh.max_thickness > 0 ? sh.max_thickness / evans_fung_max_thickness(sh) : 1.0;
  const int n = 4000;
  const double h = 0.5 * M_PI / n;
  area = volume = 0;
  for (int k = 0; k <= n; ++k) {
    const double p = k * h, w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    const double s = std::sin(p), c = std::cos(p), s2 = s * s;
    const double P = sh.c0 + sh.c1 * s2 + sh.c2 * s2 * s2, dP = sh.c1 + 2 * sh.c2 * s2;
    const double z = 0.5 * scale * c * P;
    const double dr = c, dz = 0.5 * scale * (-s * P + c * dP * 2 * s * c);
    area += w * 2.0 * 2.0 * M_PI * s * std::sqrt(dr * dr + dz * dz);  // two halves
    volume += w * 2.0 * 2.0 * M_PI * s * z * dr;                       // V = 2 int 2 pi r z dr
  }
  area *= h / 3;
  volume *= h / 3;
}

}  // namespace

TEST(MembraneMesh, IcosphereCountsAndTopology) {
  for (int L = 0; L <= 5; ++L) {
    const TriMesh m = make_icosphere(L);
    EXPECT_EQ(m.num_nodes(), icosphere_nodes(L));
    EXPECT_EQ(m.num_elements(), icosphere_elements(L));
    const MeshTopology t = build_topology(m);  // throws unless closed and consistently oriented
    EXPECT_EQ(t.num_nodes - t.num_edges() + t.num_elements, 2) << "Euler characteristic of a sphere";
    EXPECT_GT(mesh_quality(m).volume, 0.0) << "triangles must be outward oriented";
  }
  const TriMesh m4 = make_icosphere(4);
  EXPECT_EQ(m4.num_elements(), 5120);  // paper sec. II.B
  EXPECT_EQ(m4.num_nodes(), 2562);
}

TEST(MembraneMesh, SphereAreaVolumeConverge) {
  // Inscribed polyhedron: area and volume errors are O(h^2); the ratio of successive errors
  // tends to 4 (observed 3.9-4.0 from level 2 on; the bound 3.5 leaves room, convergence study).
  double prev_a = 0, prev_v = 0;
  for (int L = 1; L <= 5; ++L) {
    const MeshQuality q = mesh_quality(make_icosphere(L));
    const double ea = 1.0 - q.area / (4 * M_PI), ev = 1.0 - q.volume / (4 * M_PI / 3);
    EXPECT_GT(ea, 0.0);
    EXPECT_GT(ev, 0.0);
    if (L >= 3) {
      EXPECT_GT(prev_a / ea, 3.5);
      EXPECT_GT(prev_v / ev, 3.5);
    }
    prev_a = ea;
    prev_v = ev;
  }
  EXPECT_LT(prev_a, 1e-3);  // level 5: observed 3.0e-4 (area), see docs table
}

TEST(MembraneMesh, SphereQuality) {
  // Icosahedral subdivision projected on the sphere: edge ratio tends to ~1.2 and the minimum
  // angle stays above 50 deg at all levels (observed values, docs/method/02-membrane.md).
  for (int L = 0; L <= 5; ++L) {
    const MeshQuality q = mesh_quality(make_icosphere(L));
    EXPECT_LT(q.edge_ratio, 1.25);
    EXPECT_GT(q.min_angle_deg, 50.0);
  }
}

TEST(MembraneMesh, EvansFungShapeDimensions) {
  const EvansFungShape ef;
  // Classical coefficients: max thickness 0.656 a0 at rho^2 ~ 0.5 (not a0/2), centre 0.2072 a0.
  EXPECT_NEAR(evans_fung_max_thickness(ef), 0.6562, 5e-4);
  EXPECT_NEAR(2 * evans_fung_half_thickness(0.0, ef.c0, ef.c1, ef.c2), 0.2072, 1e-12);
  for (double T : {0.0, 0.5}) {
    EvansFungShape s;
    s.max_thickness = T;
    const MeshQuality q = mesh_quality(make_rbc_mesh(5, s));
    EXPECT_NEAR(q.diameter, 2.0, 1e-12) << "icosahedron vertices lie on the rim r = a0";
    EXPECT_LE(q.thickness, (T > 0 ? T : evans_fung_max_thickness(ef)) + 1e-12);
    EXPECT_GT(q.thickness, (T > 0 ? T : evans_fung_max_thickness(ef)) * 0.99);  // nodes sample the max
    double A, V;
    evans_fung_exact(s, A, V);
    // Level 5 polyhedral error, O(h^2): observed -3.9e-4 (area), -5.4e-4 (volume); 3e-3 covers
    // the rescaled shape too.
    EXPECT_NEAR(q.area / A, 1.0, 3e-3);
    EXPECT_NEAR(q.volume / V, 1.0, 3e-3);
    EXPECT_GT(q.min_angle_deg, 10.0);
  }
}

TEST(MembraneMesh, BadLevelIsInputError) {
  for (int L : {-1, 6, 7}) {
    try {
      make_icosphere(L);
      FAIL() << "level " << L << " accepted";
    } catch (const rbc::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("--level"), std::string::npos) << m;
      EXPECT_NE(m.find(std::to_string(L)), std::string::npos) << m;
      EXPECT_NE(m.find("0..5"), std::string::npos) << m;
    }
  }
}

// Morton numbering (core/membrane/mesh_order.hpp, decision 34): a renumbering of the same
// surface that puts consecutive nodes close together. The level-4 sphere's node spacing is
// about 0.07 radius; a scattered numbering puts consecutive nodes about 4/3 radius apart on
// average (two random points on the unit sphere), the Morton order within a few spacings.
TEST(MembraneMesh, MortonOrderRenumbersTheSameSurfaceCoherently) {
  const TriMesh m = make_icosphere(4);  // already in Morton order
  // A scattered numbering of the same surface: nodes and elements permuted at random.
  std::mt19937 rng(3);
  std::vector<int> perm(m.num_nodes());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);  // new index of old node i: perm[i]
  TriMesh p;
  p.x.resize(m.x.size());
  for (int i = 0; i < m.num_nodes(); ++i) p.x[perm[i]] = m.x[i];
  for (const Tri& t : m.elements) p.elements.push_back(Tri{{perm[t.v[0]], perm[t.v[1]], perm[t.v[2]]}});
  std::shuffle(p.elements.begin(), p.elements.end(), rng);

  const TriMesh o = morton_ordered(p);
  ASSERT_EQ(o.num_nodes(), m.num_nodes());
  ASSERT_EQ(o.num_elements(), m.num_elements());
  // The Morton order depends on the positions only: the scrambled mesh comes back as m.
  for (int i = 0; i < m.num_nodes(); ++i) ASSERT_EQ(norm(o.x[i] - m.x[i]), 0.0) << "node " << i;
  const MeshQuality qm = mesh_quality(m), qo = mesh_quality(o);
  EXPECT_NEAR(qo.volume, qm.volume, 1e-13);  // same triangles, same orientation: round-off only
  EXPECT_NEAR(qo.area, qm.area, 1e-13);
  EXPECT_EQ(build_topology(o).num_edges(), build_topology(m).num_edges());

  auto mean_step = [](const TriMesh& t) {
    double s = 0;
    for (int i = 1; i < t.num_nodes(); ++i) s += norm(t.x[i] - t.x[i - 1]);
    return s / (t.num_nodes() - 1);
  };
  std::printf("  mean distance of consecutive nodes [radius]: %.3f scattered, %.3f Morton\n", mean_step(p),
              mean_step(o));
  EXPECT_GT(mean_step(p), 1.0);
  EXPECT_LT(mean_step(o), 0.25);
}
