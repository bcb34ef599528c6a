// IBM spreading f(x_n) = sum_m F_m D(x_n - X_m) as a fixed-order gather: total force,
// torque (bulk and near walls), support, bounds, clearing, and thread independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <vector>

#include "core/ibm/delta_cosine4.hpp"
#include "core/ibm/fixed_point_force.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/ibm/wall_force.hpp"
#include "reference/ibm_interpolation.hpp"
#include "reference/ibm_node_update.hpp"
#include "reference/ibm_spreading.hpp"
#include "verification/ibm/ibm_test_util.hpp"

using namespace rbc;
using test::kEps;

namespace {

struct Sums {
  long double f[3] = {0, 0, 0};
  long double t[3] = {0, 0, 0};  // torque about `centre`, node positions as stored
};

// Total force and torque of the field (long double accumulation: the test adds no round-off
// of its own at the double level). Node positions are taken in the periodic image nearest to
// `centre` in x and z.
Sums field_sums(const Grid& g, const std::vector<double>& f, Vec3 centre) {
  Sums s;
  const std::size_t N = g.nodes();
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t n = g.index(x, y, z);
        const long double F[3] = {f[n], f[N + n], f[2 * N + n]};
        double px = x + 0.5 - centre.x, pz = z + 0.5 - centre.z;
        px -= g.nx * std::round(px / g.nx);
        pz -= g.nz * std::round(pz / g.nz);
        const long double r[3] = {px, y + 0.5 - centre.y, pz};
        for (int a = 0; a < 3; ++a) s.f[a] += F[a];
        s.t[0] += r[1] * F[2] - r[2] * F[1];
        s.t[1] += r[2] * F[0] - r[0] * F[2];
        s.t[2] += r[0] * F[1] - r[1] * F[0];
      }
  return s;
}

}  // namespace

// Sum of the field plus the walls' direct share (adjoint rule, core/ibm/wall_force.hpp; zero
// away from the walls) = sum of F_m. Per marker the weights sum to 1 within 4 eps
// (test_delta_cosine4), the 3-factor products add <= 16 eps per weight relative, and each node
// sum adds at most 2^-(e+1) per contribution (fixed point, core/ibm/fixed_point_force.hpp) and
// eps of its value on the way back: bound 64 eps sum|F_m| + 64 M 2^-(e+1) (measured far below).
TEST(IbmSpreading, TotalForceConserved) {
  const Grid g{13, 10, 11};
  struct Case { const char* name; Vec3 lo, hi; };
  const Case cases[] = {{"bulk", {2, 2, 2}, {11, 8, 9}},
                        {"near walls", {2, -1, 2}, {11, 2.5, 9}},
                        {"near top wall", {2, 7.5, 2}, {11, 11, 9}},
                        {"across seams", {-30, 2, -30}, {40, 8, 40}}};
  for (const Case& c : cases) {
    const auto X = test::random_markers(500, c.lo, c.hi, 21);
    const auto F = test::random_markers(500, {-1, -1, -1}, {1, 1, 1}, 22);
    reference::ForceSpreader sp(g);
    std::vector<double> f(3 * g.nodes());
    sp.spread(X, F, f);
    const double fixed = 64.0 * X.size() * std::ldexp(0.5, -sp.last_scale().e);
    long double tot[3] = {0, 0, 0}, absF = 0;
    for (const Vec3& p : F) {
      tot[0] += p.x; tot[1] += p.y; tot[2] += p.z;
      absF += std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z);
    }
    const Sums s = field_sums(g, f, {6.5, 5, 5.5});
    const WallExchange W = ibm::direct_wall_force(X, F, g.ny, sp.wall_rule());
    const long double w[3] = {W.top.x + W.bottom.x, W.top.y + W.bottom.y, W.top.z + W.bottom.z};
    double err = 0;
    for (int a = 0; a < 3; ++a) err = std::fmax(err, static_cast<double>(std::fabs(s.f[a] + w[a] - tot[a])));
    std::printf("[ibm] total force, %-13s: |sum f + walls - sum F| = %.2e (sum|F| = %.0f, tol %.1e)\n", c.name, err,
                static_cast<double>(absF), 64 * kEps * static_cast<double>(absF) + fixed);
    EXPECT_LE(err, 64 * kEps * static_cast<double>(absF) + fixed) << c.name;
  }
}

