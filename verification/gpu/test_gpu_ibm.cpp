// GPU immersed-boundary stages against the reference: interpolation, gather
// spreading (incl. Clear::touched over several calls), Euler and RK4 marker updates, on awkward
// grids (not multiples of any block; nz = 3 < 4 wraps one marker's stencil onto itself) with
// 1, 7 and 1001 markers in the bulk, on and one spacing beyond both walls, one spacing inside
// them, and far across the periodic seams (unwrapped x, z). The three spreadings (sorted gather,
// integer atomics, tiles) add in fixed point: the same bits as each other in every build.
// Verification build (RBC_VERIFY): 0 ULP against the reference required; fast build: bounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/ibm/interpolate_velocity.hpp"
#include "core/ibm/marker_bins.hpp"
#include "gpu/device_buffer.hpp"
#include "gpu/device_fixed_scale.hpp"
#include "gpu/gpu_ibm.hpp"
#include "gpu/gpu_tiled_spreading.hpp"
#include "reference/ibm_interpolation.hpp"
#include "reference/ibm_node_update.hpp"
#include "reference/ibm_spreading.hpp"
#include "verification/gpu/gpu_test_util.hpp"
#include "verification/gpu/ulp.hpp"

using namespace rbc;
using ibm::NodeIntegrator;
using test::kExact;

namespace {

// Fast build: the device may contract a*b + c into an FMA (the cosine polynomials, D = phi phi
// phi, and every D u / D F term of the sums); each contraction changes one rounding by at most
// 1/2 ulp of its term. A sum of n terms then deviates by <= n eps sum|terms| (n <= 64 for an
// interpolation; a few hundred for a spread node in the dense cases), far below 1e-12 of the
// largest value for the fields used here (no catastrophic cancellation at the largest node).
constexpr double kFastRelTol = 1e-12;

const Grid kGrids[] = {{17, 11, 13}, {5, 7, 3}, {33, 9, 6}, {4, 4, 4}};
const int kCounts[] = {1, 7, 1001};

std::string label(const Grid& g, std::size_t M) {
  return std::to_string(g.nx) + "x" + std::to_string(g.ny) + "x" + std::to_string(g.nz) + ", M = " +
         std::to_string(M);
}

// Markers: the edge cases first, then cycling through bulk / bottom band / top band / seams.
// Every marker satisfies |Y - ny/2| <= ny/2 + 1 (check_markers_in_channel).
std::vector<Vec3> markers(const Grid& g, int M, unsigned seed) {
  const double nx = g.nx, ny = g.ny, nz = g.nz;
  const std::vector<Vec3> special = {
      {nx + 0.25, -1.0, -nz - 0.75},                                    // one spacing beyond the bottom wall
      {-2.5, ny + 1.0, 3.0},                                            // one beyond the top wall, s_x = 0
      {0.5, 0.0, nz - 0.5},                                             // bottom wall plane, on node centres
      {2 * nx - 1e-9, ny, 0.0},                                         // top wall plane
      {std::nextafter(1.5, 0.0), 1.0, std::nextafter(nz + 0.5, 0.0)},   // s just below 1; Y one spacing inside
      {1000 * nx + 0.3, 0.5 * ny, -1000 * nz - 0.1},                    // far across both seams
      {0.3 * nx, ny - 1.0, 0.7 * nz}};                                  // one spacing below the top wall
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Vec3> X;
  X.reserve(M);
  for (int m = 0; m < M; ++m) {
    if (m < static_cast<int>(special.size())) {
      X.push_back(special[m]);
      continue;
    }
    const double a = U(rng), b = U(rng), c = U(rng);
    switch (m % 4) {
      case 0: X.push_back({nx * a, 2 + (ny - 4) * b, nz * c}); break;                 // bulk
      case 1: X.push_back({nx * a, -1 + 2.5 * b, nz * c}); break;                     // Y in [-1, 1.5)
      case 2: X.push_back({nx * a, ny + 1 - 2.5 * b, nz * c}); break;                 // Y in (ny-1.5, ny+1]
      default: X.push_back({(7 * a - 3) * nx, ny * b, (7 * c - 3) * nz}); break;      // x, z in [-3n, 4n)
    }
  }
  return X;
}

std::vector<Vec3> random_vectors(std::size_t M, double amp, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-amp, amp);
  std::vector<Vec3> F(M);
  for (Vec3& f : F) f = {U(rng), U(rng), U(rng)};
  return F;
}

