#pragma once
// Spreading as a gather over marker bins (gpu/gpu_tiled_spreading.cu; the same functions run on
// the host in verification/ibm/test_tiled_gather.cpp against reference::ForceSpreader). A node's
// force is the reference's sum, D F_m over its stencil entries in ascending slot s = 64 m + k
// (core/ibm/gather_node_force.hpp), found without sorting the 64 M contributions:
//  - a marker's bin is its stencil's first node: x and z wrapped into the box, y as is, in
//    [-3, ny - 1] (a checked marker has -1 <= Y <= ny + 1, first = floor(Y - 1.5));
//  - the bins that can reach node (x, y, z) (for_each_candidate): first x and z up to 3 below
//    (wrapped), first y in bin_row_range (the direct rows and the wall mirror's ghost rows);
//  - one marker's entries at one node (node_row_masks), in ascending k = kx + 4 (ky + 4 kz);
//  - the node's slots are summed in ascending order, kPassSlots at a time (gather_node_from_bins:
//    each pass keeps the kPassSlots smallest slots above the last pass's in a sorted buffer).
// Tiles of 4^3 nodes only say which nodes to visit: those of the tiles some stencil touches.
#include <cstdint>

#include "core/ibm/gather_node_force.hpp"
#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/grid.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

constexpr int kTileEdge = 4;
constexpr int kBinRowLow = -3;   // lowest first row of a checked marker's stencil
constexpr int kPassSlots = 32;   // slots per summation pass (a node has ~15 at phi = 0.41)

// A marker's stencil for the gather: x, z first nodes wrapped into the box, y as is.
struct TileStencil {
  int fx, fy, fz, pad;
  double wx[4], wy[4], wz[4];
};

struct TileGrid {
  int ntx, nty, ntz;
  RBC_HD_INLINE int count() const { return ntx * nty * ntz; }
  RBC_HD_INLINE int index(int tx, int ty, int tz) const { return (tz * nty + ty) * ntx + tx; }
};

RBC_HD_INLINE TileGrid tile_grid(const Grid& g) {
  return {(g.nx + kTileEdge - 1) / kTileEdge, (g.ny + kTileEdge - 1) / kTileEdge, (g.nz + kTileEdge - 1) / kTileEdge};
}

RBC_HD_INLINE TileStencil tile_stencil(const MarkerStencil& s, const Grid& g) {
  TileStencil o;
  o.fx = wrap_periodic(s.x.first, g.nx);
  o.fy = s.y.first;
  o.fz = wrap_periodic(s.z.first, g.nz);
  o.pad = 0;
  for (int k = 0; k < 4; ++k) o.wx[k] = s.x.w[k], o.wy[k] = s.y.w[k], o.wz[k] = s.z.w[k];
  return o;
}

// ---- bins: one per possible first node -------------------------------------------------------

RBC_HD_INLINE std::size_t bin_count(const Grid& g) {
  return static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny - kBinRowLow) * static_cast<std::size_t>(g.nz);
}

RBC_HD_INLINE std::size_t bin_index(const Grid& g, int fx, int fy, int fz) {
  return static_cast<std::size_t>(fx) +
         static_cast<std::size_t>(g.nx) *
             (static_cast<std::size_t>(fy - kBinRowLow) + static_cast<std::size_t>(g.ny - kBinRowLow) * fz);
}

// A marker's bin. fy outside [-3, ny - 1] only for a marker the channel check rejects; the
// clamp keeps a device kernel in bounds should one reach it (as mirror_row's).
RBC_HD_INLINE std::size_t marker_bin(const TileStencil& s, const Grid& g) {
  const int fy = s.fy < kBinRowLow ? kBinRowLow : (s.fy > g.ny - 1 ? g.ny - 1 : s.fy);
  return bin_index(g, s.fx, fy, s.fz);
}

// First rows fy in [lo, hi] include every fy with mirror_row(fy + j) == y for some j in 0..3:
// direct rows fy in [y - 3, y]; bottom ghosts (-1 - y = fy + j) need y <= 2; top ghosts
// (2 ny - 1 - y = fy + j) need y >= ny - 3; mirror_row's clamp acts only for ny <= 2.
RBC_HD_INLINE void bin_row_range(int y, int ny, int& lo, int& hi) {
  lo = y <= 2 ? kBinRowLow : y - 3;
  hi = y >= ny - 3 ? ny - 1 : y;
}

// visit(i) for the position i of every marker in the bins that can reach node (x, y, z), given
// the markers sorted by bin (begin[b], end[b]: bin b's range). Each bin is visited once: first
// x = wrap(x - d) for d < min(4, nx) are distinct.
template <class Visit>
RBC_HD_INLINE void for_each_candidate(const Grid& g, const int* begin, const int* end, int x, int y, int z,
                                      Visit visit) {
  int lo, hi;
  bin_row_range(y, g.ny, lo, hi);
  const int dxs = g.nx < 4 ? g.nx : 4, dzs = g.nz < 4 ? g.nz : 4;
  for (int dz = 0; dz < dzs; ++dz) {
    const int fz = wrap_periodic(z - dz, g.nz);
    for (int fy = lo; fy <= hi; ++fy)
      for (int dx = 0; dx < dxs; ++dx) {
        const std::size_t b = bin_index(g, wrap_periodic(x - dx, g.nx), fy, fz);
        for (int i = begin[b]; i < end[b]; ++i) visit(i);
      }
  }
}

