// The fast CPU backend's row loop collides 4 nodes at once through a SIMD pack (cpu/simd_pack.hpp).
// The core function is the same and the arithmetic is element-wise IEEE double, so each lane
// must equal the scalar call bit for bit: the fast CPU backend, the reference and the GPU then agree.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/lbm/collision.hpp"
#include "cpu/row_collision.hpp"
#include "cpu/simd_pack.hpp"

#include <vector>

using namespace rbc;
using rbc::cpu::Pack4;

TEST(LbmSimdPack, PackedCollisionEqualsScalarBitForBit) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> U(0.0, 0.1), T(0.51, 3.0), G(-1e-3, 1e-3);
  for (int trial = 0; trial < 100; ++trial) {
    double f[4][d3q19::Q], tau[4], F[3][4];
    for (int l = 0; l < 4; ++l) {
      for (double& v : f[l]) v = U(rng);
      tau[l] = T(rng);
      for (int a = 0; a < 3; ++a) F[a][l] = G(rng);
    }
    Pack4 fp[d3q19::Q], taup, Fp[3];
    for (int i = 0; i < d3q19::Q; ++i)
      for (int l = 0; l < 4; ++l) fp[i][l] = f[l][i];
    for (int l = 0; l < 4; ++l) {
      taup[l] = tau[l];
      for (int a = 0; a < 3; ++a) Fp[a][l] = F[a][l];
    }
    const bool trt = trial % 2 == 1;  // odd trials: TRT at Lambda = 3/16
    const double Lambda = 3.0 / 16.0;
    if (trt)
      lbm::collide<true, true>(fp, taup, Lambda, Fp[0], Fp[1], Fp[2]);
    else
      lbm::collide<true, false>(fp, taup, Lambda, Fp[0], Fp[1], Fp[2]);
    for (int l = 0; l < 4; ++l) {
      if (trt)
        lbm::collide<true, true, double>(f[l], tau[l], Lambda, F[0][l], F[1][l], F[2][l]);
      else
        lbm::collide<true, false, double>(f[l], tau[l], Lambda, F[0][l], F[1][l], F[2][l]);
      for (int i = 0; i < d3q19::Q; ++i) {
        const double a = fp[i][l], b = f[l][i];
        EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "lane " << l << " i " << i;
      }
    }
  }
}

// The row collision as the solver calls it (both target clones, packs and scalar tail, BGK and
// TRT, with and without force and fused moments) equals the scalar core calls node by node, bit for bit.
// This is the test that catches a pack crossing a call between code built for different
// targets (core/platform.hpp, RBC_FORCE_INLINE_CORE): that gives garbage, not a rounding change.
TEST(LbmSimdPack, RowCollisionEqualsScalarCoreBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0.0, 0.1), T(0.51, 3.0), G(-1e-3, 1e-3);
  const int nx = 11;  // two packs and a tail of 3
  const std::size_t N = 2 * nx;
  for (int trt = 0; trt < 2; ++trt)
  for (int force = 0; force < 2; ++force)
    for (int moments = 0; moments < 2; ++moments) {
      std::vector<double> fin(d3q19::Q * nx), tau(nx), F(3 * nx), fout(d3q19::Q * nx), out(d3q19::Q * N, -1.0);
      std::vector<double> m(4 * nx, -1.0);
      for (double& v : fin) v = U(rng);
      for (double& v : tau) v = T(rng);
      for (double& v : F) v = force ? G(rng) : 0.0;
      cpu::RowCollision r{};
      for (int i = 0; i < d3q19::Q; ++i) r.fin[i] = fin.data() + i * nx;
      r.fout = fout.data();
      r.nx = nx;
      r.tau = tau.data();
      r.Fx = F.data();
      r.Fy = F.data() + nx;
      r.Fz = F.data() + 2 * nx;
      r.out = out.data() + 3;  // unaligned start: exercises the scalar store path as well
      r.N = N;
      r.trt = trt == 1;
      r.Lambda = 0.1;  // TRT: tau- = 1/2 + 0.1/(tau - 1/2), away from BGK's tau- = tau
      if (moments) {
        r.rho = m.data();
        r.ux = m.data() + nx;
        r.uy = m.data() + 2 * nx;
        r.uz = m.data() + 3 * nx;
      }
      cpu::collide_row(r, force == 1);
      for (int x = 0; x < nx; ++x) {
        double f[d3q19::Q];
        for (int i = 0; i < d3q19::Q; ++i) f[i] = fin[i * nx + x];
        const double Fx = F[x], Fy = F[nx + x], Fz = F[2 * nx + x];
        if (trt && force)
          lbm::collide<true, true, double>(f, tau[x], r.Lambda, Fx, Fy, Fz);
        else if (trt)
          lbm::collide<false, true, double>(f, tau[x], r.Lambda, 0.0, 0.0, 0.0);
        else if (force)
          lbm::collide_bgk<true, double>(f, tau[x], Fx, Fy, Fz);
        else
          lbm::collide_bgk<false, double>(f, tau[x], 0.0, 0.0, 0.0);
        for (int i = 0; i < d3q19::Q; ++i)
          ASSERT_EQ(out[3 + i * N + x], f[i]) << "trt " << trt << " force " << force << " x " << x << " i " << i;
        if (moments) {
          const auto mm = lbm::moments_post_collision<double>(f, Fx, Fy, Fz);
          ASSERT_EQ(m[x], mm.rho) << "x " << x;
          ASSERT_EQ(m[nx + x], mm.ux) << "x " << x;
          ASSERT_EQ(m[2 * nx + x], mm.uy) << "x " << x;
          ASSERT_EQ(m[3 * nx + x], mm.uz) << "x " << x;
        }
      }
    }
}