// Random SoA velocity field; uy = 0 everywhere when `planar` (then v_y = 0 exactly, markers
// keep their Y and stay in the channel over many steps).
std::vector<double> random_field(const Grid& g, double amp, unsigned seed, bool planar = false) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-amp, amp);
  std::vector<double> u(3 * g.nodes());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = U(rng);
  if (planar) std::fill(u.begin() + g.nodes(), u.begin() + 2 * g.nodes(), 0.0);
  return u;
}

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& p : v) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}

void expect_agree(const test::Deviation& d, const std::string& what) {
  if (kExact) {
    EXPECT_EQ(d.max_ulp, 0u) << what << ": " << d.differing << " values differ, max " << d.max_ulp << " ULP";
  } else {
    EXPECT_LE(d.max_rel, kFastRelTol) << what << " (max " << d.max_ulp << " ULP)";
  }
}

// Positions: |a - b| / max(1, |b|) (a relative-to-max scale would hide the small coordinates
// behind the far-unwrapped marker at ~1000 n).
double position_deviation(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const std::vector<double> fa = flat(a), fb = flat(b);
  double d = 0;
  for (std::size_t i = 0; i < fa.size(); ++i) d = std::max(d, std::fabs(fa[i] - fb[i]) / std::max(1.0, std::fabs(fb[i])));
  return d;
}

struct Worst {
  std::uint64_t ulp = 0;
  double rel = 0;
  void add(const test::Deviation& d) { ulp = std::max(ulp, d.max_ulp), rel = std::max(rel, d.max_rel); }
};

const WallSpeeds kWalls{0.013, -0.007};

}  // namespace

TEST(GpuIbm, InterpolationAwkwardGridsAllMarkerPlacements) {
  RBC_REQUIRE_GPU();
  Worst w;
  for (const Grid& g : kGrids)
    for (int M : kCounts) {
      gpu::GpuImmersedBoundary ib(g);
      const auto X = markers(g, M, 11u + M);
      const auto u = random_field(g, 0.1, 5u + g.nx);
      std::vector<Vec3> vr, vg;
      reference::interpolate_velocities(u, g, kWalls, X, vr);
      ib.interpolate_velocities(u, kWalls, X, vg);
      ASSERT_EQ(vg.size(), vr.size());
      const auto d = test::compare(flat(vg), flat(vr));
      w.add(d);
      expect_agree(d, "interpolation " + label(g, M));
    }
  std::printf("  [%s] interpolation: max %llu ULP, max rel %.3e\n", gpu::build_policy().c_str(),
              static_cast<unsigned long long>(w.ulp), w.rel);
}

// Gather spreading vs reference::ForceSpreader (Clear::all): the field and the touched nodes.
// 1001 markers on 5x7x3 and 4x4x4 put hundreds of contributions on each node.
TEST(GpuIbm, GatherSpreadingAwkwardGridsAllMarkerPlacements) {
  RBC_REQUIRE_GPU();
  Worst w;
  for (const Grid& g : kGrids)
    for (int M : kCounts) {
      gpu::GpuImmersedBoundary ib(g);
      reference::ForceSpreader sp(g);
      const auto X = markers(g, M, 21u + M);
      const auto F = random_vectors(X.size(), 1.0, 22u + M);
      std::vector<double> fr(3 * g.nodes()), fg;
      sp.spread(X, F, fr, reference::ForceSpreader::Clear::all);
      ib.spread_forces(X, F, fg);
      const auto d = test::compare(fg, fr);
      w.add(d);
      expect_agree(d, "gather spreading " + label(g, M));
      // Node indices are integer arithmetic: identical in every build.
      EXPECT_EQ(ib.touched_nodes(), sp.touched_nodes()) << label(g, M);
    }
  std::printf("  [%s] gather spreading: max %llu ULP, max rel %.3e\n", gpu::build_policy().c_str(),
              static_cast<unsigned long long>(w.ulp), w.rel);
}

