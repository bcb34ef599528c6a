// The logic of the tiled spreading (core/ibm/tiled_scatter.hpp, used by
// gpu/gpu_tiled_spreading.cu) run on the host: markers binned by their stencil's first node,
// every active tile adding its candidates' entries into a fixed-point accumulator of its own.
// It must give reference::spread_forces bit for bit (integer sums: exact, any order), and the
// candidate runs must visit every marker reaching a tile exactly once. Grids with partial tiles,
// x and z shorter than a tile's reach (1 .. 11 nodes: one run covering the axis) and longer
// (two runs across the seam), markers at and beyond both walls and far across the seams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/ibm/fixed_point_force.hpp"
#include "core/ibm/tiled_scatter.hpp"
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

// Markers in bin order, as the device's count, scan and placement give them; within a bin in
// DESCENDING m (the device's order within a bin is the atomics' arrival order: any order must do).
struct Bins {
  std::vector<TileStencil> st;
  std::vector<int> sorted, start;  // start: nbins + 1 (exclusive prefix of the bin counts)
};

Bins make_bins(const Grid& g, const std::vector<Vec3>& X) {
  Bins b;
  std::vector<std::size_t> key(X.size());
  b.start.assign(bin_count(g) + 1, 0);
  for (std::size_t m = 0; m < X.size(); ++m) {
    const MarkerStencil ms = spreading_stencil(X[m], g.ny, WallSpreading::adjoint);  // as the spreader
    b.st.push_back(tile_stencil(ms, g));
    key[m] = stencil_bin(ms, g);
    b.start[key[m] + 1] += 1;
    b.sorted.push_back(static_cast<int>(m));
  }
  for (std::size_t i = 1; i < b.start.size(); ++i) b.start[i] += b.start[i - 1];
  std::sort(b.sorted.begin(), b.sorted.end(), [&key](int a, int c) { return key[a] != key[c] ? key[a] < key[c] : a > c; });
  return b;
}

// visit(m) for each candidate of the tile, through its segments.
template <int E = kTileEdge, class Visit>
void for_each_candidate(const Grid& g, const Bins& b, const TileBox& box, Visit visit) {
  const TileCandidates c = tile_candidates(box, g);
  ASSERT_LE(c.segments(), max_segments<E>);
  for (int s = 0; s < c.segments(); ++s) {
    std::size_t fb, lb;
    candidate_segment(c, g, s, fb, lb);
    ASSERT_LE(fb, lb);
    for (int i = b.start[fb]; i < b.start[lb + 1]; ++i) visit(b.sorted[i]);
  }
}

// The device's tile_scatter, tile by tile, with the reference's fixed-point scale.
// Entries: each candidate's rows (for_each_entry_in_tile, the per-candidate scatter) or its
// packed dense range (packed_entry, the per-entry scatter).
enum class Entries { rows, packed };

template <int E, class Add>
void for_each_entry(Entries how, const TileStencil& s, const TileRowMasks& r, Add add) {
  if (how == Entries::rows) return for_each_entry_in_tile<E>(s, r, add);
  PackedEntries p;
  pack_entries<E>(s, r, p);
  for (int i = 0; i < p.count(); ++i) {
    int l;
    double D;
    packed_entry(p, i, l, D);
    add(l, D);
  }
}