// Torque of one spread marker about the marker: T = sum_n (x_n - X) x f_n = M1 x F with M1 the
// first moments (m(s_x), m(s_y), m(s_z)) of the cosine kernel: zero only at on-node or mid-node
// positions. In the bulk we check T = M1 x F to round-off (r <= 2, so 2 x the force bound).
// Near a wall the mirror rule (the older one, cells.wall_spreading = "mirror") moves a ghost row's
// force from Y_g < 0 to -Y_g: the torque gains (sum_ghost 2|Y_g| w) e_y x F. Measured, not
// asserted beyond being that expression. The adjoint rule's torque: test_ibm_wall_adjoint.cpp.
TEST(IbmSpreading, TorqueBulkAndNearWalls) {
  const Grid g{12, 12, 12};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  double bulk_err = 0, bulk_max = 0, sym_max = 0, wall_max = 0, wall_Y = 0;
  for (int i = 0; i < 400; ++i) {
    const bool sym = i < 50;
    const Vec3 X = sym ? Vec3{4 + 0.5 * (i % 5), 4 + 0.5 * (i % 7), 4 + 0.5 * (i % 3)}
                       : Vec3{4 + 4 * U(rng), 4 + 4 * U(rng), 4 + 4 * U(rng)};
    const Vec3 F{2 * U(rng) - 1, 2 * U(rng) - 1, 2 * U(rng) - 1};
    std::vector<double> f;
    reference::spread_forces(g, {X}, {F}, f);
    const Sums s = field_sums(g, f, X);
    const ibm::MarkerStencil st = ibm::marker_stencil(X);
    const Vec3 M1{ibm::first_moment_cosine4(st.x.s), ibm::first_moment_cosine4(st.y.s),
                  ibm::first_moment_cosine4(st.z.s)};
    const Vec3 T = cross(M1, F);
    const double Tn = std::sqrt(static_cast<double>(s.t[0] * s.t[0] + s.t[1] * s.t[1] + s.t[2] * s.t[2]));
    bulk_err = std::fmax(bulk_err, std::fabs(static_cast<double>(s.t[0]) - T.x));
    bulk_err = std::fmax(bulk_err, std::fabs(static_cast<double>(s.t[1]) - T.y));
    bulk_err = std::fmax(bulk_err, std::fabs(static_cast<double>(s.t[2]) - T.z));
    if (sym) sym_max = std::fmax(sym_max, Tn / norm(F));
    else bulk_max = std::fmax(bulk_max, Tn / norm(F));
  }
  for (int i = 0; i <= 40; ++i) {  // Y from the wall plane to two spacings inside
    const Vec3 X{6.25, 0.05 * i, 6.0}, F{0.0, 0.0, 1.0};
    std::vector<double> f;
    reference::spread_forces(g, {X}, {F}, f, ibm::WallSpreading::mirror);
    const Sums s = field_sums(g, f, X);
    const ibm::MarkerStencil st = ibm::marker_stencil(X);
    const Vec3 M1{ibm::first_moment_cosine4(st.x.s), ibm::first_moment_cosine4(st.y.s),
                  ibm::first_moment_cosine4(st.z.s)};
    const double extra = static_cast<double>(s.t[0]) - cross(M1, F).x;  // T_x = r_y F_z
    double predicted = 0;
    for (int k = 0; k < 4; ++k) {
      const double Yg = st.y.first + k + 0.5;
      if (Yg < 0) predicted += 2 * std::fabs(Yg) * st.y.w[k];
    }
    EXPECT_NEAR(extra, predicted, 128 * kEps) << "Y " << X.y;  // round-off as in the bulk
    if (std::fabs(extra) > wall_max) { wall_max = std::fabs(extra); wall_Y = X.y; }
  }
  std::printf("[ibm] torque, bulk: |T - M1 x F| max %.2e; |T|/|F| max %.4f (generic X), %.1e (half-integer X)\n",
              bulk_err, bulk_max, sym_max);
  std::printf("[ibm] torque near wall from the mirror rule: max %.4f |F| lattice units, at Y = %.2f; "
              "zero for Y >= 1.5\n", wall_max, wall_Y);
  EXPECT_LE(bulk_err, 128 * kEps);
  EXPECT_LE(sym_max, 128 * kEps);
}