// One Euler and one RK4 step from every placement on a full random field; then 20 steps of each
// on a field with u_y = 0 (markers move up to ~1 spacing per step in x and z, crossing nodes and
// seams, and keep their Y), compared after every step.
TEST(GpuIbm, EulerAndRk4UpdatesStepByStep) {
  RBC_REQUIRE_GPU();
  Worst w;
  double fast_dev = 0;
  // Random placements, and a cluster of 1001 markers within 2.5 spacings on a larger grid
  // (the stencils of a warp overlapping, as in a Morton-ordered membrane).
  struct Case {
    Grid g;
    int M;
    bool clustered;
  };
  std::vector<Case> cases;
  for (const Grid& g : kGrids)
    for (int M : kCounts) cases.push_back({g, M, false});
  cases.push_back({Grid{40, 24, 36}, 1001, true});
  // Both ways of reading the packed velocity (GpuImmersedBoundary::set_velocity_loads): the same
  // doubles, so each is held to the reference alike. The odd-sized grids (17 x 11 x 13, 5 x 7 x 3)
  // have an even last node, whose uz the paired loads read alone: the markers on the top wall
  // plane at the x seam reach it.
  using Loads = gpu::GpuImmersedBoundary::VelocityLoads;
  for (const Case& c : cases)
    for (Loads loads : {Loads::scalar, Loads::pairs})
    for (NodeIntegrator integ : {NodeIntegrator::euler, NodeIntegrator::rk4}) {
      const Grid& g = c.g;
      const int M = c.M;
      const std::string what = std::string(integ == NodeIntegrator::rk4 ? "rk4 " : "euler ") + label(g, M) +
                               (c.clustered ? ", clustered" : "") + (loads == Loads::pairs ? ", 16-byte loads" : "");
      gpu::GpuImmersedBoundary ib(g);
      ib.set_velocity_loads(loads);
      auto X0 = markers(g, M, 31u + M);
      if (c.clustered)
        for (std::size_t m = 0; m < X0.size(); ++m)  // a ball of radius 2.5 around (20, 12, 18)
          X0[m] = Vec3{20.0, 12.0, 18.0} + 2.5 * std::cbrt((m + 0.5) / M) *
                                               Vec3{std::sin(0.7 * m) * std::cos(1.3 * m),
                                                    std::sin(0.7 * m) * std::sin(1.3 * m), std::cos(0.7 * m)};
      {
        const auto u = random_field(g, 0.1, 7u + g.nz);
        std::vector<Vec3> Xr = X0, Xg = X0;
        reference::advance_markers(u, g, kWalls, integ, 1.0, Xr);
        ib.advance_markers(u, kWalls, integ, 1.0, Xg);
        const auto d = test::compare(flat(Xg), flat(Xr));
        w.add(d);
        if (kExact) {
          EXPECT_EQ(d.max_ulp, 0u) << what << " single step: " << d.differing << " values differ";
        } else {
          EXPECT_LE(position_deviation(Xg, Xr), kFastRelTol) << what;
        }
        fast_dev = std::max(fast_dev, position_deviation(Xg, Xr));
      }
      const auto u = random_field(g, 1.0, 8u + g.nx, /*planar=*/true);
      std::vector<Vec3> Xr = X0, Xg = X0;
      for (int n = 0; n < 20; ++n) {
        reference::advance_markers(u, g, kWalls, integ, 0.7, Xr);
        ib.advance_markers(u, kWalls, integ, 0.7, Xg);
        const auto d = test::compare(flat(Xg), flat(Xr));
        w.add(d);
        fast_dev = std::max(fast_dev, position_deviation(Xg, Xr));
        if (kExact) {
          ASSERT_EQ(d.max_ulp, 0u) << what << " step " << n << ": " << d.differing << " values differ";
        } else {
          ASSERT_LE(position_deviation(Xg, Xr), kFastRelTol) << what << " step " << n;
        }
      }
    }
  std::printf("  [%s] marker updates (euler, rk4; 1 + 20 steps): max %llu ULP, max |dX|/max(1,|X|) %.3e\n",
              gpu::build_policy().c_str(), static_cast<unsigned long long>(w.ulp), fast_dev);
}