// E: the tile edge (8, the default, or 16).
template <int E = kTileEdge>
std::vector<double> tiled_spread(const Grid& g, const std::vector<Vec3>& X, const std::vector<Vec3>& F,
                                 const FixedScale& sc, Entries how = Entries::rows) {
  const Bins b = make_bins(g, X);
  const TileGrid t = tile_grid<E>(g);
  std::vector<char> active(t.count(), 0);
  for (const TileStencil& s : b.st) for_each_touched_tile<E>(s, g, t, [&active](int tile) { active[tile] = 1; });
  const std::size_t N = g.nodes();
  std::vector<double> field(3 * N, 0.0);
  for (int tile = 0; tile < t.count(); ++tile) {
    if (!active[tile]) continue;
    const TileBox box = tile_box<E>(t, g, tile);
    std::vector<FixedForce> acc(tile_nodes<E>);
    for_each_candidate<E>(g, b, box, [&](int m) {
      const TileRowMasks r = tile_row_masks(b.st[m], g, box);
      if (!sc.finite) {  // the count of entries (tile_node_force)
        for_each_entry<E>(how, b.st[m], r, [&](int l, double) { acc[l].x += 1, acc[l].y += 1, acc[l].z += 1; });
        return;
      }
      for_each_entry<E>(how, b.st[m], r, [&](int l, double D) { add_fixed(acc[l], quantized_contribution(D, F[m], sc)); });
    });
    for (int l = 0; l < tile_nodes<E>; ++l) {
      int x, y, z;
      if (!tile_node<E>(box, l, x, y, z)) continue;
      const std::size_t n = g.index(x, y, z);
      field[n] = tile_node_force(acc[l].x, sc);
      field[N + n] = tile_node_force(acc[l].y, sc);
      field[2 * N + n] = tile_node_force(acc[l].z, sc);
    }
  }
  return field;
}

const Grid kGrids[] = {{17, 11, 13}, {5, 7, 3}, {33, 9, 6}, {4, 4, 4}, {10, 10, 10}, {20, 19, 23},
                       {9, 6, 7},    {2, 5, 1}, {3, 4, 5},  {1, 6, 2}, {12, 17, 12}};

}  // namespace

TEST(TiledScatter, HostLogicEqualsReferenceSpreadingBitForBit) {
  for (const Grid& g : kGrids)
    for (int M : {1, 7, 301}) {
      const std::vector<Vec3> X = markers(g, M, 3u + M);
      std::vector<Vec3> F(X.size());
      std::mt19937_64 rng(9u + M);
      std::uniform_real_distribution<double> U(-1, 1);
      for (Vec3& f : F) f = {U(rng), U(rng), U(rng)};
      reference::ForceSpreader sp(g);
      std::vector<double> ref(3 * g.nodes());
      sp.spread(X, F, ref);
      for (const Entries how : {Entries::rows, Entries::packed})
        for (const int E : {8, 16}) {
          const std::vector<double> tiled = E == 8 ? tiled_spread<8>(g, X, F, sp.last_scale(), how)
                                                   : tiled_spread<16>(g, X, F, sp.last_scale(), how);
          ASSERT_EQ(tiled.size(), ref.size());
          EXPECT_EQ(0, std::memcmp(tiled.data(), ref.data(), ref.size() * sizeof(double)))
              << g.nx << "x" << g.ny << "x" << g.nz << ", M = " << M << (how == Entries::packed ? ", packed" : "")
              << ", tiles of " << E << "^3";
        }
      double s = 0;
      for (double v : ref) s += std::fabs(v);
      EXPECT_GT(s, 0.0);  // the comparison is not between two zero fields
    }
}

