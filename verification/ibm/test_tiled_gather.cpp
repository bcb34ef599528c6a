// The logic of the tiled spreading gather (core/ibm/tiled_gather.hpp, used by
// gpu/gpu_tiled_spreading.cu) run on the host: markers binned by home tile in ascending index,
// every node of every tile walking the candidates of candidate_homes in ascending marker index.
// It must give reference::spread_forces bit for bit (same arithmetic on the same compiler), and
// candidate_homes must be exactly the inverse of reachable_tiles. Grids with partial tiles of
// width 1, 2 and 3, boxes of one tile along an axis, markers at and beyond both walls and far
// across the periodic seams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <vector>

#include "core/ibm/tiled_gather.hpp"
#include "reference/ibm_spreading.hpp"

using namespace rbc;
using namespace rbc::ibm;

namespace {

std::vector<Vec3> markers(const Grid& g, int M, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  const double nx = g.nx, ny = g.ny, nz = g.nz;
  std::vector<Vec3> X;
  for (int m = 0; m < M; ++m) {
    const double a = U(rng), b = U(rng), c = U(rng);
    switch (m % 4) {
      case 0: X.push_back({nx * a, 2 + (ny - 4) * b, nz * c}); break;             // bulk
      case 1: X.push_back({nx * a, -1 + 2.5 * b, nz * c}); break;                 // Y in [-1, 1.5)
      case 2: X.push_back({nx * a, ny + 1 - 2.5 * b, nz * c}); break;             // Y in (ny-1.5, ny+1]
      default: X.push_back({(7 * a - 3) * nx, ny * b, (7 * c - 3) * nz}); break;  // far across the seams
    }
  }
  return X;
}

std::vector<double> tiled_spread(const Grid& g, const std::vector<Vec3>& X, const std::vector<Vec3>& F) {
  const TileGrid t = tile_grid(g);
  std::vector<TileStencil> st(X.size());
  std::vector<std::vector<int>> bin(t.count());
  for (std::size_t m = 0; m < X.size(); ++m) {
    st[m] = tile_stencil(marker_stencil(X[m]), g);
    bin[home_tile(st[m], g, t)].push_back(static_cast<int>(m));  // ascending m within a bin
  }
  const std::size_t N = g.nodes();
  std::vector<double> field(3 * N, 0.0);
  for (int tz = 0; tz < t.ntz; ++tz)
    for (int ty = 0; ty < t.nty; ++ty)
      for (int tx = 0; tx < t.ntx; ++tx) {
        int homes[kMaxHomeTiles];
        const int nh = candidate_homes(t, tx, ty, tz, homes);
        std::vector<int> cand;
        for (int h = 0; h < nh; ++h) cand.insert(cand.end(), bin[homes[h]].begin(), bin[homes[h]].end());
        std::sort(cand.begin(), cand.end());
        std::vector<TileRowMasks> rows;
        for (int m : cand) rows.push_back(tile_row_masks(st[m], g, tx * kTileEdge, ty * kTileEdge, tz * kTileEdge));
        for (int lz = 0; lz < kTileEdge; ++lz)
          for (int ly = 0; ly < kTileEdge; ++ly)
            for (int lx = 0; lx < kTileEdge; ++lx) {
              const int x = tx * kTileEdge + lx, y = ty * kTileEdge + ly, z = tz * kTileEdge + lz;
              if (x >= g.nx || y >= g.ny || z >= g.nz) continue;
              double fx = 0, fy = 0, fz = 0;
              for (std::size_t j = 0; j < cand.size(); ++j)
                add_marker_at_local_node(st[cand[j]], rows[j], F[cand[j]], lx, ly, lz, fx, fy, fz);
              const std::size_t n = g.index(x, y, z);
              field[n] = fx, field[N + n] = fy, field[2 * N + n] = fz;
            }
      }
  return field;
}

const Grid kGrids[] = {{17, 11, 13}, {5, 7, 3}, {33, 9, 6}, {4, 4, 4}, {10, 10, 10}, {9, 6, 7}, {2, 5, 1}};

}  // namespace

TEST(TiledGather, HostLogicEqualsReferenceSpreadingBitForBit) {
  for (const Grid& g : kGrids)
    for (int M : {1, 7, 301}) {
      const std::vector<Vec3> X = markers(g, M, 3u + M);
      std::vector<Vec3> F(X.size());
      std::mt19937_64 rng(9u + M);
      std::uniform_real_distribution<double> U(-1, 1);
      for (Vec3& f : F) f = {U(rng), U(rng), U(rng)};
      std::vector<double> ref;
      reference::spread_forces(g, X, F, ref);
      const std::vector<double> tiled = tiled_spread(g, X, F);
      ASSERT_EQ(tiled.size(), ref.size());
      EXPECT_EQ(0, std::memcmp(tiled.data(), ref.data(), ref.size() * sizeof(double)))
          << g.nx << "x" << g.ny << "x" << g.nz << ", M = " << M;
      double s = 0;
      for (double v : ref) s += std::fabs(v);
      EXPECT_GT(s, 0.0);  // the comparison is not between two zero fields
    }
}

TEST(TiledGather, CandidateHomesAreTheInverseOfReachableTiles) {
  for (const Grid& g : kGrids) {
    const TileGrid t = tile_grid(g);
    for (int home = 0; home < t.count(); ++home) {
      std::set<int> reach;
      reachable_tiles(t, home, [&reach](int tile) { reach.insert(tile); });
      for (int tile = 0; tile < t.count(); ++tile) {
        int homes[kMaxHomeTiles];
        const int nh = candidate_homes(t, tile % t.ntx, (tile / t.ntx) % t.nty, tile / (t.ntx * t.nty), homes);
        const bool listed = std::find(homes, homes + nh, home) != homes + nh;
        EXPECT_EQ(listed, reach.count(tile) == 1) << "grid " << g.nx << "x" << g.ny << "x" << g.nz << ", home "
                                                  << home << ", tile " << tile;
        EXPECT_EQ(std::set<int>(homes, homes + nh).size(), static_cast<std::size_t>(nh)) << "duplicate home";
      }
    }
  }
}