// The node update's register caps (GpuImmersedBoundary::set_node_update_blocks: 4 and 8 blocks
// per SM, a benchmark switch): the same kernel source, so in the verification build the same
// bits as the uncapped launch (0 ULP); the fast build lets ptxas contract each instantiation on its
// own, so there the deviation is bounded as the reference comparison above is (kFastRelTol).
TEST(GpuIbm, NodeUpdateRegisterCapsGiveTheSameMarkers) {
  RBC_REQUIRE_GPU();
  const Grid g{40, 24, 36};
  const auto u = random_field(g, 0.1, 91u);
  const auto X0 = markers(g, 5000, 92u);
  gpu::GpuImmersedBoundary ib(g);
  std::vector<Vec3> X1 = X0;
  ib.advance_markers(u, kWalls, NodeIntegrator::rk4, 1.0, X1);
  for (int b : {4, 8}) {
    ib.set_node_update_blocks(b);
    std::vector<Vec3> Xb = X0;
    ib.advance_markers(u, kWalls, NodeIntegrator::rk4, 1.0, Xb);
    if (kExact)
      EXPECT_EQ(test::compare(flat(Xb), flat(X1)).max_ulp, 0u) << b << " blocks per SM";
    else
      EXPECT_LE(position_deviation(Xb, X1), kFastRelTol) << b << " blocks per SM";
  }
  EXPECT_THROW(ib.set_node_update_blocks(3), std::invalid_argument);
}

// Device API with Clear::touched over several calls: markers move, their number changes (also
// to 0), some calls take the atomic path. After every call the field equals a fresh
// full-clear gather spread of the same markers (the GPU's own: bitwise in every build; the
// reference's: 0 ULP in the verification build), and nothing outside the field is written.
// The field starts as garbage: the first call must clear everything.
TEST(GpuIbm, ClearTouchedOverMovingMarkersEqualsFreshSpread) {
  RBC_REQUIRE_GPU();
  const Grid g{17, 11, 13};
  const std::size_t N = g.nodes(), pad = 4096;
  const double guard = 12345.0;
  gpu::GpuImmersedBoundary ib(g), fresh(g);
  gpu::DeviceBuffer<double> field;
  field.upload(std::vector<double>(3 * N + 2 * pad, guard));
  gpu::DeviceBuffer<Vec3> dX, dF;
  const auto X0 = markers(g, 1001, 41);
  struct Call { int M; bool atomic; };
  const Call calls[] = {{1001, false}, {7, false}, {1, false}, {1001, true}, {500, false},
                        {0, false},    {1001, true}, {0, true}, {1001, false}, {1001, false}};
  int step = 0;
  for (const Call& c : calls) {
    std::vector<Vec3> X(X0.begin(), X0.begin() + c.M);
    for (Vec3& p : X) p = p + static_cast<double>(step) * Vec3{0.7, 0.0, -1.3};  // moving, Y kept
    const auto F = random_vectors(X.size(), 1.0, 50u + step);
    dX.upload(X);
    dF.upload(F);
    if (c.atomic) ib.spread_atomic(dX.data(), dF.data(), c.M, field.data() + pad);
    else ib.spread(dX.data(), dF.data(), c.M, field.data() + pad);
    std::vector<double> all;
    field.download(all);
    for (std::size_t i = 0; i < pad; ++i) {
      ASSERT_EQ(all[i], guard) << "call " << step << ": written before the field";
      ASSERT_EQ(all[pad + 3 * N + i], guard) << "call " << step << ": written after the field";
    }
    const std::vector<double> f(all.begin() + pad, all.begin() + pad + 3 * N);
    std::vector<double> ff, fr;
    fresh.spread_forces(X, F, ff);
    reference::spread_forces(g, X, F, fr);
    const std::string what = "call " + std::to_string(step) + (c.atomic ? " (atomic)" : " (gather)") +
                             ", M = " + std::to_string(c.M);
    EXPECT_EQ(test::compare(f, ff).max_ulp, 0u) << what << " vs fresh GPU spread";
    expect_agree(test::compare(f, fr), what + " vs reference");
    if (c.M == 0) {
      EXPECT_EQ(f, std::vector<double>(3 * N, 0.0)) << what;
    }
    ++step;
  }
}

