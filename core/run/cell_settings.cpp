#include "core/run/cell_settings.hpp"

#include <stdexcept>

namespace rbc::run {

ibm::NodeIntegrator node_integrator_of(const std::string& key) {
  if (key == "rk4") return ibm::NodeIntegrator::rk4;
  if (key == "euler") return ibm::NodeIntegrator::euler;
  throw std::invalid_argument("cells.integrator = \"" + key + "\": allowed \"rk4\", \"euler\"");
}

CellSettings cell_settings(const scene::Scene& s, const LatticeUnits& u) {
  return {u.grid,
          static_cast<double>(u.a0),
          u.Gs,
          u.mu0,
          u.gamma_dot0,
          s.lambda,
          u.tau0,
          s.indicator_bound,
          s.volume_constraint,
          node_integrator_of(s.integrator),
          ibm::wall_spreading_of(s.wall_spreading),
          ibm::delta_kernel_of(s.delta_kernel),
          s.retraction};
}

}  // namespace rbc::run