// Every marker with an entry in a tile is visited exactly once by the tile's candidate runs
// (twice would add its entries twice); no marker is visited twice; every tile a stencil reaches
// is marked. Returns the (marker, tile) pairs with an entry.
template <int E>
int check_candidates() {
  int reached = 0;
  for (const Grid& g : kGrids) {
    const std::vector<Vec3> X = markers(g, 301, 5u);
    const Bins b = make_bins(g, X);
    const TileGrid t = tile_grid<E>(g);
    std::vector<std::vector<char>> marked(X.size(), std::vector<char>(t.count(), 0));
    for (std::size_t m = 0; m < X.size(); ++m)
      for_each_touched_tile<E>(b.st[m], g, t, [&](int tile) { marked[m][tile] = 1; });
    for (int tile = 0; tile < t.count(); ++tile) {
      const TileBox box = tile_box<E>(t, g, tile);
      std::vector<int> seen(X.size(), 0);
      for_each_candidate<E>(g, b, box, [&seen](int m) { seen[m] += 1; });
      for (std::size_t m = 0; m < X.size(); ++m) {
        const MarkerStencil st = marker_stencil(X[m]);
        bool in = false;
        for (int k = 0; k < kStencilNodes; ++k) {
          const std::size_t n = stencil_node(st, g, k).node;
          const int x = static_cast<int>(n % g.nx), y = static_cast<int>(n / g.nx % g.ny),
                    z = static_cast<int>(n / (static_cast<std::size_t>(g.nx) * g.ny));
          in = in || (x >= box.x0 && x < box.x1 && y >= box.y0 && y < box.y1 && z >= box.z0 && z < box.z1);
        }
        reached += in;
        const auto at = [&] {
          return std::to_string(E) + "^3 tiles, grid " + std::to_string(g.nx) + "x" + std::to_string(g.ny) + "x" +
                 std::to_string(g.nz) + ", tile " + std::to_string(tile) + ", marker " + std::to_string(m);
        };
        EXPECT_LE(seen[m], 1) << at();
        if (in) {
          EXPECT_EQ(seen[m], 1) << at();
          EXPECT_TRUE(marked[m][tile]) << "tile not marked";
        }
      }
    }
  }
  return reached;
}

TEST(TiledScatter, CandidatesAreEachMarkerReachingTheTileOnce) {
  // Every marker reaches at least one tile: at least 301 pairs per grid.
  const int at_least = 301 * static_cast<int>(std::size(kGrids));
  EXPECT_GE(check_candidates<8>(), at_least);
  EXPECT_GE(check_candidates<16>(), at_least);
}

TEST(TiledScatter, ManyMarkersAtOneNodeStayExact) {
  // 1001 markers on a 4 x 4 x 4 box: every marker reaches every node, several times across the
  // seams, and the per-bin count (so the scale's contributor bound) is large.
  const Grid g{4, 4, 4};
  const std::vector<Vec3> X = markers(g, 1001, 17u);
  std::vector<Vec3> F(X.size());
  for (std::size_t m = 0; m < F.size(); ++m) F[m] = {std::sin(1.0 + m), std::cos(2.0 * m), 0.25 - 1e-3 * m};
  reference::ForceSpreader sp(g);
  std::vector<double> ref(3 * g.nodes());
  sp.spread(X, F, ref);
  for (const Entries how : {Entries::rows, Entries::packed}) {
    const std::vector<double> tiled = tiled_spread(g, X, F, sp.last_scale(), how);
    ASSERT_EQ(tiled.size(), ref.size());
    EXPECT_EQ(0, std::memcmp(tiled.data(), ref.data(), ref.size() * sizeof(double)));
  }
}

// An inf or NaN force: the tiles give NaN exactly at the nodes the reference makes NaN (every
// node of every stencil), 0 elsewhere, including the rest of each active tile.
TEST(TiledScatter, NonFiniteForceGivesNaNExactlyWhereTheReferenceDoes) {
  for (const Grid& g : kGrids)
    for (const double bad : {static_cast<double>(NAN), HUGE_VAL, -HUGE_VAL}) {
      const std::vector<Vec3> X = markers(g, 7, 17u);
      std::vector<Vec3> F(X.size(), Vec3{0.1, -0.2, 0.3});
      F[3].y = bad;
      reference::ForceSpreader sp(g);
      std::vector<double> ref(3 * g.nodes());
      sp.spread(X, F, ref);
      ASSERT_FALSE(sp.last_scale().finite);
      const std::vector<double> tiled = tiled_spread(g, X, F, sp.last_scale(), Entries::packed);
      std::size_t nans = 0, differ = 0;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        nans += std::isnan(ref[i]);
        differ += std::isnan(ref[i]) != std::isnan(tiled[i]) || (!std::isnan(ref[i]) && ref[i] != tiled[i]);
      }
      EXPECT_EQ(differ, 0u) << g.nx << "x" << g.ny << "x" << g.nz << ", F " << bad;
      EXPECT_GT(nans, 0u);
      if (g.nodes() > 200) EXPECT_LT(nans, ref.size()) << "some nodes stay 0 (the test can tell)";
    }
}

