#pragma once
// The columns of timeseries.csv (docs/run-directory.md): t, gamma_dot, wall_stress, then with
// cells the observables of core/run/cell_stages.hpp.
#include <ostream>

#include "core/run/cell_stages.hpp"

namespace rbc::run {

inline const char* timeseries_header(bool cells) {
  return cells ? "t,gamma_dot,wall_stress,mu_sp,N1,N2,taylor_D,a_max,theta,T1,T_iso\n" : "t,gamma_dot,wall_stress\n";
}

inline void write_timeseries_row(std::ostream& ts, double t, double gamma_dot, double wall_stress,
                                 const CellObservables* c) {
  ts << t << "," << gamma_dot << "," << wall_stress;
  if (c)
    ts << "," << c->mu_sp << "," << c->N1 << "," << c->N2 << "," << c->taylor_D << "," << c->a_max << ","
       << c->theta << "," << c->T1 << "," << c->T_iso;
  ts << "\n";
}

}  // namespace rbc::run
