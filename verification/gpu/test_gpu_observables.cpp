// GPU cell observables against the reference: random valid states of an
// icosphere and an Evans-Fung RBC mesh at levels 2 and 3, 1, 3 and 7 cells (odd counts: no size a
// multiple of the 256-thread block), nodes perturbed randomly, random loads, velocities and
// tensions. Every stage (nodal area and normal, element areas, stresslets, volume moments and
// equivalent ellipsoids, mean tensions) and the whole summary (summarize vs
// reference::summarize_cells). Verification build (RBC_VERIFY): 0 ULP required. Fast build: the
// deviation is measured, printed, and bounded (see kFastRelTol).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cells/observable_sums.hpp"
#include "core/membrane/evans_fung.hpp"
#include "core/membrane/icosphere.hpp"
#include "core/membrane/membrane_reference.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/gpu_coupling_points.hpp"
#include "gpu/gpu_observables.hpp"
#include "reference/cell_observables.hpp"
#include "reference/coupling_points.hpp"
#include "reference/membrane_volume.hpp"
#include "verification/gpu/gpu_test_util.hpp"
#include "verification/gpu/ulp.hpp"

using namespace rbc;
using membrane::TriMesh;
using test::kExact;

namespace {

// Fast build: nvcc contracts a*b + c into FMAs, which changes each contracted operation by
// <= 0.5 ulp (the host never contracts). A nodal term is ~60 operations (area vectors of ~6
// incident elements, norm, normal, the stresslet integrand), an element term ~80 (tetrahedron
// moments), so each term differs by <= ~40 ulp ~ 5e-15 relative. The per-cell sums add the same
// terms in the same order on both sides (up to ~2600 node / ~5100 element terms), so a sum differs
// by <= 5e-15 sum|term| (plus its own additions, which round alike): 5e-15 relative to the sum for
// the like-signed areas and volumes, and for the random loads here (sum|term| / |sum| ~ sqrt(N)
// <= ~50) <= ~3e-13 relative to the largest value. The equivalent ellipsoid and the means are O(1)
// further operations on those sums (the sections here are far from circular, so theta is well
// conditioned). 1e-12, relative to the largest value of each compared array, leaves a margin of 3.
constexpr double kFastRelTol = 1e-12;

struct MeshCase {
  std::string name;
  TriMesh mesh;
};

std::vector<MeshCase> meshes() {
  return {{"icosphere L2", membrane::make_icosphere(2, 1.0)},
          {"icosphere L3", membrane::make_icosphere(3, 1.0)},
          {"Evans-Fung L2", membrane::make_rbc_mesh(2)},
          {"Evans-Fung L3", membrane::make_rbc_mesh(3)}};
}
const int kCells[] = {1, 3, 7};

double mean_edge(const TriMesh& m) {
  double s = 0;
  for (const membrane::Tri& t : m.elements)
    for (int k = 0; k < 3; ++k) s += norm(m.x[t.v[(k + 1) % 3]] - m.x[t.v[k]]);
  return s / (3.0 * m.num_elements());
}

// A random valid state of ncells cells in lattice units: per node a perturbation of 5 % of the
// mean edge length (elements stay valid), a per-cell stretch, a rotation about x (the y-z shear
// plane section stays far from circular and its inclination away from the +-pi/2 fold), scale
// a0 = 4.5 and a translation; random loads F, velocities v (per node) and tensions T1, T2 (per
// element).
struct State {
  std::vector<Vec3> x, F, v;
  std::vector<double> T1, T2;
};

State random_state(const membrane::MembraneReference& ref, int ncells, unsigned seed) {
  const TriMesh& M = ref.mesh;
  const double amp = 0.05 * mean_edge(M), a0 = 4.5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  for (int c = 0; c < ncells; ++c) {
    const double sx = 1.0 + 0.01 * c, sy = 0.9 - 0.01 * c, sz = 1.2 + 0.02 * c;
    const double ang = 0.4 + 0.05 * c, ca = std::cos(ang), sa = std::sin(ang);
    const Vec3 shift{20.0 + 11.0 * c, 16.5 - 0.75 * c, 24.25 + 5.5 * c};
    for (const Vec3& X : M.x) {
      const Vec3 p = X + amp * Vec3{u(rng), u(rng), u(rng)};
      const Vec3 q{sx * p.x, sy * p.y, sz * p.z};
      s.x.push_back(a0 * Vec3{q.x, ca * q.y - sa * q.z, sa * q.y + ca * q.z} + shift);
      s.F.push_back(1e-3 * Vec3{u(rng), u(rng), u(rng)});
      s.v.push_back(1e-2 * Vec3{u(rng), u(rng), u(rng)});
    }
  }
  const std::size_t ne = static_cast<std::size_t>(ncells) * M.num_elements();
  for (std::size_t e = 0; e < ne; ++e) {
    s.T1.push_back(1.0 + 0.5 * u(rng));
    s.T2.push_back(0.3 * u(rng));
  }
  return s;
}

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> d;
  d.reserve(3 * v.size());
  for (const Vec3& a : v) d.insert(d.end(), {a.x, a.y, a.z});
  return d;
}
std::vector<double> flat(const std::vector<cells::Sym3>& v) {
  std::vector<double> d;
  for (const cells::Sym3& a : v) d.insert(d.end(), {a.xx, a.yy, a.zz, a.yz, a.xz, a.xy});
  return d;
}
std::vector<double> flat(const std::vector<cells::VolumeMoments>& v) {
  std::vector<double> d;
  for (const cells::VolumeMoments& a : v)
    d.insert(d.end(), {a.V, a.m1.x, a.m1.y, a.m1.z, a.m2.xx, a.m2.yy, a.m2.zz, a.m2.yz, a.m2.xz, a.m2.xy});
  return d;
}
std::vector<double> flat(const std::vector<cells::EquivalentEllipsoid>& v) {
  std::vector<double> d;
  for (const cells::EquivalentEllipsoid& e : v) {
    d.insert(d.end(), {e.volume, e.centroid.x, e.centroid.y, e.centroid.z, e.a_max, e.a_min, e.D3, e.L, e.B, e.D,
                       e.theta, e.theta_major});
    for (int k = 0; k < 3; ++k) d.insert(d.end(), {e.semi_axes[k], e.axes[k].x, e.axes[k].y, e.axes[k].z});
  }
  return d;
}