// warp_strided is a bijection of [0, total) (each candidate visited once), and spreads a
// warp's lanes total/32 apart.
TEST(TiledScatter, WarpStridedOrderIsABijection) {
  for (int total : {0, 1, 31, 32, 33, 64, 100, 1000, 4097}) {
    std::vector<int> seen(total, 0);
    for (int p = 0; p < total; ++p) {
      const int c = warp_strided(p, total);
      ASSERT_GE(c, 0);
      ASSERT_LT(c, total);
      seen[c] += 1;
    }
    for (int c = 0; c < total; ++c) EXPECT_EQ(seen[c], 1) << "total " << total << ", candidate " << c;
  }
  EXPECT_EQ(warp_strided(1, 1000) - warp_strided(0, 1000), 1000 / 32);
}

// small_quotient is i / n over its whole domain (0 <= i < 64, 1 <= n <= 4), and packed_entry
// visits each of a candidate's entries once: the packed range is a bijection onto the rows.
TEST(TiledScatter, PackedEntriesAreTheRowsInMixedRadix) {
  for (int n = 1; n <= 4; ++n)
    for (int i = 0; i < 64; ++i) ASSERT_EQ(small_quotient(i, n), i / n) << i << " / " << n;
  TileStencil s{};
  for (int k = 0; k < 4; ++k) s.wx[k] = 1 + k, s.wy[k] = 10 + k, s.wz[k] = 100 + k;
  for (unsigned mx = 1; mx < 16; ++mx)
    for (unsigned my = 1; my < 16; my += 3)
      for (unsigned mz = 1; mz < 16; mz += 5) {
        const TileRowMasks r{mx, my, mz, {0, 1, 2, 3}, {0, 1, 2, 3}, {0, 1, 2, 3}};
        PackedEntries p;
        pack_entries(s, r, p);
        ASSERT_EQ(p.count(), __builtin_popcount(mx) * __builtin_popcount(my) * __builtin_popcount(mz));
        std::vector<int> seen(kTileNodes, 0);
        for (int i = 0; i < p.count(); ++i) {
          int l;
          double D;
          packed_entry(p, i, l, D);
          const int kx = l % kTileEdge, ky = l / kTileEdge % kTileEdge, kz = l / (kTileEdge * kTileEdge);
          EXPECT_TRUE((mx >> kx) & 1u && (my >> ky) & 1u && (mz >> kz) & 1u) << "entry outside the masks";
          EXPECT_EQ(D, stencil_weight(s.wx[kx], s.wy[ky], s.wz[kz]));
          seen[l] += 1;
        }
        for (int l = 0; l < kTileNodes; ++l) ASSERT_LE(seen[l], 1) << "an entry visited twice";
      }
}

// segment_at finds the owner of a position in ranges laid end to end, empty ranges included
// (they share their successor's first position): the candidate segments of a tile
// (tile_scatter) and a warp's packed candidates (tile_scatter_entries, 32 counts of 0..64).
TEST(TiledScatter, SegmentAtFindsTheOwnerPastEmptyRanges) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> count(0, 64), coin(0, 2);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 32;
    std::vector<int> len(n), pos(n);
    int total = 0;
    for (int j = 0; j < n; ++j) {
      len[j] = coin(rng) == 0 ? 0 : count(rng);  // a third empty
      pos[j] = total;
      total += len[j];
    }
    for (int e = 0; e < total; ++e) {
      const int j = segment_at(pos.data(), n, e);
      ASSERT_TRUE(pos[j] <= e && e < pos[j] + len[j]) << "trial " << trial << ", position " << e;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10000);
}