// The tiled spreading (gpu/gpu_tiled_spreading.hpp) against the reference and the GPU's gather,
// on the same grids and placements, plus 5,000 markers in the small grids (many per bin: a
// large fixed-point reach bound), then over moving markers on one device field (the zeroing of
// the previous call's tiles, and M = 0), and a 70 x 40 x 60 grid (several tiles per axis,
// partial tiles, runs split at the seams).
TEST(GpuIbm, TiledSpreadingEqualsReference) {
  RBC_REQUIRE_GPU();
  Worst w;
  std::vector<Grid> grids(std::begin(kGrids), std::end(kGrids));
  grids.push_back({70, 40, 60});
  using Map = gpu::TileScatterMapping;
  struct Variant {
    gpu::SharedAccumulator acc;
    Map mapping;
    int edge;
  };
  for (const Variant v : {Variant{gpu::SharedAccumulator::split32, Map::candidates, 8},
                          Variant{gpu::SharedAccumulator::u64, Map::candidates, 8},
                          Variant{gpu::SharedAccumulator::split32, Map::strided_candidates, 8},
                          Variant{gpu::SharedAccumulator::split32, Map::entries, 8},
                          Variant{gpu::SharedAccumulator::u64, Map::entries, 8},
                          Variant{gpu::SharedAccumulator::split32, Map::candidates_capped, 8},
                          Variant{gpu::SharedAccumulator::u64, Map::candidates_capped, 8},
                          Variant{gpu::SharedAccumulator::split32, Map::candidates, 16},
                          Variant{gpu::SharedAccumulator::split32, Map::candidates_capped, 16},
                          Variant{gpu::SharedAccumulator::split32, Map::entries, 16},
                          Variant{gpu::SharedAccumulator::digits16, Map::candidates, 8},
                          Variant{gpu::SharedAccumulator::digits16, Map::candidates_capped, 8},
                          Variant{gpu::SharedAccumulator::digits16, Map::entries, 8},
                          Variant{gpu::SharedAccumulator::digits16, Map::candidates, 16}})
    for (const Grid& g : grids)
      for (int M : {1, 7, 1001, 5000}) {
        const gpu::SharedAccumulator acc = v.acc;
        gpu::GpuTiledSpreader tiled(g);
        tiled.set_shared_accumulator(acc);
        tiled.set_scatter_mapping(v.mapping);
        tiled.set_tile_edge(v.edge);
        gpu::GpuImmersedBoundary ib(g);
        const auto X = markers(g, M, 21u + M);
        const auto F = random_vectors(X.size(), 1.0, 22u + M);
        std::vector<double> fr, ft, fg;
        reference::ForceSpreader sp(g);
        fr.assign(3 * g.nodes(), 0.0);
        sp.spread(X, F, fr);
        tiled.spread_forces(X, F, ft);
        ib.spread_forces(X, F, fg);
        const std::string at = label(g, M) +
                               (acc == gpu::SharedAccumulator::u64        ? ", u64"
                                : acc == gpu::SharedAccumulator::digits16 ? ", digits16"
                                                                          : ", split32") +
                               (v.mapping == Map::strided_candidates  ? ", strided"
                                : v.mapping == Map::entries             ? ", per entry"
                                : v.mapping == Map::candidates_capped   ? ", capped registers"
                                                                        : "") +
                               (v.edge == 16 ? ", 16^3 tiles" : "");
        const auto d = test::compare(ft, fr);
        w.add(d);
        expect_agree(d, "tiled spreading " + at);
        EXPECT_EQ(test::compare(ft, fg).max_ulp, 0u) << "tiled vs GPU gather, " << at;
        EXPECT_EQ(tiled.last_scale().e, sp.last_scale().e) << "fused scale, " << at;
        if (acc == gpu::SharedAccumulator::digits16 && M > 1)  // these random markers take the digits path
          EXPECT_LT(tiled.last_most_per_bin() * ibm::entry_bound(1, g), ibm::kDigitTermsMax) << at;
      }
  // The fused scale (maxima taken in the stencil pass): a pile-up of 600 markers in one bin
  // (the bin count sets e), and non-finite forces (NaN field at the touched nodes).
  {
    const Grid g{20, 14, 18};
    std::vector<Vec3> X(600, Vec3{5.3, 6.6, 7.1});
    const auto F = random_vectors(X.size(), 1.0, 31);
    // digits16 falls back to split32 here: 600 markers in a bin exceed its 2^16 entries a node.
    for (const double bad : {1.0, static_cast<double>(NAN), HUGE_VAL})
      for (const gpu::SharedAccumulator acc : {gpu::SharedAccumulator::split32, gpu::SharedAccumulator::digits16})
      for (const Map mapping : {Map::candidates, Map::entries}) {
        std::vector<Vec3> Fb = F;
        Fb[300].z *= bad;
        reference::ForceSpreader sp(g);
        std::vector<double> fr(3 * g.nodes()), ft;
        sp.spread(X, Fb, fr);
        gpu::GpuTiledSpreader tiled(g);
        tiled.set_scatter_mapping(mapping);
        tiled.set_shared_accumulator(acc);
        tiled.spread_forces(X, Fb, ft);
        EXPECT_GE(tiled.last_most_per_bin() * ibm::entry_bound(1, g), ibm::kDigitTermsMax) << "pile-up";
        const ibm::FixedScale s = tiled.last_scale();
        EXPECT_EQ(s.finite, sp.last_scale().finite) << "pile-up, factor " << bad;
        if (s.finite) EXPECT_EQ(s.e, sp.last_scale().e) << "pile-up";
        ASSERT_EQ(ft.size(), fr.size());
        std::size_t differ = 0, nans = 0;
        for (std::size_t i = 0; i < ft.size(); ++i) {
          nans += std::isnan(fr[i]);
          differ += std::isnan(ft[i]) != std::isnan(fr[i]) || (!std::isnan(fr[i]) && ft[i] != fr[i]);
        }
        EXPECT_EQ(differ, 0u) << "pile-up, factor " << bad << (mapping == Map::entries ? ", per entry" : "");
        EXPECT_EQ(nans > 0, bad != 1.0) << "NaN exactly where the reference has it";
      }
  }
  // Several tiles per axis for both edges (8^3: 5 x 3 x 5, 16^3: 3 x 2 x 3), the edge switched
  // on the same field (its first call clears the field), tiles going stale as markers go.
  const Grid g{40, 20, 36};
  gpu::GpuTiledSpreader tiled(g);
  EXPECT_THROW(tiled.set_tile_edge(12), std::invalid_argument) << "only 8 and 16";
  gpu::DeviceBuffer<double> field;
  field.upload(std::vector<double>(3 * g.nodes(), 7.0));  // the first call must clear it all
  gpu::DeviceBuffer<Vec3> dX, dF;
  const auto X0 = markers(g, 1001, 41);
  int step = 0;
  struct Call {
    int M, edge;
  };
  for (const Call call : {Call{1001, 8}, Call{7, 8}, Call{0, 8}, Call{500, 8}, Call{1001, 16}, Call{7, 16},
                          Call{600, 16}, Call{300, 8}}) {
    const int M = call.M;
    tiled.set_tile_edge(call.edge);
    std::vector<Vec3> X(X0.begin(), X0.begin() + M);
    for (Vec3& p : X) p = p + static_cast<double>(step) * Vec3{0.7, 0.0, -1.3};  // moving, Y kept
    const auto F = random_vectors(X.size(), 1.0, 60u + step);
    dX.upload(X);
    dF.upload(F);
    tiled.spread(dX.data(), dF.data(), M, field.data());
    std::vector<double> f, fr;
    field.download(f);
    reference::spread_forces(g, X, F, fr);
    const auto d = test::compare(f, fr);
    w.add(d);
    expect_agree(d, "tiled spreading, call " + std::to_string(step) + ", M = " + std::to_string(M) + ", " +
                        std::to_string(call.edge) + "^3 tiles");
    ++step;
  }
  std::printf("  [%s] tiled spreading: max %llu ULP, max rel %.3e\n", gpu::build_policy().c_str(),
              static_cast<unsigned long long>(w.ulp), w.rel);
}

