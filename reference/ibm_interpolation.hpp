#pragma once
// Reference (OpenMP) IBM interpolation: v(X_m) = sum_n D(x_n - X_m) u(x_n) for every marker
// (paper eq. delta_f; point function core/ibm/interpolate_velocity.hpp). One marker per
// iteration, no shared writes: bitwise independent of the thread count.
#include <cstddef>
#include <vector>

#include "core/ibm/delta_kernel.hpp"
#include "core/ibm/marker_check.hpp"
#include "core/lbm/fluid_solver.hpp"
#include "core/vec3.hpp"

namespace rbc::reference {

// Marker check shared with the GPU backend (core/ibm/marker_check.hpp).
using ibm::check_markers_in_channel;

// u: velocity field SoA, u.size() == 3 * g.nodes(). v is resized to X.size().
void interpolate_velocities(const std::vector<double>& u, const Grid& g, const WallSpeeds& walls,
                            const std::vector<Vec3>& X, std::vector<Vec3>& v,
                            ibm::DeltaKernel kernel = ibm::DeltaKernel::cosine4);
// Same, on a raw field of 3 * g.nodes() doubles (reads nothing else; used by the tests).
void interpolate_velocities(const double* u, const Grid& g, const WallSpeeds& walls,
                            const std::vector<Vec3>& X, std::vector<Vec3>& v,
                            ibm::DeltaKernel kernel = ibm::DeltaKernel::cosine4);

}  // namespace rbc::reference