// Largest deviation seen in one TEST, printed at its end.
struct Worst {
  std::uint64_t max_ulp = 0;
  double max_rel = 0;
  std::size_t values = 0;
  void print(const char* stage) const {
    std::printf("[observables] %s (%s): %zu values, max %llu ULP, max rel %.3g\n", stage,
                kExact ? "verification build" : "fast build", values, static_cast<unsigned long long>(max_ulp),
                max_rel);
  }
};

void expect_agree(const std::vector<double>& gpu, const std::vector<double>& ref, const std::string& what,
                  Worst& worst) {
  ASSERT_EQ(gpu.size(), ref.size()) << what;
  ASSERT_FALSE(ref.empty()) << what;
  const test::Deviation d = test::compare(gpu, ref);
  worst.max_ulp = std::max(worst.max_ulp, d.max_ulp);
  worst.max_rel = std::max(worst.max_rel, d.max_rel);
  worst.values += ref.size();
  if (kExact)
    EXPECT_EQ(d.max_ulp, 0u) << what << ": " << d.differing << " of " << ref.size() << " values differ, max "
                             << d.max_ulp << " ULP";
  else
    EXPECT_LE(d.max_rel, kFastRelTol) << what << " (max " << d.max_ulp << " ULP)";
}

std::string label(const MeshCase& m, int ncells) { return m.name + ", " + std::to_string(ncells) + " cell(s)"; }

// T_iso as reference::MembraneMechanics::T_iso computes it.
std::vector<double> iso(const std::vector<double>& T1, const std::vector<double>& T2) {
  std::vector<double> t(T1.size());
  for (std::size_t e = 0; e < t.size(); ++e) t[e] = cells::isotropic_tension(T1[e], T2[e]);
  return t;
}

// body(m, ref, gpu, nc, state) for every mesh and cell count, one GpuObservables per mesh (its
// buffers are resized between cell counts); state seeded with seed + nc.
template <class Body>
void for_each_case(unsigned seed, Body body) {
  for (const MeshCase& m : meshes()) {
    const membrane::MembraneReference ref = membrane::make_membrane_reference(m.mesh);
    gpu::GpuObservables gpu(ref);
    for (int nc : kCells) body(m, ref, gpu, nc, random_state(ref, nc, seed + nc));
  }
}

}  // namespace

