#pragma once
// Reference (OpenMP) marker update dX/dt = v(X) on the frozen velocity field of this step,
// explicit Euler or classical RK4 (core/ibm/node_update.hpp). One marker per iteration:
// bitwise independent of the thread count. Positions stay unwrapped in x and z (the
// periodic wrap happens only inside the stencil), so a membrane is never torn by the seam.
#include <vector>

#include "core/ibm/delta_kernel.hpp"
#include "core/ibm/node_update.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/vec3.hpp"

namespace rbc::reference {

using ibm::NodeIntegrator;

// X <- X + dt v (Euler) or the RK4 update, v interpolated from u (SoA, 3 * g.nodes()) with
// the wall ghost rule at `walls`. Throws as check_markers_in_channel (ibm_interpolation.hpp).
void advance_markers(const std::vector<double>& u, const Grid& g, const WallSpeeds& walls,
                     NodeIntegrator integrator, double dt, std::vector<Vec3>& X,
                     ibm::DeltaKernel kernel = ibm::DeltaKernel::cosine4);

}  // namespace rbc::reference
