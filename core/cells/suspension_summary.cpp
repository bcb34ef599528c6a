#include "core/cells/suspension_summary.hpp"

#include <stdexcept>

namespace rbc::cells {

ParticleStress particle_stress(const std::vector<Sym3>& S, double box_volume, double mu0, double gamma_dot0) {
  Sym3 s{};
  for (const Sym3& a : S) s += a;  // cell order
  ParticleStress p;
  p.sigma = (1.0 / box_volume) * s;
  p.rheology = suspension_rheology(p.sigma, mu0, gamma_dot0);
  return p;
}

run::CellObservables combine_cells(const std::vector<Sym3>& S, const std::vector<EquivalentEllipsoid>& shapes,
                                   const std::vector<CellTensions>& T, const ObservableScales& k) {
  if (S.size() != shapes.size() || T.size() != shapes.size())
    throw std::invalid_argument("combine_cells: S, shapes and T must have one entry per cell");
  const ParticleStress P = particle_stress(S, k.box_volume, k.mu0, k.gamma_dot0);
  run::CellObservables o{P.rheology.mu_sp, P.rheology.N1, P.rheology.N2, 0, 0, 0, 0, 0};
  for (std::size_t c = 0; c < shapes.size(); ++c) {
    o.taylor_D += shapes[c].D;
    o.a_max += shapes[c].a_max / k.a0;
    o.theta += shapes[c].theta;
    o.T1 += T[c].T1;
    o.T_iso += T[c].T_iso;
  }
  const double nc = static_cast<double>(shapes.size());
  o.taylor_D /= nc, o.a_max /= nc, o.theta /= nc, o.T1 /= nc, o.T_iso /= nc;
  return o;
}

}  // namespace rbc::cells