TEST(GpuObservables, NodalAreaNormalAndElementAreas) {
  RBC_REQUIRE_GPU();
  Worst an, ea;
  for_each_case(101u, [&](const MeshCase& m, const membrane::MembraneReference& ref, gpu::GpuObservables& gpu,
                         int nc, const State& s) {
    const std::string what = label(m, nc);
    std::vector<double> ag, ar;
    std::vector<Vec3> ng, nr;
    gpu.nodal_area_normal(s.x, ag, ng);
    reference::nodal_area_normal(ref, s.x, ar, nr);
    expect_agree(ag, ar, what + " nodal area", an);
    expect_agree(flat(ng), flat(nr), what + " nodal normal", an);
    gpu.element_areas(s.x, ag);
    reference::element_areas(ref.mesh, s.x, ar);
    expect_agree(ag, ar, what + " element areas", ea);
  });
  an.print("nodal area and normal");
  ea.print("element areas");
}

TEST(GpuObservables, Stresslets) {
  RBC_REQUIRE_GPU();
  Worst w;
  for_each_case(202u, [&](const MeshCase& m, const membrane::MembraneReference& ref, gpu::GpuObservables& gpu,
                         int nc, const State& s) {
    for (const double lambda : {1.0, 5.0}) {  // lambda = 1: no viscous term
      std::vector<cells::Sym3> Sg, Sr;
      gpu.cell_stresslets(s.x, s.F, s.v, 1.0 / 6.0, lambda, Sg);
      reference::cell_stresslets(ref, s.x, s.F, s.v, 1.0 / 6.0, lambda, Sr);
      expect_agree(flat(Sg), flat(Sr), label(m, nc) + " stresslet, lambda " + std::to_string(lambda), w);
    }
  });
  w.print("stresslet");
}

TEST(GpuObservables, VolumeMomentsAndEquivalentEllipsoids) {
  RBC_REQUIRE_GPU();
  Worst wm, ws;
  for_each_case(303u, [&](const MeshCase& m, const membrane::MembraneReference& ref, gpu::GpuObservables& gpu,
                         int nc, const State& s) {
    const int nn = ref.topology.num_nodes;
    const std::string what = label(m, nc);
    std::vector<cells::VolumeMoments> mr;
    for (int c = 0; c < nc; ++c) {
      const Vec3* xc = s.x.data() + static_cast<std::size_t>(c) * nn;
      mr.push_back(reference::cell_volume_moments(ref.mesh, xc, reference::cell_centroid(xc, nn)));
    }
    expect_agree(flat(gpu.cell_volume_moments(s.x)), flat(mr), what + " volume moments", wm);
    expect_agree(flat(gpu.cell_shapes(s.x)), flat(reference::cell_shapes(ref.mesh, s.x)),
                 what + " equivalent ellipsoids", ws);
  });
  wm.print("volume moments");
  ws.print("equivalent ellipsoid");
}

TEST(GpuObservables, MeanTensions) {
  RBC_REQUIRE_GPU();
  Worst w;
  for_each_case(404u, [&](const MeshCase& m, const membrane::MembraneReference& ref, gpu::GpuObservables& gpu,
                         int nc, const State& s) {
    const std::vector<double> Ti = iso(s.T1, s.T2);
    std::vector<double> Ae;
    reference::element_areas(ref.mesh, s.x, Ae);
    std::vector<double> tg, tr;
    for (const cells::CellTensions& t : gpu.cell_mean_tensions(s.T1, Ti, Ae)) tg.insert(tg.end(), {t.T1, t.T_iso});
    for (const cells::CellTensions& t : reference::cell_mean_tensions(ref.topology.num_elements, s.T1, Ti, Ae))
      tr.insert(tr.end(), {t.T1, t.T_iso});
    expect_agree(tg, tr, label(m, nc) + " mean tensions", w);
  });
  w.print("mean tensions");
}

