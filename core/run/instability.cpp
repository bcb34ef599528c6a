#include "core/run/instability.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace rbc::run {

const char* first_non_finite(double wall_stress, const CellObservables* c) {
  if (!std::isfinite(wall_stress)) return "wall_stress";
  if (!c) return nullptr;
  const std::pair<const char*, double> v[] = {{"mu_sp", c->mu_sp},     {"N1", c->N1},       {"N2", c->N2},
                                              {"taylor_D", c->taylor_D}, {"a_max", c->a_max}, {"theta", c->theta},
                                              {"T1", c->T1},           {"T_iso", c->T_iso}};
  for (const auto& [name, x] : v)
    if (!std::isfinite(x)) return name;
  return nullptr;
}

std::string instability_message(const std::string& what, double t, long long step) {
  std::ostringstream o;
  o << "numerical instability at t = " << t << " (step " << step << "): " << what
    << (what.find(' ') == std::string::npos ? " is not finite" : "")
    << ". The usual cause is a membrane too stiff for the explicit coupling: keep the membrane "
       "stability number K dt/(mu0 h) and the coupling number that `rbcrheo info` prints within the "
       "limits it names, about 46 and 7.7 (1.85 with cells.delta_kernel = \"roma3\"): raise cells.Ca0 or "
       "domain.a0_nodes, lower fluid.Re or fluid.tau0, or coarsen cells.mesh_level; docs/stability.md. "
       "timeseries.csv keeps the rows up to here; no summary.json is written.";
  return o.str();
}

}  // namespace rbc::run