// The atomic path against the gather: integer atomics add the same fixed-point contributions
// in the hardware's order, which exact sums do not see: 0 ULP in every build. And the device's
// fixed-point scale is the reference's (maxima and counts), also for a non-finite force.
TEST(GpuIbm, AtomicSpreadEqualsGatherBitForBitAndScaleEqualsReference) {
  RBC_REQUIRE_GPU();
  for (const Grid& g : kGrids) {
    gpu::GpuImmersedBoundary ib(g);
    const auto X = markers(g, 1001, 61);
    const auto F = random_vectors(X.size(), 1.0, 62);
    std::vector<double> fg, fa;
    ib.spread_forces(X, F, fg);
    ib.spread_forces_atomic(X, F, fa);
    const auto d = test::compare(fa, fg);
    std::printf("  [%s] atomic vs gather, %s: max %llu ULP, %zu of %zu values differ\n", gpu::build_policy().c_str(),
                label(g, X.size()).c_str(), static_cast<unsigned long long>(d.max_ulp), d.differing, fg.size());
    EXPECT_EQ(d.max_ulp, 0u) << label(g, X.size());
    for (const double bad : {1.0, static_cast<double>(NAN), HUGE_VAL}) {
      std::vector<Vec3> Fb = F;
      Fb[X.size() / 2].y *= bad;
      reference::ForceSpreader sp(g);
      std::vector<double> fr(3 * g.nodes());
      sp.spread(X, Fb, fr);
      gpu::DeviceFixedScale scale(g);
      gpu::DeviceBuffer<Vec3> dX, dF;
      dX.upload(X);
      dF.upload(Fb);
      scale.compute(dX.data(), dF.data(), static_cast<int>(X.size()));
      const ibm::FixedScale s = scale.download();
      EXPECT_EQ(s.finite, sp.last_scale().finite) << label(g, X.size()) << ", factor " << bad;
      if (s.finite) EXPECT_EQ(s.e, sp.last_scale().e) << label(g, X.size());
    }
  }
}

