#pragma once
// Markers binned by their stencil's first node (x and z wrapped into the box, y as is), and
// the bins that can reach a lattice node. Used by the fixed-point scale's contributor bound
// (core/ibm/fixed_point_force.hpp) on both backends and by the GPU's tiled spreading.
//  - a checked marker has -1 <= Y <= ny + 1, so its first row floor(Y - 1.5) is in [-3, ny - 1];
//  - node (x, y, z) is reached from first x and z up to 3 below (wrapped) and first y in
//    bin_row_range (the direct rows and the wall mirror's ghost rows).
#include <cstddef>

#include "core/ibm/marker_stencil.hpp"
#include "core/lbm/grid.hpp"
#include "core/platform.hpp"

namespace rbc::ibm {

constexpr int kBinRowLow = -3;  // lowest first row of a checked marker's stencil

RBC_HD_INLINE std::size_t bin_count(const Grid& g) {
  return static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny - kBinRowLow) * static_cast<std::size_t>(g.nz);
}

RBC_HD_INLINE std::size_t bin_index(const Grid& g, int fx, int fy, int fz) {
  return static_cast<std::size_t>(fx) +
         static_cast<std::size_t>(g.nx) *
             (static_cast<std::size_t>(fy - kBinRowLow) + static_cast<std::size_t>(g.ny - kBinRowLow) * fz);
}

// A marker's bin from its stencil. fy outside [-3, ny - 1] only for a marker the channel check
// rejects; the clamp keeps a device kernel in bounds should one reach it (as mirror_row's).
RBC_HD_INLINE std::size_t stencil_bin(const MarkerStencil& s, const Grid& g) {
  const int fy = s.y.first < kBinRowLow ? kBinRowLow : (s.y.first > g.ny - 1 ? g.ny - 1 : s.y.first);
  return bin_index(g, wrap_periodic(s.x.first, g.nx), fy, wrap_periodic(s.z.first, g.nz));
}

// First rows fy in [lo, hi] include every fy with mirror_row(fy + j) == y for some j in 0..3:
// direct rows fy in [y - 3, y]; bottom ghosts (-1 - y = fy + j) need y <= 2; top ghosts
// (2 ny - 1 - y = fy + j) need y >= ny - 3; mirror_row's clamp acts only for ny <= 2.
RBC_HD_INLINE void bin_row_range(int y, int ny, int& lo, int& hi) {
  lo = y <= 2 ? kBinRowLow : y - 3;
  hi = y >= ny - 3 ? ny - 1 : y;
}

// The bins that can reach one node, per axis: min(4, nx) in x and min(4, nz) in z (first x and
// z up to 3 below, wrapped), and the most first rows of bin_row_range over the rows of the box.
struct NodeReach {
  int cx, rows, cz;
};
RBC_HD_INLINE NodeReach node_reach(const Grid& g) {
  NodeReach r{g.nx < 4 ? g.nx : 4, 0, g.nz < 4 ? g.nz : 4};
  for (int y = 0; y < g.ny; ++y) {
    int lo, hi;
    bin_row_range(y, g.ny, lo, hi);
    r.rows = hi - lo + 1 > r.rows ? hi - lo + 1 : r.rows;
  }
  return r;
}

// A bound on sum over the markers reaching one node of their total weight there, when no bin
// holds more than max_per_bin markers: the node's candidate bins (node_reach), and a marker's
// weight at one node is phi_x phi_y phi_z summed over its rows landing there: phi <= phi_max for a single row (max_weight of the kernel,
// core/ibm/delta_kernel.hpp: 1/2 for the 4-point kernels, 2/3 for Roma's), <= 1 for several
// (sum_j phi = 1), which only happens in y through the wall mirror, or in x, z when n < 4.
RBC_HD_INLINE double reach_bound(long long max_per_bin, const Grid& g, double phi_max) {
  const NodeReach r = node_reach(g);
  const double wx = g.nx < 4 ? 1.0 : phi_max, wz = g.nz < 4 ? 1.0 : phi_max;
  return static_cast<double>(max_per_bin) * static_cast<double>(r.cx * r.rows * r.cz) * (wx * wz);
}

// A bound on the number of entries (stencil rows landing on it, over all markers) that one node
// receives when no bin holds more than max_per_bin markers: the node's candidate bins
// (node_reach), times the rows of one marker that can land on one node: one per axis, except two
// in y through the wall mirror, and several in x, z (y) when n < 4 (wrapped rows; mirror_row's
// clamp). The digit sums of SharedAccumulator::digits16 need it below kDigitTermsMax.
RBC_HD_INLINE long long entry_bound(long long max_per_bin, const Grid& g) {
  const NodeReach r = node_reach(g);
  const int mx = g.nx < 4 ? (4 + g.nx - 1) / g.nx : 1, mz = g.nz < 4 ? (4 + g.nz - 1) / g.nz : 1;
  const int my = g.ny < 4 ? 4 : 2;
  return max_per_bin * static_cast<long long>(r.cx) * r.rows * r.cz * mx * my * mz;
}

}  // namespace rbc::ibm
