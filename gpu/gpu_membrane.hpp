#pragma once
// CUDA membrane mechanics for ncells cells sharing one reference mesh (host header: no CUDA types).
// Positions of cell c, node i are x[c * num_nodes + i] [a0]; forces [Gs a0].
//
// Same stages as reference/membrane_forces.hpp, calling the same core/membrane functions:
// (1) one thread per (cell, element) / (cell, edge) stores that item's nodal contributions;
// (2) one thread per (cell, node) gathers them in the fixed CSR order of the node's incidence
// lists (elastic, then bending, then penalty); membrane_node_forces fuses (1) into (2) by
// recomputing each contribution at its incidence. Per-cell sums (centroid, volume, dV/ds) run
// in one block per cell in the order of core/lane_sum.hpp. No atomics: verification build =
// reference to 0 ULP.
#include <memory>
#include <vector>

#include "core/membrane/membrane_parameters.hpp"
#include "core/membrane/membrane_reference.hpp"
#include "core/membrane/volume_projection.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu {

class GpuMembrane {
 public:
  // Uploads the topology and reference data once. Throws if no CUDA device is usable.
  GpuMembrane(membrane::MembraneReference reference, membrane::MembraneParameters params);
  ~GpuMembrane();
  GpuMembrane(GpuMembrane&&) noexcept;
  GpuMembrane& operator=(GpuMembrane&&) noexcept;
  GpuMembrane(const GpuMembrane&) = delete;
  GpuMembrane& operator=(const GpuMembrane&) = delete;

  const membrane::MembraneReference& reference() const;
  const membrane::MembraneParameters& parameters() const;
  int num_nodes() const;
  int num_elements() const;
  int num_edges() const;

  // ---- device pointers (coupled solver): d_x, d_f hold ncells * num_nodes() Vec3, d_f != d_x.
  // Kernels run on the default stream; the calls return without synchronising.
  // f = elastic (+ bending if kb != 0) (+ volume penalty if kV != 0): the stage selection of
  // reference::MembraneMechanics::membrane_forces. Fills the per-element arrays below.
  void membrane_forces(const Vec3* d_x, int ncells, Vec3* d_f);
  // The same f in one pass over the nodes (each item's contribution recomputed at its
  // incidences, same bits), without the per-element arrays: the coupled step's call.
  void membrane_node_forces(const Vec3* d_x, int ncells, Vec3* d_f);
  // The same from lattice-unit positions: F = F_scale f(x_scale X), the two scalings fused into the
  // kernels' loads and store (the reference's products, so the same bits; no x or f array).
  void membrane_node_forces(const Vec3* d_X, double x_scale, int ncells, double F_scale, Vec3* d_F);
  // The per-element (and per-edge, kb != 0) arrays below at x, without the forces.
  void element_diagnostics(const Vec3* d_x, int ncells);
  void elastic_forces(const Vec3* d_x, int ncells, Vec3* d_f);
  void bending_forces(const Vec3* d_x, int ncells, Vec3* d_f);  // modulus params.kb_discrete()
  // Newton projection of every cell to ref.volume0 (reference::restore_volume, max 20 steps).
  void restore_volumes(Vec3* d_x, int ncells, double rel_tol = membrane::kVolumeTolerance);

  // Per element (index c * num_elements() + e), valid after elastic_forces / membrane_forces until
  // the next call with another ncells. Device memory.
  const double* d_lambda1() const;
  const double* d_lambda2() const;
  const double* d_T1() const;
  const double* d_T2() const;
  // Per edge (index c * num_edges() + k), valid after bending_forces / membrane_forces with kb != 0.
  const double* d_theta() const;

  // ---- host vectors (tests, tools): upload, the device call above, download.
  void membrane_forces(const std::vector<Vec3>& x, std::vector<Vec3>& f);
  void elastic_forces(const std::vector<Vec3>& x, std::vector<Vec3>& f);
  void bending_forces(const std::vector<Vec3>& x, std::vector<Vec3>& f);
  void restore_volumes(std::vector<Vec3>& x, double rel_tol = membrane::kVolumeTolerance);
  std::vector<double> lambda1() const;
  std::vector<double> lambda2() const;
  std::vector<double> T1() const;
  std::vector<double> T2() const;
  std::vector<double> theta() const;
  // Newton steps each cell took in the last restore_volumes (reference VolumeRestoreResult::iterations).
  std::vector<int> restore_iterations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbc::gpu
