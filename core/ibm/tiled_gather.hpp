#pragma once
// The pieces of the tiled spreading gather (gpu/gpu_tiled_spreading.hpp) that decide which
// markers reach which node and in what order, host and device, so the logic can be checked
// on the host against reference::ForceSpreader (verification/ibm/test_tiled_gather.cpp):
//  - a marker's home tile: the 4^3 lattice tile of its stencil's lowest node (x, z wrapped,
//    y after the wall mirror);
//  - the home tiles whose markers can reach a tile: up to two tiles below in each axis (a
//    4-wide stencil spans at most three tiles when the last, partial tile is 1 or 2 wide);
//  - one marker's contribution at one node: its stencil entries that land on the node, in
//    ascending k = kx + 4 (ky + 4 kz), with D = (phi_x phi_y) phi_z as ibm::stencil_node; the
//    rows are matched to the tile once per (marker, tile) (tile_row_masks).
// Walking the candidate markers in ascending index and calling add_marker_at_local_node gives
// the node the reference's sum in ascending slot 64 m + k (core/ibm/gather_node_force.hpp).
#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/grid.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

constexpr int kTileEdge = 4;
constexpr int kMaxHomeTiles = 27;

// A marker's stencil for the tile walk: x, z first nodes wrapped into the box, y as is.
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

// Home tile of a marker (index in TileGrid).
RBC_HD_INLINE int home_tile(const TileStencil& s, const Grid& g, const TileGrid& t) {
  int ylo = mirror_row(s.fy, g.ny);
  for (int k = 1; k < 4; ++k) {
    const int y = mirror_row(s.fy + k, g.ny);
    ylo = y < ylo ? y : ylo;
  }
  return t.index(s.fx / kTileEdge, ylo / kTileEdge, s.fz / kTileEdge);
}

// The distinct home tiles whose markers can reach tile (tx, ty, tz), in a fixed order; returns
// their number (<= kMaxHomeTiles).
RBC_HD_INLINE int candidate_homes(const TileGrid& t, int tx, int ty, int tz, int* homes) {
  int hxs[3], hys[3], hzs[3], nx = 0, ny = 0, nz = 0;
  for (int d = 0; d < 3; ++d) {
    const int hx = ((tx - d) % t.ntx + t.ntx) % t.ntx, hz = ((tz - d) % t.ntz + t.ntz) % t.ntz, hy = ty - d;
    bool seen = false;
    for (int j = 0; j < nx; ++j) seen = seen || hxs[j] == hx;
    if (!seen) hxs[nx++] = hx;
    seen = false;
    for (int j = 0; j < nz; ++j) seen = seen || hzs[j] == hz;
    if (!seen) hzs[nz++] = hz;
    if (hy >= 0) hys[ny++] = hy;
  }
  int h = 0;
  for (int a = 0; a < nz; ++a)
    for (int b = 0; b < ny; ++b)
      for (int e = 0; e < nx; ++e) homes[h++] = t.index(hxs[e], hys[b], hzs[a]);
  return h;
}

// Which stencil rows of a marker land on which local coordinate of one tile: bit k of
// x[l] is set when row k along x (wrapped) is the tile's local column l, likewise y (after the
// wall mirror) and z. Computed once per (candidate, tile); rows outside the tile set no bit.
struct TileRowMasks {
  unsigned char x[kTileEdge], y[kTileEdge], z[kTileEdge];
};

RBC_HD_INLINE TileRowMasks tile_row_masks(const TileStencil& s, const Grid& g, int x0, int y0, int z0) {
  TileRowMasks r{};
  for (int k = 0; k < 4; ++k) {
    const int lx = wrap_periodic(s.fx + k, g.nx) - x0, ly = mirror_row(s.fy + k, g.ny) - y0,
              lz = wrap_periodic(s.fz + k, g.nz) - z0;
    if (lx >= 0 && lx < kTileEdge) r.x[lx] |= static_cast<unsigned char>(1u << k);
    if (ly >= 0 && ly < kTileEdge) r.y[ly] |= static_cast<unsigned char>(1u << k);
    if (lz >= 0 && lz < kTileEdge) r.z[lz] |= static_cast<unsigned char>(1u << k);
  }
  return r;
}

// Add marker (s, F)'s entries at the tile's local node (lx, ly, lz) to (fx, fy, fz), in
// ascending k = kx + 4 (ky + 4 kz) (the order of ibm::stencil_node).
RBC_HD_INLINE void add_marker_at_local_node(const TileStencil& s, const TileRowMasks& r, Vec3 F, int lx, int ly,
                                            int lz, double& fx, double& fy, double& fz) {
  const unsigned bx = r.x[lx], by = r.y[ly], bz = r.z[lz];
  if (!(bx && by && bz)) return;
  for (int kz = 0; kz < 4; ++kz) {
    if (!(bz >> kz & 1u)) continue;
    for (int ky = 0; ky < 4; ++ky) {
      if (!(by >> ky & 1u)) continue;
      for (int kx = 0; kx < 4; ++kx) {
        if (!(bx >> kx & 1u)) continue;
        const double D = (s.wx[kx] * s.wy[ky]) * s.wz[kz];
        fx += D * F.x;
        fy += D * F.y;
        fz += D * F.z;
      }
    }
  }
}

// The tiles a marker of home tile `home` can reach (the inverse of candidate_homes), marked
// through mark(tile); duplicates possible when the box has fewer than 3 tiles along an axis.
template <class Mark>
RBC_HD_INLINE void reachable_tiles(const TileGrid& t, int home, Mark mark) {
  const int hx = home % t.ntx, hy = (home / t.ntx) % t.nty, hz = home / (t.ntx * t.nty);
  for (int dz = 0; dz < 3; ++dz)
    for (int dy = 0; dy < 3; ++dy)
      for (int dx = 0; dx < 3; ++dx)
        if (hy + dy < t.nty) mark(t.index((hx + dx) % t.ntx, hy + dy, (hz + dz) % t.ntz));
}

}  // namespace rbc::ibm
