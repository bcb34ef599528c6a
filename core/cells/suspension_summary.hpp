#pragma once
// The suspension's observables from per-cell results (docs/method/05-cell-observables.md), the
// host tail that both backends share: the particle stress of all cells, sigma_p = (1/V) sum_c S_c
// (paper eq. stresslet, cell order), its mu_sp, N1, N2, and the means over the cells of D,
// a_max / a0, theta, T1 and T_iso (cell order, divided by the number of cells).
#include <vector>

#include "core/cells/equivalent_ellipsoid.hpp"
#include "core/cells/stresslet.hpp"
#include "core/cells/sym3.hpp"
#include "core/run/cell_stages.hpp"

namespace rbc::cells {

// What turns lattice sums into timeseries.csv's numbers.
struct ObservableScales {
  double a0, mu0, gamma_dot0, lambda, box_volume;
};

// Area-weighted means over one cell's elements: sum_e A_e T_e / sum_e A_e.
struct CellTensions {
  double T1 = 0, T_iso = 0;
};

struct ParticleStress {
  Sym3 sigma;                  // (1/V_box) sum_c S_c
  SuspensionRheology rheology;  // mu_sp, N1, N2 (/ mu0 gamma_dot0)
};
ParticleStress particle_stress(const std::vector<Sym3>& S, double box_volume, double mu0, double gamma_dot0);

run::CellObservables combine_cells(const std::vector<Sym3>& S, const std::vector<EquivalentEllipsoid>& shapes,
                                   const std::vector<CellTensions>& T, const ObservableScales& k);

}  // namespace rbc::cells
