// Retracted coupling points (cells.retraction = r_d, core/ibm/coupling_point.hpp, decision 55):
// the geometry of Y = X - r_d n, the node carried by its point's move, and the nearly rigid
// sphere's mu_sp/phi against Einstein's 2.5, which is what the retraction is for
// (docs/rheology-accuracy.md section 1; data/validation/capsule_retraction.csv).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/analysis/csv_table.hpp"
#include "core/membrane/icosphere.hpp"
#include "core/membrane/membrane_reference.hpp"
#include "reference/coupling_points.hpp"
#include "verification/coupling/reference_run.hpp"

using namespace rbc;

namespace {

// Two cells of an icosphere of radius R (lattice units), centred at c0 and c0 + (3R, 0, 0).
std::vector<Vec3> two_spheres(const membrane::TriMesh& m, double R, Vec3 c0) {
  std::vector<Vec3> X;
  for (int c = 0; c < 2; ++c)
    for (const Vec3& p : m.x) X.push_back(c0 + Vec3{3.0 * R * c, 0.0, 0.0} + R * p);
  return X;
}

}  // namespace

// r_d = 0 gives the nodes themselves, bit for bit (X - 0 n = X): the paper's method is unchanged.
TEST(CouplingPoints, ZeroRetractionIsTheNodes) {
  const membrane::TriMesh m = membrane::make_icosphere(2, 1.0);
  const auto ref = membrane::make_membrane_reference(m);
  const std::vector<Vec3> X = two_spheres(m, 5.0, {10.0, 12.0, 9.0});
  std::vector<Vec3> Y;
  reference::coupling_points(ref, X, 0.0, Y);
  ASSERT_EQ(Y.size(), X.size());
  for (std::size_t i = 0; i < X.size(); ++i) {
    EXPECT_EQ(Y[i].x, X[i].x);
    EXPECT_EQ(Y[i].y, X[i].y);
    EXPECT_EQ(Y[i].z, X[i].z);
  }
}

// On a sphere every point moves r_d inward along its own cell's radius. |X - Y| = r_d to the
// rounding of a unit normal (1e-15 relative). The area-weighted normal of a level-3 icosphere
// leans off the radius by an angle eps of at most ~1e-2 (the mesh's facets), which moves |Y - c|
// from R - r_d by r_d eps^2/2 outward plus R eps^2/2 from the node's own offset: below 1e-3 dx.
TEST(CouplingPoints, SpherePointsMoveInwardAlongTheRadius) {
  const membrane::TriMesh m = membrane::make_icosphere(3, 1.0);
  const auto ref = membrane::make_membrane_reference(m);
  const double R = 5.0, r_d = 0.65;
  const Vec3 c0{10.0, 12.0, 9.0};
  const std::vector<Vec3> X = two_spheres(m, R, c0);
  std::vector<Vec3> Y;
  reference::coupling_points(ref, X, r_d, Y);
  const std::size_t nn = m.x.size();
  double worst_len = 0, worst_radius = 0;
  for (std::size_t i = 0; i < X.size(); ++i) {
    const Vec3 c = c0 + Vec3{3.0 * R * static_cast<double>(i / nn), 0.0, 0.0};
    worst_len = std::fmax(worst_len, std::fabs(norm(X[i] - Y[i]) - r_d));
    worst_radius = std::fmax(worst_radius, std::fabs(norm(Y[i] - c) - (norm(X[i] - c) - r_d)));
  }
  std::printf("max | |X - Y| - r_d | = %.2e, max | |Y - c| - (|X - c| - r_d) | = %.2e dx\n", worst_len, worst_radius);
  EXPECT_LT(worst_len, 1e-14);
  EXPECT_LT(worst_radius, 1e-3);
}

// The node is carried by its point's displacement: X + (Y1 - Y0), so a uniform translation d of
// the points moves every node by d (to the rounding of the two subtractions, 4 ulp of |X|).
TEST(CouplingPoints, NodesFollowTheirPointsDisplacement) {
  const membrane::TriMesh m = membrane::make_icosphere(2, 1.0);
  const auto ref = membrane::make_membrane_reference(m);
  const std::vector<Vec3> X0 = two_spheres(m, 5.0, {10.0, 12.0, 9.0});
  std::vector<Vec3> Y0, Y1, X = X0;
  reference::coupling_points(ref, X0, 0.5, Y0);
  const Vec3 d{0.013, -0.002, 0.021};
  for (const Vec3& y : Y0) Y1.push_back(y + d);
  reference::move_with_coupling_points(Y0, Y1, X);
  for (std::size_t i = 0; i < X.size(); ++i) EXPECT_LT(norm(X[i] - (X0[i] + d)), 4 * 2.2e-16 * norm(X0[i])) << i;
  std::vector<Vec3> short_Y1(Y1.begin(), Y1.end() - 1);
  EXPECT_THROW(reference::move_with_coupling_points(Y0, short_Y1, X), std::invalid_argument);
}

// The nearly rigid capsule of data/validation/capsule_retraction.cases (Skalak C = 1, Ca0 = 0.01,
// a0 = 6, level 3, TRT Lambda = 3/16 at tau0 = 2, a third of BGK's steps; box 6 x 8 x 8 a0),
// mu_sp/phi over strain (3, 4]. Without the retraction it is 3.541 (+39% over Einstein plus the
// box's 2%, docs/accuracy.md sections 3, 4 and 8); at r_d = 0.65 dx (the rigid sphere's effective
// offset c, docs/rheology-accuracy.md) it is 2.635 (+3.3%; BGK at tau0 = 1: 2.605, and 2.562 at
// a0 = 8). Bound: Einstein's 2.5 plus the box's 2% (2.55), within the 5% target of
// docs/accuracy.md; fails if the retraction or the stresslet's arm at Y is lost (both move it by
// 10% or more).
TEST(Retraction, NearlyRigidSphereViscosityWithinFivePercentOfEinstein) {
  const char* text = R"(
[domain]
a0_nodes = 6
H = 8.0
Lx = 6.0
Lz = 8.0
[fluid]
Re = 0.2
tau0 = 2.0
collision = "trt"
[shear]
mode = "steady"
t_end = 4.0
sample_interval = 0.05
[cells]
count = 1
shape = "sphere"
mesh_level = 3
law = "skalak"
C = 1.0
Ca0 = 0.01
lambda = 1.0
kb = 0.0
retraction = 0.65
[output]
vtk = false
)";
  const std::string dir = testing::TempDir() + "retraction_rigid_a6";
  test::run_reference_scene(text, "rigid_retraction", dir);
  const auto t = analysis::CsvTable::read(dir + "/timeseries.csv");
  const std::vector<double>& time = t.column("t");
  const std::vector<double>& mu = t.column("mu_sp");
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] > 3.0) sum += mu[i], ++n;
  ASSERT_GT(n, 0);
  const double phi = 4.0 * M_PI / 3.0 / (6.0 * 8.0 * 8.0), ratio = sum / n / phi;
  std::printf("a0 = 6, TRT tau0 = 2, r_d = 0.65: mu_sp/phi = %.4f (Einstein + box 2.55: %+.1f%%)\n", ratio, 100 * (ratio / 2.55 - 1));
  EXPECT_NEAR(ratio / 2.55, 1.0, 0.05);
}
