#pragma once
// CUDA cell observables for ncells cells sharing one reference mesh (host header: no CUDA types).
// Node arrays are indexed c * nn + i (nn = ref.topology.num_nodes), element arrays c * ne + e.
//
// The loops of reference/cell_observables.cpp, calling the same core/cells and core/membrane
// functions in the same order: per-(cell, node) nodal area and normal in the CSR incidence order,
// per-(cell, element) areas, and per-cell sums (centroid, stresslet, volume moments, tension sums)
// in one block per cell whose thread 0 adds the terms in the reference's order (no tree, no
// atomics). Only the per-cell results come back to the host, where the O(ncells) tail is the
// reference's own code: cells::equivalent_ellipsoid per cell and cells::combine_cells.
// Verification build: bit-for-bit reference::summarize_cells.
#include <memory>
#include <vector>

#include "core/cells/equivalent_ellipsoid.hpp"
#include "core/cells/inertia.hpp"
#include "core/cells/suspension_summary.hpp"
#include "core/cells/sym3.hpp"
#include "core/membrane/membrane_reference.hpp"
#include "core/run/cell_stages.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu {

class GpuObservables {
 public:
  // Uploads the triangles and the node -> element incidence lists (CSR) once. Throws if no CUDA
  // device is usable or the reference is inconsistent.
  explicit GpuObservables(const membrane::MembraneReference& ref);
  ~GpuObservables();
  GpuObservables(GpuObservables&&) noexcept;
  GpuObservables& operator=(GpuObservables&&) noexcept;
  GpuObservables(const GpuObservables&) = delete;
  GpuObservables& operator=(const GpuObservables&) = delete;

  int num_nodes() const;
  int num_elements() const;

  // reference::summarize_cells(ref, X, F, v, T1, T_iso, k) with T_iso = (T1 + T2)/2 per element,
  // from device memory: d_X node positions, d_F nodal forces on the fluid [lattice], d_v node
  // velocities (ncells * nn each), d_T1, d_T2 principal tensions (ncells * ne each). Runs on the
  // default stream, downloads the ncells per-cell results (synchronising) and combines them on the
  // host (cells::combine_cells).
  // d_Y, if not null: where the forces act (reference::summarize_cells's Y, the coupling points).
  run::CellObservables summarize(const Vec3* d_X, const Vec3* d_F, const Vec3* d_v, const double* d_T1,
                                 const double* d_T2, int ncells, const cells::ObservableScales& k,
                                 const Vec3* d_Y = nullptr);

  // ---- stages on host vectors (tests): upload, device computation, download. Same arguments and
  // results as the reference functions of the same name.
  void nodal_area_normal(const std::vector<Vec3>& x, std::vector<double>& area, std::vector<Vec3>& normal);
  void cell_stresslets(const std::vector<Vec3>& x, const std::vector<Vec3>& q, const std::vector<Vec3>& v,
                       double mu0, double lambda, std::vector<cells::Sym3>& S);
  // Volume moments of each cell about its centroid (reference::cell_volume_moments(mesh, x_c,
  // cell_centroid(x_c, nn))).
  std::vector<cells::VolumeMoments> cell_volume_moments(const std::vector<Vec3>& x);
  // reference::cell_shapes: device moments, cells::equivalent_ellipsoid on the host.
  std::vector<cells::EquivalentEllipsoid> cell_shapes(const std::vector<Vec3>& x);
  void element_areas(const std::vector<Vec3>& x, std::vector<double>& area);
  std::vector<cells::CellTensions> cell_mean_tensions(const std::vector<double>& T1,
                                                          const std::vector<double>& T_iso,
                                                          const std::vector<double>& area);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbc::gpu
