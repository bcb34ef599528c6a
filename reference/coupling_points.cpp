#include "reference/coupling_points.hpp"

#include <stdexcept>

#include "core/ibm/coupling_point.hpp"
#include "reference/cell_observables.hpp"

namespace rbc::reference {

void coupling_points(const membrane::MembraneReference& ref, const std::vector<Vec3>& X, double r_d,
                     std::vector<Vec3>& Y) {
  std::vector<double> area;
  std::vector<Vec3> n;
  nodal_area_normal(ref, X, area, n);
  Y.resize(X.size());
  const long M = static_cast<long>(X.size());
#pragma omp parallel for schedule(static)
  for (long m = 0; m < M; ++m) Y[m] = ibm::coupling_point(X[m], n[m], r_d);
}

void move_with_coupling_points(const std::vector<Vec3>& Y0, const std::vector<Vec3>& Y1, std::vector<Vec3>& X) {
  if (Y0.size() != X.size() || Y1.size() != X.size()) throw std::invalid_argument("coupling points: size != nodes");
  const long M = static_cast<long>(X.size());
#pragma omp parallel for schedule(static)
  for (long m = 0; m < M; ++m) X[m] = ibm::moved_with(X[m], Y0[m], Y1[m]);
}

}  // namespace rbc::reference