// Support: the field is zero at every node farther than 2 from every marker (in the periodic
// and mirror images), and the touched nodes are exactly the stencil nodes, all inside [0, N).
// The pointer API writes nothing outside the field (guard values intact).
TEST(IbmSpreading, ZeroBeyondStencilsAndWithinArrays) {
  const Grid g{14, 9, 15};
  const std::size_t N = g.nodes(), pad = 1024;
  const std::vector<Vec3> X = {{0.1, -0.9, 0.2}, {13.9, 9.8, 14.9}, {7.3, 4.4, -22.6}, {-3.2, 1.0, 40.4}};
  const std::vector<Vec3> F = {{1, 2, 3}, {-1, 0.5, 2}, {0.3, 0.3, -0.7}, {2, -1, 1}};
  std::vector<double> buf(3 * N + 2 * pad, 12345.0);
  reference::ForceSpreader sp(g);
  sp.spread(X, F, buf.data() + pad);
  for (std::size_t i = 0; i < pad; ++i) {
    ASSERT_EQ(buf[i], 12345.0);
    ASSERT_EQ(buf[pad + 3 * N + i], 12345.0);
  }
  std::set<std::size_t> expected;
  for (const Vec3& p : X) {
    const ibm::MarkerStencil st = ibm::marker_stencil(p);
    for (int k = 0; k < ibm::kStencilNodes; ++k) expected.insert(ibm::stencil_node(st, g, k).node);
  }
  const auto& t = sp.touched_nodes();
  EXPECT_EQ(std::set<std::size_t>(t.begin(), t.end()), expected);
  for (std::size_t j = 1; j < t.size(); ++j) EXPECT_LT(t[j - 1], t[j]);
  // Independent support check: node (x, y, z) is in reach of a marker if some periodic image in
  // x, z and the direct or mirrored row (y or its ghost image) is within 2 on every axis.
  auto near = [&](int x, int y, int z, const Vec3& p) {
    auto per = [](double d, int n) { d = std::fmod(d, n); if (d < 0) d += n; return std::fmin(d, n - d); };
    const double dx = per(x + 0.5 - p.x, g.nx), dz = per(z + 0.5 - p.z, g.nz);
    const double ys[3] = {y + 0.5, -(y + 0.5), 2.0 * g.ny - (y + 0.5)};
    bool ok = false;
    for (double Y : ys) ok = ok || std::fabs(Y - p.y) < 2;
    return dx < 2 && dz < 2 && ok;
  };
  const double* f = buf.data() + pad;
  int nonzero = 0;
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t n = g.index(x, y, z);
        bool reach = false;
        for (const Vec3& p : X) reach = reach || near(x, y, z, p);
        const bool nz = f[n] != 0 || f[N + n] != 0 || f[2 * N + n] != 0;
        nonzero += nz;
        if (!reach) EXPECT_FALSE(nz) << x << " " << y << " " << z;
        if (!expected.count(n)) EXPECT_FALSE(nz);
      }
  EXPECT_GT(nonzero, 100);
}

// Clear::touched (zero only what the previous call wrote) gives the same field as a full clear.
TEST(IbmSpreading, ClearTouchedEqualsClearAll) {
  const Grid g{10, 8, 12};
  reference::ForceSpreader sp(g);
  std::vector<double> f(3 * g.nodes(), 0.0);
  for (unsigned step = 0; step < 4; ++step) {
    const auto X = test::random_markers(50, {-5, -1, -5}, {15, 9, 17}, 100 + step);
    const auto F = test::random_markers(50, {-1, -1, -1}, {1, 1, 1}, 200 + step);
    sp.spread(X, F, f, reference::ForceSpreader::Clear::touched);
    std::vector<double> fresh;
    reference::spread_forces(g, X, F, fresh);
    ASSERT_EQ(f, fresh) << "step " << step;
  }
}