// ---- one marker at one node --------------------------------------------------------------------

// i + k wrapped, for i in [0, n) and k in 0..3 (no division).
RBC_HD_INLINE int wrap_ahead(int i, int n) {
  while (i >= n) i -= n;
  return i;
}

// Bit k of x (y, z) is set when the stencil's row k along that axis lands on the node's column
// (after the wrap, and the wall mirror in y): the entries k = kx + 4 (ky + 4 kz) at the node.
struct NodeRowMasks {
  unsigned x, y, z;
};

RBC_HD_INLINE NodeRowMasks node_row_masks(const TileStencil& s, const Grid& g, int x, int y, int z) {
  NodeRowMasks r{0u, 0u, 0u};
  for (int k = 0; k < 4; ++k) {
    if (wrap_ahead(s.fx + k, g.nx) == x) r.x |= 1u << k;
    if (mirror_row(s.fy + k, g.ny) == y) r.y |= 1u << k;
    if (wrap_ahead(s.fz + k, g.nz) == z) r.z |= 1u << k;
  }
  return r;
}

// Insert slot into the ascending buffer buf[0, n) of capacity kPassSlots, dropping the largest
// when full (slots are distinct).
RBC_HD_INLINE void insert_slot(std::uint32_t* buf, int& n, std::uint32_t slot) {
  if (n == kPassSlots && slot >= buf[kPassSlots - 1]) return;
  int i = n < kPassSlots ? n++ : kPassSlots - 1;
  for (; i > 0 && buf[i - 1] > slot; --i) buf[i] = buf[i - 1];
  buf[i] = slot;
}

// The force on node (x, y, z): sorted_m[i] is the marker at sorted position i, st and F are
// indexed by marker. D = (wx wy) wz and the additions are those of stencil_node and
// gather_node_force, in ascending slot: the reference's sum bit for bit.
RBC_HD_INLINE Vec3 gather_node_from_bins(const Grid& g, const int* begin, const int* end,
                                         const std::uint32_t* sorted_m, const TileStencil* st, const Vec3* F, int x,
                                         int y, int z) {
  double fx = 0, fy = 0, fz = 0;
  std::uint32_t buf[kPassSlots];
  std::int64_t last = -1;  // the largest slot summed so far
  for (;;) {
    int n = 0;
    for_each_candidate(g, begin, end, x, y, z, [&](int i) {
      const std::uint32_t m = sorted_m[i];
      const NodeRowMasks r = node_row_masks(st[m], g, x, y, z);
      if (!(r.x && r.y && r.z)) return;
      for (int kz = 0; kz < 4; ++kz)
        for (int ky = 0; ky < 4; ++ky)
          for (int kx = 0; kx < 4; ++kx)
            if ((r.z >> kz) & (r.y >> ky) & (r.x >> kx) & 1u) {
              const std::uint32_t slot = static_cast<std::uint32_t>(kStencilNodes) * m + (kx + 4 * (ky + 4 * kz));
              if (static_cast<std::int64_t>(slot) > last) insert_slot(buf, n, slot);
            }
    });
    for (int j = 0; j < n; ++j) {
      const std::uint32_t m = buf[j] / kStencilNodes, k = buf[j] % kStencilNodes;
      const TileStencil& s = st[m];
      add_contribution(stencil_weight(s.wx[k & 3], s.wy[(k >> 2) & 3], s.wz[k >> 4]), F[m], fx, fy, fz);
    }
    if (n < kPassSlots) break;
    last = buf[kPassSlots - 1];
  }
  return {fx, fy, fz};
}

// ---- which tiles to visit ----------------------------------------------------------------------

// Append v to a[0, n) unless it is there already.
RBC_HD_INLINE void add_distinct(int* a, int& n, int v) {
  for (int j = 0; j < n; ++j)
    if (a[j] == v) return;
  a[n++] = v;
}

// mark(tile) for every tile holding a node of the stencil (each distinct tile once).
template <class Mark>
RBC_HD_INLINE void for_each_touched_tile(const TileStencil& s, const Grid& g, const TileGrid& t, Mark mark) {
  int tx[4], ty[4], tz[4], nx = 0, ny = 0, nz = 0;
  for (int k = 0; k < 4; ++k) {
    add_distinct(tx, nx, wrap_ahead(s.fx + k, g.nx) / kTileEdge);
    add_distinct(ty, ny, mirror_row(s.fy + k, g.ny) / kTileEdge);
    add_distinct(tz, nz, wrap_ahead(s.fz + k, g.nz) / kTileEdge);
  }
  for (int c = 0; c < nz; ++c)
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a) mark(t.index(tx[a], ty[b], tz[c]));
}

}  // namespace rbc::ibm
