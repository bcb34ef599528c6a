// GPU interior indicator and tau field against the reference (reference/interior_indicator):
// I and tau on every lattice node after successive rebuilds of moving cells, with cells across
// the periodic seams, clipped by the walls, and with boxes that share nodes (so the GPU's
// batches must keep the reference's cell order). Verification build: 0 ULP.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "core/membrane/evans_fung.hpp"
#include "core/membrane/icosphere.hpp"
#include "gpu/gpu_indicator.hpp"
#include "gpu_test_util.hpp"
#include "reference/interior_indicator.hpp"

using namespace rbc;

namespace {

struct Case {
  const char* name;
  Grid g;
  membrane::TriMesh mesh;            // reference shape (radius ~1), scaled by R
  double R;
  std::vector<Vec3> centres;         // lattice units, unwrapped
};

std::vector<Vec3> place(const Case& c, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.04, 0.04);
  std::vector<Vec3> X;
  for (const Vec3& o : c.centres)
    for (const Vec3& m : c.mesh.x) X.push_back(o + c.R * (m + Vec3{u(rng), u(rng), u(rng)}));
  return X;
}

// Largest |a - b| in ULP of b (0 for bitwise-equal doubles).
double max_ulp(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) == 0) continue;
    const double ulp = std::nextafter(std::fabs(b[i]), INFINITY) - std::fabs(b[i]);
    m = std::max(m, std::fabs(a[i] - b[i]) / (ulp > 0 ? ulp : 1e-300));
  }
  return m;
}

void check(const Case& c) {
  const double tau0 = 0.8, lambda = 5.0;
  reference::InteriorIndicator ref(c.g);
  gpu::GpuInteriorIndicator dev(c.g, c.mesh);
  std::vector<double> tau_ref(c.g.nodes(), tau0), tau_dev = tau_ref;
  std::mt19937_64 rng(11);
  Case moving = c;
  double worst_I = 0, worst_tau = 0, inside = 0;
  for (int rebuild = 0; rebuild < 3; ++rebuild) {
    const std::vector<Vec3> X = place(moving, rng);
    ref.update(c.mesh, X);
    reference::update_relaxation_times(ref, tau0, lambda, tau_ref);
    dev.update(X, tau0, lambda, tau_dev);
    const std::vector<double> I_dev = dev.field();
    worst_I = std::max(worst_I, max_ulp(I_dev, ref.field()));
    worst_tau = std::max(worst_tau, max_ulp(tau_dev, tau_ref));
    if (test::kExact) {
      EXPECT_EQ(0, std::memcmp(I_dev.data(), ref.field().data(), I_dev.size() * sizeof(double)))
          << c.name << ", rebuild " << rebuild << ": I differs";
      EXPECT_EQ(0, std::memcmp(tau_dev.data(), tau_ref.data(), tau_dev.size() * sizeof(double)))
          << c.name << ", rebuild " << rebuild << ": tau differs";
    } else {
      // FMA contraction moves the crossing heights by rounding only (~1e-16 relative of y <= ny);
      // an edge-function sign flipping at a column through an edge would change I by O(1).
      for (std::size_t n = 0; n < I_dev.size(); ++n) ASSERT_NEAR(I_dev[n], ref.field()[n], 1e-12) << c.name;
    }
    for (double v : ref.field()) inside += v;
    for (Vec3& o : moving.centres) o += Vec3{0.7, 0.15, -0.45};  // next rebuild: the cells have moved
  }
  EXPECT_GT(inside, 0.0) << c.name << ": no interior found (the test would compare zeros)";
  std::printf("[indicator] %s (%s): %zu nodes, %zu cells, 3 rebuilds: I max %.0f ULP, tau max %.0f ULP\n", c.name,
              gpu::build_policy().c_str(), c.g.nodes(), c.centres.size(), worst_I, worst_tau);
}

}  // namespace

TEST(GpuIndicator, SphereAcrossSeamsAndWalls) {
  RBC_REQUIRE_GPU();
  // One sphere across the x = 0 and z = 0 seams (negative unwrapped x), one clipped by the wall.
  check({"spheres, seams and walls", Grid{17, 13, 19}, membrane::make_icosphere(3, 1.0), 3.3,
         {Vec3{0.2, 6.4, -0.7}, Vec3{9.1, 1.5, 10.3}}});
}

TEST(GpuIndicator, RbcsWithSharedBoxNodes) {
  RBC_REQUIRE_GPU();
  // Three RBCs (odd count), axis along z of the mesh, boxes overlapping in x so that nodes are
  // shared and the launches must follow the reference's cell order.
  check({"rbcs, shared box nodes", Grid{33, 11, 21}, membrane::make_rbc_mesh(2, membrane::EvansFungShape{}), 4.0,
         {Vec3{5.3, 5.5, 10.2}, Vec3{13.6, 5.2, 10.9}, Vec3{21.4, 5.9, 9.7}}});
}

TEST(GpuIndicator, EmptyAndSingleColumnCells) {
  RBC_REQUIRE_GPU();
  // Small spheres: a box of one or two columns, and one whose box holds no column centre.
  check({"small spheres", Grid{5, 7, 3}, membrane::make_icosphere(2, 1.0), 0.3,
         {Vec3{2.5, 3.5, 1.5}, Vec3{1.02, 2.0, 0.98}, Vec3{4.5, 5.2, 2.4}}});
}
