#pragma once
// Reference loops for the per-cell observables (docs/method/05-cell-observables.md):
// stresslet and particle stress (paper eq. stresslet), equivalent ellipsoid (a_max, D, theta),
// area-weighted mean tensions. Cells are contiguous blocks of nn = ref.topology.num_nodes
// markers, x[c * nn + i], sharing one mesh; per-element arrays are indexed c * ne + e.
// Sums run in a fixed order (element / incidence-list / cell order): results are bitwise
// independent of the number of OpenMP threads (principle 3, docs/decisions.md).
#include <vector>

#include "core/cells/equivalent_ellipsoid.hpp"
#include "core/cells/stresslet.hpp"
#include "core/cells/suspension_summary.hpp"
#include "core/cells/sym3.hpp"
#include "core/run/cell_stages.hpp"
#include "core/membrane/membrane_reference.hpp"
#include "core/vec3.hpp"

namespace rbc::reference {

// A_i = 1/3 of the adjacent current element areas; n_i = normalised sum of the adjacent
// element area vectors (area-weighted mean normal, outward).
void nodal_area_normal(const membrane::MembraneReference& ref, const std::vector<Vec3>& x, std::vector<double>& area,
                       std::vector<Vec3>& normal);

// Stresslet of every cell, S_c = sum_i stresslet_integrand(x_i - x_c, q_i, v_i, n_i, A_i, mu0, lambda),
// x_c = node mean (reference::cell_centroid). q = force per area exerted by the membrane on the
// fluid (MembraneMechanics::nodal_load), v = node velocities. Units: [q][length]^3. y, if given:
// the points where the load acts (the retracted coupling points, core/ibm/coupling_point.hpp), so
// that the load's arm is y_i - x_c; n, A and the contrast term stay on the membrane x.
void cell_stresslets(const membrane::MembraneReference& ref, const std::vector<Vec3>& x,
                     const std::vector<Vec3>& q_on_fluid, const std::vector<Vec3>& v, double mu0, double lambda,
                     std::vector<cells::Sym3>& S, const std::vector<Vec3>* y = nullptr);

// Equivalent ellipsoid of every cell (exact polyhedral volume moments about the node mean).
cells::VolumeMoments cell_volume_moments(const membrane::TriMesh& mesh, const Vec3* x, Vec3 origin);
std::vector<cells::EquivalentEllipsoid> cell_shapes(const membrane::TriMesh& mesh, const std::vector<Vec3>& x);

// Current element areas, index c * ne + e.
void element_areas(const membrane::TriMesh& mesh, const std::vector<Vec3>& x, std::vector<double>& area);

// Area-weighted means over each cell's elements (cells::CellTensions).
std::vector<cells::CellTensions> cell_mean_tensions(int num_elements, const std::vector<double>& T1,
                                                    const std::vector<double>& T_iso,
                                                    const std::vector<double>& element_area);

// The timeseries.csv observables of all cells from their state (shared by both backends, so the
// summary arithmetic is written once): X node positions and F nodal forces on the fluid
// (lattice units), v node velocities, T1 and T_iso per element [Gs]. mu_sp, N1, N2 from the
// particle stress of all cells in the box volume V; D, a_max [a0], theta, T1, T_iso are means
// over the cells in cell order (one cell: that cell's values): cells::combine_cells. Y: where F
// acts, if not at X (cell_stresslets' y).
run::CellObservables summarize_cells(const membrane::MembraneReference& ref, const std::vector<Vec3>& X,
                                     const std::vector<Vec3>& F, const std::vector<Vec3>& v,
                                     const std::vector<double>& T1, const std::vector<double>& T_iso,
                                     const cells::ObservableScales& k, const std::vector<Vec3>* Y = nullptr);

}  // namespace rbc::reference
