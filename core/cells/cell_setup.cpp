#include "core/cells/cell_setup.hpp"

#include "core/cells/cell_placement.hpp"

namespace rbc::cells {

membrane::MembraneParameters membrane_parameters(const scene::Scene& s, const LatticeUnits& u) {
  membrane::MembraneParameters p;
  p.law = membrane::parse_elastic_law(s.law);
  p.C = s.C;
  p.kb = u.kb_star;  // continuum modulus kb / (Gs a0^2)
  return p;
}

CellSetup make_cell_setup(const scene::Scene& s, const LatticeUnits& u) {
  CellSetup c{membrane::make_membrane_reference(reference_shape(s)), membrane_parameters(s, u), {}};
  c.X = place_cells(c.reference.mesh, scene_cell_poses(s, u, c.reference.mesh), u.a0);
  return c;
}

}  // namespace rbc::cells
