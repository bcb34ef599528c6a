#include "reference/ibm_interpolation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/ibm/interpolate_velocity.hpp"

namespace rbc::reference {

void interpolate_velocities(const double* u, const Grid& g, const WallSpeeds& walls,
                            const std::vector<Vec3>& X, std::vector<Vec3>& v, ibm::DeltaKernel kernel) {
  check_markers_in_channel(g, X);
  v.resize(X.size());
  const long M = static_cast<long>(X.size());
#pragma omp parallel for schedule(static)
  for (long m = 0; m < M; ++m) v[m] = ibm::interpolate_velocity(u, g, walls.top, walls.bottom, X[m], kernel);
}

void interpolate_velocities(const std::vector<double>& u, const Grid& g, const WallSpeeds& walls,
                            const std::vector<Vec3>& X, std::vector<Vec3>& v, ibm::DeltaKernel kernel) {
  if (u.size() != 3 * g.nodes()) throw std::invalid_argument("velocity field size != 3*nodes");
  interpolate_velocities(u.data(), g, walls, X, v, kernel);
}

}  // namespace rbc::reference