TEST(GpuObservables, SummarizeIsSummarizeCells) {
  RBC_REQUIRE_GPU();
  Worst w;
  for_each_case(505u, [&](const MeshCase& m, const membrane::MembraneReference& ref, gpu::GpuObservables& gpu,
                         int nc, const State& s) {
    const cells::ObservableScales k{4.5, 1.0 / 6.0, 2.5e-4, 5.0, 64.0 * 48.0 * 96.0};
    gpu::DeviceBuffer<Vec3> dX, dF, dv;
    gpu::DeviceBuffer<double> dT1, dT2;
    dX.upload(s.x);
    dF.upload(s.F);
    dv.upload(s.v);
    dT1.upload(s.T1);
    dT2.upload(s.T2);
    // the forces' arms at retracted points Y (cells.retraction) in every other case
    const bool at_Y = (nc + static_cast<int>(m.name.size())) % 2 == 1;
    std::vector<Vec3> Y;
    reference::coupling_points(ref, s.x, 0.3, Y);
    gpu::DeviceBuffer<Vec3> dY;
    dY.upload(Y);
    const run::CellObservables og = gpu.summarize(dX.data(), dF.data(), dv.data(), dT1.data(), dT2.data(), nc, k,
                                                  at_Y ? dY.data() : nullptr);
    const run::CellObservables orf =
        reference::summarize_cells(ref, s.x, s.F, s.v, s.T1, iso(s.T1, s.T2), k, at_Y ? &Y : nullptr);
    const std::string what = label(m, nc) + (at_Y ? ", arms at Y" : "");
    // Compared by group, each relative to its own scale: the rheology (one particle stress),
    // then each mean over the cells.
    expect_agree({og.mu_sp, og.N1, og.N2}, {orf.mu_sp, orf.N1, orf.N2}, what + " mu_sp, N1, N2", w);
    expect_agree({og.taylor_D}, {orf.taylor_D}, what + " taylor_D", w);
    expect_agree({og.a_max}, {orf.a_max}, what + " a_max", w);
    expect_agree({og.theta}, {orf.theta}, what + " theta", w);
    expect_agree({og.T1, og.T_iso}, {orf.T1, orf.T_iso}, what + " T1, T_iso", w);
  });
  w.print("summarize");
}

// Retracted coupling points Y = X - r_d n (core/ibm/coupling_point.hpp) and the node carried by
// its point's move, against reference/coupling_points.cpp.
TEST(GpuObservables, CouplingPointsAreTheReferences) {
  RBC_REQUIRE_GPU();
  Worst w;
  for_each_case(606u, [&](const MeshCase& m, const membrane::MembraneReference& ref, gpu::GpuObservables&, int nc,
                         const State& s) {
    const gpu::GpuCouplingPoints gpu(ref);
    const std::string what = label(m, nc);
    std::vector<Vec3> Yr, X1r = s.x;
    reference::coupling_points(ref, s.x, 0.65, Yr);
    expect_agree(flat(gpu.points(s.x, 0.65)), flat(Yr), what + " coupling points", w);
    reference::move_with_coupling_points(Yr, s.v, X1r);  // any Y1: the velocities stand in
    gpu::DeviceBuffer<Vec3> dY0, dY1, dX;
    dY0.upload(Yr);
    dY1.upload(s.v);
    dX.upload(s.x);
    gpu::GpuCouplingPoints::move_with(dY0.data(), dY1.data(), static_cast<int>(s.x.size()), dX.data());
    std::vector<Vec3> X1g;
    dX.download(X1g);
    expect_agree(flat(X1g), flat(X1r), what + " moved nodes", w);
  });
  w.print("coupling points");
}

TEST(GpuObservables, SummarizeNoCells) {
  RBC_REQUIRE_GPU();
  const membrane::MembraneReference ref = membrane::make_membrane_reference(membrane::make_icosphere(2, 1.0));
  gpu::GpuObservables gpu(ref);
  const cells::ObservableScales k{4.5, 1.0 / 6.0, 2.5e-4, 5.0, 1000.0};
  const run::CellObservables o = gpu.summarize(nullptr, nullptr, nullptr, nullptr, nullptr, 0, k);
  const run::CellObservables r = reference::summarize_cells(ref, {}, {}, {}, {}, {}, k);
  EXPECT_EQ(o.mu_sp, r.mu_sp);
  EXPECT_EQ(o.N1, r.N1);
  EXPECT_EQ(o.N2, r.N2);
  EXPECT_EQ(std::isnan(o.taylor_D), std::isnan(r.taylor_D));
  EXPECT_THROW(gpu.summarize(nullptr, nullptr, nullptr, nullptr, nullptr, -1, k), std::invalid_argument);
}
