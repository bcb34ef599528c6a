// Reference loops for the per-cell observables; the pointwise formulas are in core/cells/.
#include "reference/cell_observables.hpp"

#include <stdexcept>

#include "core/cells/inertia.hpp"
#include "core/cells/observable_sums.hpp"
#include "core/lane_sum.hpp"
#include "core/membrane/volume_constraint.hpp"
#include "reference/membrane_volume.hpp"

namespace rbc::reference {

using cells::Sym3;
using membrane::Tri;

namespace {
int count_cells(std::size_t size, int per_cell, const char* what) {
  if (per_cell <= 0 || size % per_cell != 0) throw std::invalid_argument(what);
  return static_cast<int>(size / per_cell);
}
}  // namespace

void nodal_area_normal(const membrane::MembraneReference& ref, const std::vector<Vec3>& x, std::vector<double>& area,
                       std::vector<Vec3>& normal) {
  const int nn = ref.topology.num_nodes, ne = ref.topology.num_elements;
  const int nc = count_cells(x.size(), nn, "cell observables: x.size() is not a multiple of the nodes");
  std::vector<Vec3> av(static_cast<size_t>(nc) * ne);  // element area vectors (x1-x0)x(x2-x0)/2
#pragma omp parallel for schedule(static)
  for (long g = 0; g < static_cast<long>(av.size()); ++g) {
    const Tri& t = ref.mesh.elements[g % ne];
    const Vec3* xc = x.data() + (g / ne) * nn;
    av[g] = cells::element_area_vector(xc[t.v[0]], xc[t.v[1]], xc[t.v[2]]);
  }
  const membrane::Csr& ie = ref.topology.node_elements;
  area.assign(static_cast<size_t>(nc) * nn, 0.0);
  normal.assign(area.size(), Vec3{});
#pragma omp parallel for schedule(static)
  for (long g = 0; g < static_cast<long>(area.size()); ++g) {
    const long c = g / nn;
    const int i = static_cast<int>(g % nn);
    cells::NodalAreaNormal an;
    for (int j = ie.offset[i]; j < ie.offset[i + 1]; ++j) an.add(av[c * ne + ie.entry[j] / 3]);
    area[g] = an.area();
    normal[g] = an.normal();
  }
}

void cell_stresslets(const membrane::MembraneReference& ref, const std::vector<Vec3>& x,
                     const std::vector<Vec3>& q_on_fluid, const std::vector<Vec3>& v, double mu0, double lambda,
                     std::vector<Sym3>& S, const std::vector<Vec3>* y) {
  const int nn = ref.topology.num_nodes;
  const int nc = count_cells(x.size(), nn, "cell observables: x.size() is not a multiple of the nodes");
  if (q_on_fluid.size() != x.size() || v.size() != x.size())
    throw std::invalid_argument("cell_stresslets: q and v must have one entry per node");
  if (y && y->size() != x.size()) throw std::invalid_argument("cell_stresslets: y must have one entry per node");
  const std::vector<Vec3>& at = y ? *y : x;  // where the load acts
  std::vector<double> A;
  std::vector<Vec3> n;
  nodal_area_normal(ref, x, A, n);
  S.assign(nc, Sym3{});
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nc; ++c) {
    const size_t o = static_cast<size_t>(c) * nn;
    const Vec3 xc = cell_centroid(x.data() + o, nn);
    S[c] = lane_sum<Sym3>(nn, [&](int i) {  // core/lane_sum.hpp order
      return cells::stresslet_integrand(at[o + i] - xc, q_on_fluid[o + i], v[o + i], n[o + i], A[o + i], mu0, lambda);
    });
  }
}

cells::VolumeMoments cell_volume_moments(const membrane::TriMesh& mesh, const Vec3* x, Vec3 origin) {
  return lane_sum<cells::VolumeMoments>(mesh.num_elements(), [&](int e) {
    const Tri& t = mesh.elements[e];
    return cells::tetra_moments(origin, x[t.v[0]], x[t.v[1]], x[t.v[2]]);
  });
}

std::vector<cells::EquivalentEllipsoid> cell_shapes(const membrane::TriMesh& mesh, const std::vector<Vec3>& x) {
  const int nn = mesh.num_nodes();
  const int nc = count_cells(x.size(), nn, "cell_shapes: x.size() is not a multiple of the nodes");
  std::vector<cells::EquivalentEllipsoid> e(nc);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nc; ++c) {
    const Vec3* xc = x.data() + static_cast<size_t>(c) * nn;
    const Vec3 o = cell_centroid(xc, nn);
    e[c] = cells::equivalent_ellipsoid(cell_volume_moments(mesh, xc, o), o);
  }
  return e;
}

void element_areas(const membrane::TriMesh& mesh, const std::vector<Vec3>& x, std::vector<double>& area) {
  const int nn = mesh.num_nodes(), ne = mesh.num_elements();
  const int nc = count_cells(x.size(), nn, "element_areas: x.size() is not a multiple of the nodes");
  area.resize(static_cast<size_t>(nc) * ne);
#pragma omp parallel for schedule(static)
  for (long g = 0; g < static_cast<long>(area.size()); ++g) {
    const Tri& t = mesh.elements[g % ne];
    const Vec3* xc = x.data() + (g / ne) * nn;
    area[g] = membrane::element_area(xc[t.v[0]], xc[t.v[1]], xc[t.v[2]]);
  }
}

std::vector<cells::CellTensions> cell_mean_tensions(int num_elements, const std::vector<double>& T1,
                                             const std::vector<double>& T_iso,
                                             const std::vector<double>& element_area) {
  const int nc = count_cells(element_area.size(), num_elements, "cell_mean_tensions: sizes do not match");
  if (T1.size() != element_area.size() || T_iso.size() != element_area.size())
    throw std::invalid_argument("cell_mean_tensions: T1, T_iso and areas must have one entry per element");
  std::vector<cells::CellTensions> out(nc);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nc; ++c) {
    const size_t o = static_cast<size_t>(c) * num_elements;
    const cells::TensionSums t = lane_sum<cells::TensionSums>(num_elements, [&](int e) {
      return cells::tension_term(element_area[o + e], T1[o + e], T_iso[o + e]);
    });
    out[c] = {t.mean_T1(), t.mean_T_iso()};
  }
  return out;
}

run::CellObservables summarize_cells(const membrane::MembraneReference& ref, const std::vector<Vec3>& X,
                                     const std::vector<Vec3>& F, const std::vector<Vec3>& v,
                                     const std::vector<double>& T1, const std::vector<double>& T_iso,
                                     const cells::ObservableScales& k, const std::vector<Vec3>* Y) {
  std::vector<Vec3> q(F.size()), n;
  std::vector<double> area;
  nodal_area_normal(ref, X, area, n);
  for (std::size_t i = 0; i < F.size(); ++i) q[i] = (1.0 / area[i]) * F[i];  // load per area
  std::vector<Sym3> S;
  cell_stresslets(ref, X, q, v, k.mu0, k.lambda, S, Y);
  const auto shapes = cell_shapes(ref.mesh, X);
  std::vector<double> Ae;
  element_areas(ref.mesh, X, Ae);
  const auto T = cell_mean_tensions(ref.topology.num_elements, T1, T_iso, Ae);
  return cells::combine_cells(S, shapes, T, k);
}

}  // namespace rbc::reference
