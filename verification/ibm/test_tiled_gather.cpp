// The logic of the tiled spreading gather (core/ibm/tiled_gather.hpp, used by
// gpu/gpu_tiled_spreading.cu) run on the host: markers sorted by bin (their stencil's first
// node), every node of every touched tile summing its candidates' entries in ascending slot.
// It must give reference::spread_forces bit for bit (same arithmetic on the same compiler), and
// the candidate walk must visit every marker reaching a node exactly once. Grids with partial
// tiles of width 1, 2 and 3, x and z shorter than the stencil (1, 2, 3 nodes; IBM needs
// ny >= 4), markers at and beyond both walls and far across the periodic seams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// Markers sorted by bin (stable: ascending m within a bin) and the bin ranges, as the device's
// radix sort and bin_ranges kernel produce them.
struct Bins {
  std::vector<TileStencil> st;
  std::vector<std::uint32_t> sorted_m;
  std::vector<int> begin, end;
};

Bins make_bins(const Grid& g, const std::vector<Vec3>& X) {
  Bins b;
  std::vector<std::size_t> key(X.size());
  for (std::size_t m = 0; m < X.size(); ++m) {
    b.st.push_back(tile_stencil(marker_stencil(X[m]), g));
    key[m] = marker_bin(b.st[m], g);
    b.sorted_m.push_back(static_cast<std::uint32_t>(m));
  }
  std::stable_sort(b.sorted_m.begin(), b.sorted_m.end(),
                   [&key](std::uint32_t a, std::uint32_t c) { return key[a] < key[c]; });
  b.begin.assign(bin_count(g), 0);
  b.end.assign(bin_count(g), 0);
  for (std::size_t i = 0; i < b.sorted_m.size(); ++i) {
    const std::size_t k = key[b.sorted_m[i]];
    if (i == 0 || key[b.sorted_m[i - 1]] != k) b.begin[k] = static_cast<int>(i);
    b.end[k] = static_cast<int>(i + 1);
  }
  return b;
}

// gather_node_from_bins at every node of every tile that some stencil touches; other nodes 0.
std::vector<double> tiled_spread(const Grid& g, const std::vector<Vec3>& X, const std::vector<Vec3>& F) {
  const Bins b = make_bins(g, X);
  const TileGrid t = tile_grid(g);
  std::vector<char> active(t.count(), 0);
  for (const TileStencil& s : b.st) for_each_touched_tile(s, g, t, [&active](int tile) { active[tile] = 1; });
  const std::size_t N = g.nodes();
  std::vector<double> field(3 * N, 0.0);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        if (!active[t.index(x / kTileEdge, y / kTileEdge, z / kTileEdge)]) continue;
        const Vec3 f = gather_node_from_bins(g, b.begin.data(), b.end.data(), b.sorted_m.data(), b.st.data(),
                                             F.data(), x, y, z);
        const std::size_t n = g.index(x, y, z);
        field[n] = f.x, field[N + n] = f.y, field[2 * N + n] = f.z;
      }
  return field;
}

const Grid kGrids[] = {{17, 11, 13}, {5, 7, 3}, {33, 9, 6}, {4, 4, 4}, {10, 10, 10},
                       {9, 6, 7},    {2, 5, 1}, {3, 4, 5},  {1, 6, 2}};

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

TEST(TiledGather, CandidatesAreExactlyTheMarkersReachingTheNodeEachOnce) {
  // Every marker whose stencil has an entry at a node is visited once by the node's candidate
  // walk, and every marker visited either reaches the node or is excluded by its masks; every
  // node a stencil reaches lies in a tile the stencil marks.
  for (const Grid& g : kGrids) {
    const std::vector<Vec3> X = markers(g, 301, 5u);
    const Bins b = make_bins(g, X);
    const TileGrid t = tile_grid(g);
    for (std::size_t m = 0; m < X.size(); ++m) {
      std::set<int> marked;
      for_each_touched_tile(b.st[m], g, t, [&marked](int tile) { marked.insert(tile); });
      const MarkerStencil st = marker_stencil(X[m]);
      for (int k = 0; k < kStencilNodes; ++k) {
        const std::size_t n = stencil_node(st, g, k).node;
        const int x = static_cast<int>(n % g.nx), y = static_cast<int>(n / g.nx % g.ny),
                  z = static_cast<int>(n / (static_cast<std::size_t>(g.nx) * g.ny));
        EXPECT_EQ(marked.count(t.index(x / kTileEdge, y / kTileEdge, z / kTileEdge)), 1u) << "tile not marked";
        int seen = 0;
        for_each_candidate(g, b.begin.data(), b.end.data(), x, y, z,
                           [&](int i) { seen += b.sorted_m[i] == static_cast<std::uint32_t>(m); });
        EXPECT_EQ(seen, 1) << "grid " << g.nx << "x" << g.ny << "x" << g.nz << ", marker " << m << ", entry " << k;
        const NodeRowMasks r = node_row_masks(b.st[m], g, x, y, z);
        EXPECT_TRUE((r.x >> (k & 3)) & (r.y >> ((k >> 2) & 3)) & (r.z >> (k >> 4)) & 1u) << "entry " << k << " masked";
      }
    }
  }
}

TEST(TiledGather, PassesOfThirtyTwoSlotsKeepAscendingOrder) {
  // More than kPassSlots entries at one node (1001 markers on a 4 x 4 x 4 box: every marker
  // reaches every node, several times across the seams): the passes must still sum in ascending
  // slot, i.e. equal the reference bit for bit.
  const Grid g{4, 4, 4};
  const std::vector<Vec3> X = markers(g, 1001, 17u);
  std::vector<Vec3> F(X.size());
  for (std::size_t m = 0; m < F.size(); ++m) F[m] = {std::sin(1.0 + m), std::cos(2.0 * m), 0.25 - 1e-3 * m};
  std::vector<double> ref;
  reference::spread_forces(g, X, F, ref);
  const std::vector<double> tiled = tiled_spread(g, X, F);
  ASSERT_EQ(tiled.size(), ref.size());
  EXPECT_EQ(0, std::memcmp(tiled.data(), ref.data(), ref.size() * sizeof(double)));
}
