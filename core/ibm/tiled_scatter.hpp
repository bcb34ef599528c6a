#pragma once
// Spreading by tiles (gpu/gpu_tiled_spreading.cu; the same functions run on the host in
// verification/ibm/test_tiled_scatter.cpp against reference::ForceSpreader). The lattice is cut
// into tiles of 8^3 nodes; one GPU block owns one tile and adds, into a fixed-point
// accumulator of its own (core/ibm/fixed_point_force.hpp), the entries that land in it from
// every marker that can reach it:
//  - markers are binned by their stencil's first node (core/ibm/marker_bins.hpp) and sorted by
//    bin; bins of consecutive first x in one (y, z) row are consecutive, so a tile's candidates
//    are a few runs of the sorted markers (candidate_segment);
//  - a candidate's entries in the tile (tile_row_masks: per axis, which of its 4 rows fall in
//    the tile, after the wrap and the wall mirror) are added as integers.
// Integer sums are exact, so the order in which candidates and entries arrive does not matter:
// the field equals the reference's bit for bit.
#include <cstddef>
#include <cstdint>

#include "core/ibm/fixed_point_force.hpp"
#include "core/ibm/marker_bins.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/grid.hpp"
#include "core/platform.hpp"

namespace rbc::ibm {

// Tiles of E^3 nodes: E = kTileEdge (8) by default; the functions that depend on E take it as a
// template argument, so the GPU can compare 16^3 tiles (GpuTiledSpreader::set_tile_edge).
constexpr int kTileEdge = 8;
template <int E>
constexpr int tile_nodes = E * E * E;
// Candidate segments of one tile: <= 2 runs in x, <= E + 3 rows in z (the first nodes along an
// axis whose stencil meets the tile), <= E + 6 in y.
template <int E>
constexpr int max_segments = 2 * (E + 3) * (E + 6);
constexpr int kTileNodes = tile_nodes<kTileEdge>;
constexpr int kMaxSegments = max_segments<kTileEdge>;

// A marker's stencil for the tiles: x, z first nodes wrapped into the box, y as is.
struct TileStencil {
  int fx, fy, fz, pad;
  double wx[4], wy[4], wz[4];
};

RBC_HD_INLINE TileStencil tile_stencil(const MarkerStencil& s, const Grid& g) {
  TileStencil o;
  o.fx = wrap_periodic(s.x.first, g.nx);
  o.fy = s.y.first;
  o.fz = wrap_periodic(s.z.first, g.nz);
  o.pad = 0;
  for (int k = 0; k < 4; ++k) o.wx[k] = s.x.w[k], o.wy[k] = s.y.w[k], o.wz[k] = s.z.w[k];
  return o;
}

struct TileGrid {
  int ntx, nty, ntz;
  RBC_HD_INLINE int count() const { return ntx * nty * ntz; }
  RBC_HD_INLINE int index(int tx, int ty, int tz) const { return (tz * nty + ty) * ntx + tx; }
};

template <int E = kTileEdge>
RBC_HD_INLINE TileGrid tile_grid(const Grid& g) {
  return {(g.nx + E - 1) / E, (g.ny + E - 1) / E, (g.nz + E - 1) / E};
}

// The nodes of tile `tile`: [x0, x1) x [y0, y1) x [z0, z1) (partial at the far faces).
struct TileBox {
  int x0, y0, z0, x1, y1, z1;
};

template <int E = kTileEdge>
RBC_HD_INLINE TileBox tile_box(const TileGrid& t, const Grid& g, int tile) {
  TileBox b;
  b.x0 = tile % t.ntx * E;
  b.y0 = tile / t.ntx % t.nty * E;
  b.z0 = tile / (t.ntx * t.nty) * E;
  b.x1 = b.x0 + E < g.nx ? b.x0 + E : g.nx;
  b.y1 = b.y0 + E < g.ny ? b.y0 + E : g.ny;
  b.z1 = b.z0 + E < g.nz ? b.z0 + E : g.nz;
  return b;
}

// Node l < E^3 of the tile (x fastest): its coordinates; false past the grid's far faces.
template <int E = kTileEdge>
RBC_HD_INLINE bool tile_node(const TileBox& b, int l, int& x, int& y, int& z) {
  x = b.x0 + l % E, y = b.y0 + l / E % E, z = b.z0 + l / (E * E);
  return x < b.x1 && y < b.y1 && z < b.z1;
}

// ---- the tile's candidates: runs of bins ---------------------------------------------------

// First nodes along a periodic axis whose stencil reaches [a0, a1): a0 - 3 .. a1 - 1 wrapped,
// as 1 or 2 runs [lo, hi] of ascending first nodes; the whole axis when n <= a1 - a0 + 3 (each
// first node once).
struct AxisRuns {
  int count, lo[2], hi[2];
};

RBC_HD_INLINE AxisRuns periodic_runs(int a0, int a1, int n) {
  AxisRuns r;
  if (n <= a1 - a0 + 3) {
    r.count = 1, r.lo[0] = 0, r.hi[0] = n - 1;
  } else if (a0 - 3 >= 0) {
    r.count = 1, r.lo[0] = a0 - 3, r.hi[0] = a1 - 1;
  } else {  // a0 - 3 < 0 <= a1 - 1 < n + a0 - 3: two runs
    r.count = 2, r.lo[0] = 0, r.hi[0] = a1 - 1, r.lo[1] = n + a0 - 3, r.hi[1] = n - 1;
  }
  return r;
}

// The tile's candidate rows: z first nodes (runs), y first rows fy in [ylo, yhi] (the union of
// bin_row_range over the tile's rows: lo and hi grow with y), x runs.
struct TileCandidates {
  AxisRuns x, z;
  int ylo, yhi, nz_first;  // nz_first: z first nodes in the runs
  RBC_HD_INLINE int segments() const { return x.count * (yhi - ylo + 1) * nz_first; }
};

RBC_HD_INLINE TileCandidates tile_candidates(const TileBox& b, const Grid& g) {
  TileCandidates c;
  c.x = periodic_runs(b.x0, b.x1, g.nx);
  c.z = periodic_runs(b.z0, b.z1, g.nz);
  int h;
  bin_row_range(b.y0, g.ny, c.ylo, h);
  bin_row_range(b.y1 - 1, g.ny, h, c.yhi);
  c.nz_first = 0;
  for (int r = 0; r < c.z.count; ++r) c.nz_first += c.z.hi[r] - c.z.lo[r] + 1;
  return c;
}

// Segment s < c.segments(): the bins [first_bin, last_bin] (consecutive first x in one row).
RBC_HD_INLINE void candidate_segment(const TileCandidates& c, const Grid& g, int s, std::size_t& first_bin,
                                     std::size_t& last_bin) {
  const int xr = s % c.x.count, rest = s / c.x.count;
  const int ny = c.yhi - c.ylo + 1, fy = c.ylo + rest % ny;
  int zi = rest / ny, fz = c.z.lo[0] + zi;
  if (zi > c.z.hi[0] - c.z.lo[0]) fz = c.z.lo[1] + (zi - (c.z.hi[0] - c.z.lo[0] + 1));
  first_bin = bin_index(g, c.x.lo[xr], fy, fz);
  last_bin = bin_index(g, c.x.hi[xr], fy, fz);
}

// Segments laid end to end (pos[s]: the first position of segment s, ascending; empty
// segments share their successor's pos): the segment holding position ci, the last s with
// pos[s] <= ci (binary search).
RBC_HD_INLINE int segment_at(const int* pos, int ns, int ci) {
  int lo = 0, hi = ns - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (pos[mid] <= ci) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// A bijection of [0, total) that hands the 32 lanes of a warp candidates total/32 apart (from
// different rows of bins, so their entries land on different nodes and their shared-memory
// atomics do not collide): p = a + 32 b -> a (total / 32) + b below 32 (total / 32), the tail as is.
RBC_HD_INLINE int warp_strided(int p, int total) {
  const int q = total / 32;
  return p < 32 * q ? (p % 32) * q + p / 32 : p;
}

// ---- one candidate's entries in the tile -----------------------------------------------------

// i + k wrapped, for i in [0, n) and k in 0..3 (no division).
RBC_HD_INLINE int wrap_ahead(int i, int n) {
  while (i >= n) i -= n;
  return i;
}

// Per axis: bit k set when the stencil's row k (after the wrap, and the wall mirror in y)
// lies in the tile; local[k]: its offset from the tile's first node.
struct TileRowMasks {
  unsigned x, y, z;
  int lx[4], ly[4], lz[4];
};

RBC_HD_INLINE TileRowMasks tile_row_masks(const TileStencil& s, const Grid& g, const TileBox& b) {
  TileRowMasks r;
  r.x = r.y = r.z = 0u;
  RBC_UNROLL
  for (int k = 0; k < 4; ++k) {
    const int x = wrap_ahead(s.fx + k, g.nx), y = mirror_row(s.fy + k, g.ny), z = wrap_ahead(s.fz + k, g.nz);
    r.lx[k] = x - b.x0, r.ly[k] = y - b.y0, r.lz[k] = z - b.z0;
    if (x >= b.x0 && x < b.x1) r.x |= 1u << k;
    if (y >= b.y0 && y < b.y1) r.y |= 1u << k;
    if (z >= b.z0 && z < b.z1) r.z |= 1u << k;
  }
  return r;
}

// add(local, D) for each entry k = kx + 4 (ky + 4 kz) of the candidate that lies in the tile:
// local = lx + E (ly + E lz), D = (wx wy) wz as stencil_node's.
template <int E = kTileEdge, class Add>
RBC_HD_INLINE void for_each_entry_in_tile(const TileStencil& s, const TileRowMasks& r, Add add) {
  RBC_UNROLL
  for (int kz = 0; kz < 4; ++kz) {
    if (!((r.z >> kz) & 1u)) continue;
    RBC_UNROLL
    for (int ky = 0; ky < 4; ++ky) {
      if (!((r.y >> ky) & 1u)) continue;
      RBC_UNROLL
      for (int kx = 0; kx < 4; ++kx) {
        if (!((r.x >> kx) & 1u)) continue;
        add(r.lx[kx] + E * (r.ly[ky] + E * r.lz[kz]), stencil_weight(s.wx[kx], s.wy[ky], s.wz[kz]));
      }
    }
  }
}

// ---- one candidate's entries as a dense range (the per-entry scatter) ------------------------

// i / n for 0 <= i < 64 and 1 <= n <= 4 without a division: (i ceil(2^16 / n)) >> 16, exact in
// this range (the error i (3 ceil(2^16/3) - 2^16) / (3 2^16) < 1/3 for n = 3; n = 1, 2, 4 exact).
RBC_HD_INLINE int small_quotient(int i, int n) { return (i * (n == 3 ? 21846 : 65536 >> (n >> 1))) >> 16; }

// The candidate's entries in the tile, packed: per axis its n rows in the tile (ascending k),
// their weights and their offsets in the tile's node index (x: 1, y: E, z: E^2).
// Entry i in [0, nx ny nz) is (ix, iy, iz) = i in mixed radix, x fastest.
struct PackedEntries {
  double wx[4], wy[4], wz[4];
  short ox[4], oy[4], oz[4];
  signed char nx, ny, nz, pad;
  RBC_HD_INLINE int count() const { return nx * ny * nz; }
};

// p may live in GPU shared memory (written in place: its rows are indexed at run time).
template <int E = kTileEdge>
RBC_HD_INLINE void pack_entries(const TileStencil& s, const TileRowMasks& r, PackedEntries& p) {
  int nx = 0, ny = 0, nz = 0;
  RBC_UNROLL
  for (int k = 0; k < 4; ++k) {
    if ((r.x >> k) & 1u) p.wx[nx] = s.wx[k], p.ox[nx++] = static_cast<short>(r.lx[k]);
    if ((r.y >> k) & 1u) p.wy[ny] = s.wy[k], p.oy[ny++] = static_cast<short>(E * r.ly[k]);
    if ((r.z >> k) & 1u) p.wz[nz] = s.wz[k], p.oz[nz++] = static_cast<short>(E * E * r.lz[k]);
  }
  p.nx = static_cast<signed char>(nx), p.ny = static_cast<signed char>(ny), p.nz = static_cast<signed char>(nz);
  p.pad = 0;
}

// Entry i < p.count(): its node in the tile (local) and weight D, the values
// for_each_entry_in_tile gives that entry.
RBC_HD_INLINE void packed_entry(const PackedEntries& p, int i, int& local, double& D) {
  const int a = small_quotient(i, p.nx), ix = i - a * p.nx;
  const int iz = small_quotient(a, p.ny), iy = a - iz * p.ny;
  local = p.ox[ix] + p.oy[iy] + p.oz[iz];
  D = stencil_weight(p.wx[ix], p.wy[iy], p.wz[iz]);
}

// A tile node's force component from its accumulated word. With a non-finite scale (some force
// is inf or NaN) the tile counts entries instead of adding contributions (+1 each), and the
// node is NaN where any entry landed, else 0: the reference's field (NaN at every node of every
// stencil).
RBC_HD_INLINE double tile_node_force(std::uint64_t word, const FixedScale& s) {
  if (!s.finite) return word != 0 ? quiet_nan() : 0.0;
  return dequantize(word, s);
}

// ---- which tiles to visit ----------------------------------------------------------------------

// Append v to a[0, n) unless it is there already.
RBC_HD_INLINE void add_distinct(int* a, int& n, int v) {
  for (int j = 0; j < n; ++j)
    if (a[j] == v) return;
  a[n++] = v;
}

// mark(tile) for every tile holding a node of the stencil (each distinct tile once).
template <int E = kTileEdge, class Mark>
RBC_HD_INLINE void for_each_touched_tile(const TileStencil& s, const Grid& g, const TileGrid& t, Mark mark) {
  int tx[4], ty[4], tz[4], nx = 0, ny = 0, nz = 0;
  for (int k = 0; k < 4; ++k) {
    add_distinct(tx, nx, wrap_ahead(s.fx + k, g.nx) / E);
    add_distinct(ty, ny, mirror_row(s.fy + k, g.ny) / E);
    add_distinct(tz, nz, wrap_ahead(s.fz + k, g.nz) / E);
  }
  for (int c = 0; c < nz; ++c)
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a) mark(t.index(tx[a], ty[b], tz[c]));
}

}  // namespace rbc::ibm