// The host wrappers check like the reference (same exception types).
TEST(GpuIbm, HostWrappersRejectWhatTheReferenceRejects) {
  RBC_REQUIRE_GPU();
  const Grid g{8, 6, 8};
  gpu::GpuImmersedBoundary ib(g);
  const auto u = random_field(g, 0.1, 1);
  std::vector<Vec3> v;
  std::vector<double> f;
  for (const Vec3& bad : {Vec3{1, -1.01, 1}, Vec3{1, 7.01, 1}, Vec3{NAN, 2, 2}, Vec3{1, 2, INFINITY}}) {
    std::vector<Vec3> X = {{2, 3, 2}, bad}, Xr = X;
    const std::vector<Vec3> F(2, Vec3{1, 0, 0});
    EXPECT_THROW(reference::interpolate_velocities(u, g, kWalls, X, v), std::domain_error);
    EXPECT_THROW(ib.interpolate_velocities(u, kWalls, X, v), std::domain_error);
    EXPECT_THROW(reference::spread_forces(g, X, F, f), std::domain_error);
    EXPECT_THROW(ib.spread_forces(X, F, f), std::domain_error);
    EXPECT_THROW(ib.spread_forces_atomic(X, F, f), std::domain_error);
    EXPECT_THROW(reference::advance_markers(u, g, kWalls, NodeIntegrator::rk4, 1.0, Xr), std::domain_error);
    EXPECT_THROW(ib.advance_markers(u, kWalls, NodeIntegrator::rk4, 1.0, X), std::domain_error);
  }
  const std::vector<Vec3> X = {{2, 3, 2}};
  EXPECT_THROW(ib.spread_forces(X, {}, f), std::invalid_argument);
  EXPECT_THROW(ib.interpolate_velocities(std::vector<double>(5), kWalls, X, v), std::invalid_argument);
  const Grid thin{8, 3, 8};
  gpu::GpuImmersedBoundary ib_thin(thin);
  EXPECT_THROW(ib_thin.spread_forces({{2, 1.5, 2}}, {{1, 0, 0}}, f), std::invalid_argument);
  EXPECT_THROW(reference::spread_forces(thin, {{2, 1.5, 2}}, {{1, 0, 0}}, f), std::invalid_argument);
}

