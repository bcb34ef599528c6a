#pragma once
// Per-cell area and volume bookkeeping and the volume constraint (Freund 2007, Phys. Fluids 19,
// 023301: the cell volume drifts by accumulated time-integration error and is restored).
// Projection used here: all nodes move along the volume gradient, x_i <- x_i + s dV/dx_i (the
// smallest correction, in the least-squares sense, that changes V; dV/dx_i is 1/3 of the
// area-weighted nodal normal), and s solves the cubic V(s) = V0 by Newton's method.
#include <vector>

#include "core/membrane/membrane_reference.hpp"
#include "core/membrane/tri_mesh.hpp"
#include "core/membrane/volume_projection.hpp"
#include "core/vec3.hpp"

namespace rbc::reference {

// Arithmetic mean of the nn nodes of one cell (fixed-order sum).
Vec3 cell_centroid(const Vec3* x, int nn);
// Enclosed volume [a0^3] and area [a0^2] of one cell with nodes x and the triangles of `mesh`.
double cell_volume(const membrane::TriMesh& mesh, const Vec3* x);
double cell_area(const membrane::TriMesh& mesh, const Vec3* x);

// dV/dx_i of one cell, gathered per node in the fixed incidence order.
void cell_volume_gradient(const membrane::MembraneReference& ref, const Vec3* x, std::vector<Vec3>& g);

struct VolumeRestoreResult {
  int iterations = 0;
  double relative_error_before = 0, relative_error_after = 0;
};

// Restore the volume of one cell to V0 to |V/V0 - 1| <= rel_tol (or max_iter Newton steps).
VolumeRestoreResult restore_volume(const membrane::MembraneReference& ref, Vec3* x, double V0,
                                   double rel_tol = membrane::kVolumeTolerance,
                                   int max_iter = membrane::kVolumeMaxNewton);
// All cells of x (ncells * nn nodes) to the reference volume ref.volume0.
void restore_volumes(const membrane::MembraneReference& ref, std::vector<Vec3>& x,
                     double rel_tol = membrane::kVolumeTolerance);

}  // namespace rbc::reference
