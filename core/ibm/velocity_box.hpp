#pragma once
// The node update by tiles (gpu/gpu_tiled_node_update.cu; host test
// verification/ibm/test_velocity_box.cpp): one GPU block per 8^3 tile moves the markers whose
// stencil's first node lies in the tile (the tile's own markers), interpolating from a copy of
// the velocity around the tile held in shared memory (the box) instead of scattered global reads.
//  - own markers: bins (core/ibm/marker_bins.hpp) with first x, z in the tile and first y in
//    the tile's rows; the lowest tile row also owns first rows -3..-1 (markers beyond the
//    bottom wall), so every bin has exactly one owner (own_rows, own_segment);
//  - the box: the tile plus the stencil's reach (3 nodes) and one node of margin on each side
//    (kBoxEdge = 13), so the RK4 stages at X + dt/2 k stay inside it while |dt k| < 1
//    (box_first_row: also the mirror rows of markers beyond the top wall);
//    x and z wrap, rows outside the channel are not loaded (the ghost rule reads mirror rows);
//  - BoxVelocity reads a node from the box when it lies there, else from the global field: the
//    same doubles either way, so interpolate_velocity_at gives the same bits as PackedVelocity.
#include <cstddef>

#include "core/ibm/interpolate_velocity.hpp"
#include "core/ibm/marker_bins.hpp"
#include "core/ibm/tiled_scatter.hpp"
#include "core/lbm/grid.hpp"
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::ibm {

constexpr int kBoxEdge = kTileEdge + 3 + 2;
constexpr int kBoxNodes = kBoxEdge * kBoxEdge * kBoxEdge;

// ---- the tile's own markers ---------------------------------------------------------------

// First rows fy owned by the tile with box b: [y0, y1), from kBinRowLow for the lowest tile.
RBC_HD_INLINE void own_rows(const TileBox& b, int& lo, int& hi) {
  lo = b.y0 == 0 ? kBinRowLow : b.y0;
  hi = b.y1 - 1;
}

// The tile's own bins as segments of consecutive bins (one x run per (fy, fz) row).
RBC_HD_INLINE int own_segments(const TileBox& b) {
  int lo, hi;
  own_rows(b, lo, hi);
  return (hi - lo + 1) * (b.z1 - b.z0);
}

// Segment s < own_segments(b): bins [first_bin, last_bin].
RBC_HD_INLINE void own_segment(const TileBox& b, const Grid& g, int s, std::size_t& first_bin,
                               std::size_t& last_bin) {
  int lo, hi;
  own_rows(b, lo, hi);
  const int fy = lo + s % (hi - lo + 1), fz = b.z0 + s / (hi - lo + 1);
  first_bin = bin_index(g, b.x0, fy, fz);
  last_bin = bin_index(g, b.x1 - 1, fy, fz);
}

// ---- the velocity box ---------------------------------------------------------------------

// The box's first row: y0 - 1, or lower for a partial top tile, whose markers beyond the top
// wall read mirror rows down to ny - 4 (first row ny - 1, one spacing of stage displacement).
RBC_HD_INLINE int box_first_row(const TileBox& b, const Grid& g) {
  return b.y0 - 1 < g.ny - 4 ? b.y0 - 1 : g.ny - 4;
}

// Box cell l = lx + kBoxEdge (ly + kBoxEdge lz) holds node (b.x0 - 1 + lx, box_first_row + ly,
// b.z0 - 1 + lz), x and z wrapped; *y_in is false for a row outside [0, ny) (not loaded).
RBC_HD_INLINE std::size_t box_node(const TileBox& b, const Grid& g, int l, bool* y_in) {
  const int lx = l % kBoxEdge, ly = l / kBoxEdge % kBoxEdge, lz = l / (kBoxEdge * kBoxEdge);
  const int y = box_first_row(b, g) + ly;
  *y_in = y >= 0 && y < g.ny;
  return g.index(wrap_periodic(b.x0 - 1 + lx, g.nx), *y_in ? y : 0, wrap_periodic(b.z0 - 1 + lz, g.nz));
}

// Offset of wrapped coordinate c from the box's first coordinate c0 = tile start - 1 along a
// periodic axis of n nodes; in [0, kBoxEdge) when the box holds it.
RBC_HD_INLINE int box_offset(int c, int c0, int n) {
  int l = c - c0;
  if (l < 0) l += n;
  if (l >= n) l -= n;
  return l;
}

// u_at for interpolate_velocity_at: the box where it holds the node, else the packed field.
struct BoxVelocity {
  const Vec3* box;  // kBoxNodes, filled by box_node
  const Vec3* u;    // packed field
  Grid g;
  int x0, y0, z0;   // box origin (box_node)
  RBC_HD_INLINE Vec3 operator()(int x, int y, int z) const {
    const int lx = box_offset(x, x0, g.nx), ly = y - y0, lz = box_offset(z, z0, g.nz);
    if (lx < kBoxEdge && ly >= 0 && ly < kBoxEdge && lz < kBoxEdge) return box[lx + kBoxEdge * (ly + kBoxEdge * lz)];
    return u[g.index(x, y, z)];
  }
};

RBC_HD_INLINE BoxVelocity box_velocity(const Vec3* box, const Vec3* u, const Grid& g, const TileBox& b) {
  return {box, u, g, b.x0 - 1, box_first_row(b, g), b.z0 - 1};
}

// The interpolated field from the box as a callable (node_update.hpp's advance_position).
struct BoxLatticeVelocity {
  BoxVelocity at;
  double wall_top, wall_bottom;
  RBC_HD_INLINE Vec3 operator()(Vec3 X) const { return interpolate_velocity_at(at, at.g, wall_top, wall_bottom, X); }
};

}  // namespace rbc::ibm
