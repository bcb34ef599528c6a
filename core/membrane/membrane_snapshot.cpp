#include "core/membrane/membrane_snapshot.hpp"

#include <stdexcept>
#include <utility>

#include "core/cells/observable_sums.hpp"
#include "core/membrane/neo_hookean.hpp"
#include "core/membrane/skalak.hpp"
#include "core/membrane/triangle_element.hpp"
#include "core/membrane/volume_constraint.hpp"

namespace rbc::membrane {

namespace {

// One pass over (cell, element) calling the element of the force pass (triangle_element): no
// sums, so the values do not depend on the number of threads.
template <class Law>
void element_pass(const Law& law, const MembraneReference& ref, double a0, MembraneSnapshot& s) {
  const int ne = s.elements_per_cell, nn = s.nodes_per_cell;
  const long total = static_cast<long>(s.num_cells()) * ne;
  const double k = 1.0 / a0;
#pragma omp parallel for schedule(static)
  for (long g = 0; g < total; ++g) {
    const Tri& t = ref.mesh.elements[g % ne];
    const Vec3* xc = s.X.data() + (g / ne) * nn;
    const Vec3 x0 = k * xc[t.v[0]], x1 = k * xc[t.v[1]], x2 = k * xc[t.v[2]];  // [a0]
    const TriangleReference& r = ref.elements[g % ne];
    const TriangleResult e = triangle_element(law, x0, x1, x2, r);
    s.J_s[g] = element_area(x0, x1, x2) / r.A0;
    s.T1[g] = e.T1;
    s.T_iso[g] = cells::isotropic_tension(e.T1, e.T2);
  }
}

}  // namespace

MembraneSnapshot make_membrane_snapshot(const MembraneReference& ref, const MembraneParameters& p, double a0,
                                        std::vector<Vec3> X, std::vector<Vec3> v) {
  MembraneSnapshot s;
  s.nodes_per_cell = ref.topology.num_nodes;
  s.elements_per_cell = ref.topology.num_elements;
  if (s.nodes_per_cell <= 0 || X.size() % s.nodes_per_cell != 0 || v.size() != X.size())
    throw std::invalid_argument("membrane snapshot: positions and velocities must hold whole cells");
  s.X = std::move(X);
  s.v = std::move(v);
  const std::size_t n = static_cast<std::size_t>(s.num_cells()) * s.elements_per_cell;
  s.J_s.resize(n);
  s.T1.resize(n);
  s.T_iso.resize(n);
  if (p.law == ElasticLaw::Skalak)
    element_pass(SkalakLaw{p.C}, ref, a0, s);
  else
    element_pass(NeoHookeanLaw{}, ref, a0, s);
  return s;
}

}  // namespace rbc::membrane