// Fixed point makes the order irrelevant: a plain serial scatter over the markers in DESCENDING
// m, adding each entry's quantized contribution to its node as it goes (the opposite of the
// gather's ascending slots), gives the gather's field bit for bit, including nodes hit twice
// through the wall mirror. With double sums the two orders would differ in the last bits.
TEST(IbmSpreading, GatherEqualsReverseSerialScatterBitForBit) {
  const Grid g{12, 9, 10};
  const auto X = test::random_markers(400, {-6, -1, -6}, {18, 10, 16}, 91);
  const auto F = test::random_markers(400, {-1, -1, -1}, {1, 1, 1}, 92);
  const std::size_t N = g.nodes();
  reference::ForceSpreader sp(g);
  std::vector<double> gathered(3 * N);
  sp.spread(X, F, gathered);
  const ibm::FixedScale sc = sp.last_scale();
  std::vector<ibm::FixedForce> acc(N);
  for (std::size_t m = X.size(); m-- > 0;) {
    const ibm::MarkerStencil st = ibm::spreading_stencil(X[m], g.ny, sp.wall_rule());
    for (int k = ibm::kStencilNodes - 1; k >= 0; --k) {
      const ibm::StencilNode e = ibm::stencil_node(st, g, k);
      ibm::add_fixed(acc[e.node], ibm::quantized_contribution(e.D, F[m], sc));
    }
  }
  std::vector<double> serial(3 * N, 0.0);
  for (std::size_t n : sp.touched_nodes()) {
    const Vec3 f = ibm::dequantize(acc[n], sc);
    serial[n] = f.x, serial[N + n] = f.y, serial[2 * N + n] = f.z;
  }
  for (std::size_t i = 0; i < serial.size(); ++i) ASSERT_EQ(gathered[i], serial[i]) << "entry " << i;
}

// Bitwise independence of the thread count: 1000 random markers (bulk, walls, seams),
// interpolation, spreading and the RK4 update on 1 and 2 OpenMP threads.
TEST(IbmThreads, BitwiseOneVsTwoThreads) {
  const Grid g{17, 11, 13};
  const auto X = test::random_markers(1000, {-10, -1, -10}, {30, 12, 30}, 77);
  const auto F = test::random_markers(1000, {-1, -1, -1}, {1, 1, 1}, 78);
  const auto uv = test::random_markers(g.nodes(), {-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}, 79);
  std::vector<double> u(3 * g.nodes());
  for (std::size_t n = 0; n < g.nodes(); ++n) {
    u[n] = uv[n].x;
    u[g.nodes() + n] = uv[n].y;
    u[2 * g.nodes() + n] = uv[n].z;
  }
  const WallSpeeds w{0.02, -0.01};
  std::vector<Vec3> v[2], Xn[2];
  std::vector<double> f[2];
  const int saved = omp_get_max_threads();
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    reference::interpolate_velocities(u, g, w, X, v[t]);
    reference::spread_forces(g, X, F, f[t]);
    Xn[t] = X;
    reference::advance_markers(u, g, w, reference::NodeIntegrator::rk4, 1.0, Xn[t]);
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(f[0], f[1]);
  for (std::size_t m = 0; m < X.size(); ++m) {
    ASSERT_EQ(v[0][m].x, v[1][m].x);
    ASSERT_EQ(v[0][m].y, v[1][m].y);
    ASSERT_EQ(v[0][m].z, v[1][m].z);
    ASSERT_EQ(Xn[0][m].x, Xn[1][m].x);
    ASSERT_EQ(Xn[0][m].y, Xn[1][m].y);
    ASSERT_EQ(Xn[0][m].z, Xn[1][m].z);
  }
}

// ibm::stencil_rows (the rows of each axis once, used by interpolation and the reference
// spreading loops) gives every entry's node, weight and ghost side exactly as stencil_node,
// including rows beyond both walls and markers several periods across the seams.
TEST(IbmSpreading, StencilRowsEqualStencilNodeEntryByEntry) {
  const Grid g{9, 7, 6};
  int checked = 0;
  for (double X : {-20.3, 0.2, 4.71, 8.99})
    for (double Y : {-0.9, 0.0, 0.45, 3.3, 6.5, 7.0, 7.8})
      for (double Z : {-13.1, 0.5, 5.97, 17.2}) {
        const ibm::MarkerStencil st = ibm::marker_stencil(Vec3{X, Y, Z});
        const ibm::StencilRows r = ibm::stencil_rows(st, g);
        for (int k = 0; k < ibm::kStencilNodes; ++k) {
          const int kx = k & 3, ky = (k >> 2) & 3, kz = k >> 4;
          const ibm::StencilNode e = ibm::stencil_node(st, g, k);
          ASSERT_EQ(g.index(r.x[kx], r.y[ky], r.z[kz]), e.node) << X << " " << Y << " " << Z << " k " << k;
          ASSERT_EQ((st.x.w[kx] * st.y.w[ky]) * st.z.w[kz], e.D);
          ASSERT_EQ(r.side[ky], e.side);
          ++checked;
        }
      }
  EXPECT_EQ(checked, 112 * 64);
}

