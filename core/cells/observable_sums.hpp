#pragma once
// Pointwise pieces and fixed-order accumulators of the cell observables (reference/
// cell_observables.cpp and gpu/gpu_observables.cu call these; docs/method/05-cell-observables.md).
// The nodal accumulator is fed its terms in the CSR incidence order; the per-cell sums use the
// order of core/lane_sum.hpp. Both backends add the same terms in the same order. Host and device.
#include "core/platform.hpp"
#include "core/vec3.hpp"

namespace rbc::cells {

// Area vector (x1 - x0) x (x2 - x0) / 2 of a triangle (outward for the mesh orientation).
RBC_HD_INLINE Vec3 element_area_vector(Vec3 x0, Vec3 x1, Vec3 x2) { return 0.5 * cross(x1 - x0, x2 - x0); }

// Nodal area and normal from the area vectors a of the node's incident elements:
// A_i = (1/3) sum |a|, n_i = sum a / |sum a| (area-weighted mean normal, outward).
struct NodalAreaNormal {
  double s = 0.0;  // sum |a|
  Vec3 m;          // sum a
  RBC_HD_INLINE void add(Vec3 a) {
    s += norm(a);
    m += a;
  }
  RBC_HD_INLINE double area() const { return s / 3.0; }
  RBC_HD_INLINE Vec3 normal() const { return (1.0 / norm(m)) * m; }
};

// Isotropic tension (T1 + T2)/2 of an element (paper sec. III.E).
RBC_HD_INLINE double isotropic_tension(double T1, double T2) { return 0.5 * (T1 + T2); }

// Area-weighted means over a cell's elements: sum_e A_e T_e / sum_e A_e for T1 and T_iso.
// One element's term is tension_term(A_e, T1_e, T_iso_e); terms add componentwise (the cell's
// sum is in the order of core/lane_sum.hpp).
struct TensionSums {
  double a = 0.0, t1 = 0.0, ti = 0.0;
  RBC_HD_INLINE double mean_T1() const { return t1 / a; }
  RBC_HD_INLINE double mean_T_iso() const { return ti / a; }
};

RBC_HD_INLINE TensionSums tension_term(double area, double T1, double T_iso) {
  return {area, area * T1, area * T_iso};
}

RBC_HD_INLINE TensionSums operator+(const TensionSums& p, const TensionSums& q) {
  return {p.a + q.a, p.t1 + q.t1, p.ti + q.ti};
}

}  // namespace rbc::cells