// The device path does not check markers; far outside the channel it must still stay inside
// the arrays (mirror_row clamps the rows, x and z wrap): guards around the field intact, no
// CUDA error. (Run under compute-sanitizer to check the reads as well.)
TEST(GpuIbm, DevicePathStaysInsideArraysForMarkersOutsideTheChannel) {
  RBC_REQUIRE_GPU();
  const Grid g{9, 5, 7};
  const std::size_t N = g.nodes(), pad = 1024;
  const double guard = -777.0;
  const std::vector<Vec3> X = {{1e6, -3.0 * g.ny, -1e6}, {-2.5, 4.0 * g.ny, 3.3}, {4.4, -1.7, 2.2}, {3, 2.5, 3}};
  const auto F = random_vectors(X.size(), 1.0, 3);
  gpu::GpuImmersedBoundary ib(g);
  gpu::DeviceBuffer<double> field;
  gpu::DeviceBuffer<Vec3> u, dX, dF, dv(X.size());
  field.upload(std::vector<double>(3 * N + 2 * pad, guard));
  u.upload(ibm::packed_velocity(random_field(g, 0.1, 4)));  // packed, as DeviceFluid::device_velocity
  dX.upload(X);
  dF.upload(F);
  ib.spread(dX.data(), dF.data(), static_cast<int>(X.size()), field.data() + pad);
  ib.spread_atomic(dX.data(), dF.data(), static_cast<int>(X.size()), field.data() + pad);
  ib.spread(dX.data(), dF.data(), static_cast<int>(X.size()), field.data() + pad);
  ib.interpolate(u.data(), kWalls, dX.data(), static_cast<int>(X.size()), dv.data());
  ib.advance(u.data(), kWalls, NodeIntegrator::rk4, 1.0, dX.data(), static_cast<int>(X.size()));
  ASSERT_EQ(cudaDeviceSynchronize(), cudaSuccess);
  std::vector<double> all;
  field.download(all);
  for (std::size_t i = 0; i < pad; ++i) {
    ASSERT_EQ(all[i], guard);
    ASSERT_EQ(all[pad + 3 * N + i], guard);
  }
  std::vector<Vec3> v;
  dv.download(v);
  for (const Vec3& p : v) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}
