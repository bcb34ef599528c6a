#pragma once
// The columns of timeseries.csv (docs/run-directory.md): t, gamma_dot, wall_stress, then with
// cells the observables of core/run/cell_stages.hpp, then with output.stresslet_split mu_sp's
// two terms (paper eq. stresslet): the membranes' load and the viscosity contrast's, mu_sp minus it.
#include <ostream>

#include "core/run/cell_stages.hpp"

namespace rbc::run {

inline const char* timeseries_header(bool cells, bool split = false) {
  if (!cells) return "t,gamma_dot,wall_stress\n";
  return split ? "t,gamma_dot,wall_stress,mu_sp,N1,N2,taylor_D,a_max,theta,T1,T_iso,mu_sp_membrane,mu_sp_contrast\n"
               : "t,gamma_dot,wall_stress,mu_sp,N1,N2,taylor_D,a_max,theta,T1,T_iso\n";
}

// membrane_mu_sp: with output.stresslet_split, CellStages::membrane_mu_sp of the row's state.
inline void write_timeseries_row(std::ostream& ts, double t, double gamma_dot, double wall_stress,
                                 const CellObservables* c, const double* membrane_mu_sp = nullptr) {
  ts << t << "," << gamma_dot << "," << wall_stress;
  if (c)
    ts << "," << c->mu_sp << "," << c->N1 << "," << c->N2 << "," << c->taylor_D << "," << c->a_max << ","
       << c->theta << "," << c->T1 << "," << c->T_iso;
  if (c && membrane_mu_sp) ts << "," << *membrane_mu_sp << "," << c->mu_sp - *membrane_mu_sp;
  ts << "\n";
}

}  // namespace rbc::run
