#include "reference/membrane_volume.hpp"

#include <cmath>

#include "core/lane_sum.hpp"
#include "core/membrane/cell_centroid.hpp"
#include "core/membrane/volume_constraint.hpp"
#include "core/membrane/volume_projection.hpp"

namespace rbc::reference {

using membrane::Tri;

Vec3 cell_centroid(const Vec3* x, int nn) { return membrane::cell_centroid(x, nn); }  // shared with the GPU

double cell_volume(const membrane::TriMesh& mesh, const Vec3* x) {
  const int ne = mesh.num_elements();
  const Vec3 o = cell_centroid(x, mesh.num_nodes());
  std::vector<double> v(ne);
#pragma omp parallel for schedule(static)
  for (int e = 0; e < ne; ++e) {
    const Tri& t = mesh.elements[e];
    v[e] = membrane::element_volume(o, x[t.v[0]], x[t.v[1]], x[t.v[2]]);
  }
  return lane_sum<double>(ne, [&v](int e) { return v[e]; });  // core/lane_sum.hpp order
}

double cell_area(const membrane::TriMesh& mesh, const Vec3* x) {
  const int ne = mesh.num_elements();
  std::vector<double> a(ne);
#pragma omp parallel for schedule(static)
  for (int e = 0; e < ne; ++e) {
    const Tri& t = mesh.elements[e];
    a[e] = membrane::element_area(x[t.v[0]], x[t.v[1]], x[t.v[2]]);
  }
  return lane_sum<double>(ne, [&a](int e) { return a[e]; });
}

void cell_volume_gradient(const membrane::MembraneReference& ref, const Vec3* x, std::vector<Vec3>& g) {
  const int ne = ref.topology.num_elements, nn = ref.topology.num_nodes;
  const Vec3 o = cell_centroid(x, nn);
  std::vector<Vec3> ge(3 * static_cast<size_t>(ne));
#pragma omp parallel for schedule(static)
  for (int e = 0; e < ne; ++e) {
    const Tri& t = ref.mesh.elements[e];
    membrane::element_volume_gradient(o, x[t.v[0]], x[t.v[1]], x[t.v[2]], &ge[3 * static_cast<size_t>(e)]);
  }
  const membrane::Csr& ie = ref.topology.node_elements;
  g.assign(nn, Vec3{});
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nn; ++i) {
    Vec3 s{};
    for (int j = ie.offset[i]; j < ie.offset[i + 1]; ++j) s += ge[ie.entry[j]];
    g[i] = s;
  }
}

VolumeRestoreResult restore_volume(const membrane::MembraneReference& ref, Vec3* x, double V0, double rel_tol,
                                   int max_iter) {
  const int nn = ref.topology.num_nodes;
  VolumeRestoreResult r;
  double V = cell_volume(ref.mesh, x);
  r.relative_error_before = V / V0 - 1.0;
  std::vector<Vec3> d, g;  // fixed direction d = dV/dx at the start; g = dV/dx at x + s d
  std::vector<Vec3> x_start;
  double s = 0.0;
  while (membrane::volume_projection_continues(V, V0, rel_tol, r.iterations, max_iter)) {
    if (r.iterations == 0) {  // only a cell that iterates needs them; at s = 0, g = d
      cell_volume_gradient(ref, x, d);
      x_start.assign(x, x + nn);
    } else {
      cell_volume_gradient(ref, x, g);
    }
    const std::vector<Vec3>& gs = r.iterations == 0 ? d : g;
    const double dVds = lane_sum<double>(nn, [&](int i) { return dot(gs[i], d[i]); });
    s = membrane::volume_newton_step(s, V, V0, dVds);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < nn; ++i) x[i] = x_start[i] + s * d[i];
    V = cell_volume(ref.mesh, x);
    ++r.iterations;
  }
  r.relative_error_after = V / V0 - 1.0;
  return r;
}

void restore_volumes(const membrane::MembraneReference& ref, std::vector<Vec3>& x, double rel_tol) {
  const int nn = ref.topology.num_nodes;
  const size_t ncells = x.size() / nn;
  for (size_t c = 0; c < ncells; ++c) restore_volume(ref, x.data() + c * nn, ref.volume0, rel_tol);
}

}  // namespace rbc::reference
