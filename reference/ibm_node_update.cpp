#include "reference/ibm_node_update.hpp"

#include <stdexcept>

#include "core/ibm/interpolate_velocity.hpp"
#include "reference/ibm_interpolation.hpp"

namespace rbc::reference {

void advance_markers(const std::vector<double>& u, const Grid& g, const WallSpeeds& walls,
                     NodeIntegrator integrator, double dt, std::vector<Vec3>& X, ibm::DeltaKernel kernel) {
  if (u.size() != 3 * g.nodes()) throw std::invalid_argument("velocity field size != 3*nodes");
  check_markers_in_channel(g, X);
  const ibm::LatticeVelocity v{u.data(), g, walls.top, walls.bottom, kernel};
  const long M = static_cast<long>(X.size());
#pragma omp parallel for schedule(static)
  for (long m = 0; m < M; ++m) X[m] = ibm::advance_position(X[m], dt, integrator, v);
}

}  // namespace rbc::reference
