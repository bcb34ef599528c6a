#pragma once
// The interior indicator along one lattice column (docs/method/04-viscosity-contrast.md):
// the column line at (x + 1/2, z + 1/2) crosses the membranes at heights y_m with signs s_m
// (core/cells/column_crossing.hpp), sorted by (y, s). The winding number w = sum_{k<=m} s_k is
// positive inside a cell between y_m and y_{m+1}; that interval, clipped at the walls y = 0 and
// y = ny, adds its overlap with each row's cell [y, y + 1] to I there, and I stays at most 1:
//   I(y) <- min(1, I(y) + |[y, y+1] n [y_m, y_{m+1}]|)   for w_m > 0.
// Written once for the reference's loop (reference/interior_indicator.cpp) and the GPU's one
// thread per column (gpu/gpu_indicator.cu); the crossings' sort stays with each backend.
#include <cmath>

#include "core/cells/column_crossing.hpp"
#include "core/platform.hpp"

namespace rbc::cells {

// std::min / std::max semantics (the first argument on ties), so -0.0 and +0.0 go alike everywhere.
RBC_HD_INLINE double min_of(double a, double b) { return b < a ? b : a; }
RBC_HD_INLINE double max_of(double a, double b) { return a < b ? b : a; }

// Columns whose centres c + 1/2 lie in [lo, hi]: c in [first_column(lo), last_column(hi)].
RBC_HD_INLINE int first_column(double lo) {
  using std::ceil;
  return static_cast<int>(ceil(lo - 0.5));
}
RBC_HD_INLINE int last_column(double hi) {
  using std::floor;
  return static_cast<int>(floor(hi - 0.5));
}
RBC_HD_INLINE int wrap_index(int i, int n) { return ((i % n) + n) % n; }  // periodic x and z

// y_of(m), sign_of(m): the n crossings in (y, sign) order; I_at(y): the indicator of row y.
template <class Y, class Sign, class Indicator>
RBC_HD_INLINE void fill_column(int n, const Y& y_of, const Sign& sign_of, int ny, const Indicator& I_at) {
  using std::ceil;
  using std::floor;
  const double ymax = ny;
  int winding = 0;
  for (int m = 0; m + 1 < n; ++m) {
    winding += sign_of(m);
    if (winding <= 0) continue;
    const double lo = max_of(y_of(m), 0.0), hi = min_of(y_of(m + 1), ymax);  // clip at the walls
    if (hi <= lo) continue;
    const int fa = static_cast<int>(floor(lo)), fb = static_cast<int>(ceil(hi)) - 1;
    const int ya = fa > 0 ? fa : 0, yb = fb < ny - 1 ? fb : ny - 1;
    for (int y = ya; y <= yb; ++y) {
      double& I = I_at(y);
      I = min_of(1.0, I + interval_overlap(lo, hi, y));
    }
  }
}

}  // namespace rbc::cells
