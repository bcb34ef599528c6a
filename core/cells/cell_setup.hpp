#pragma once
// What a scene's cells start from, the same for every backend: the reference mesh with its
// reference state (core/membrane/membrane_reference.hpp), the membrane parameters, and the
// node positions in lattice units (core/cells/cell_placement.hpp).
#include <vector>

#include "core/membrane/membrane_parameters.hpp"
#include "core/membrane/membrane_reference.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/units.hpp"
#include "core/vec3.hpp"

namespace rbc::cells {

struct CellSetup {
  membrane::MembraneReference reference;
  membrane::MembraneParameters parameters;
  std::vector<Vec3> X;  // all cells' nodes, lattice units, cell c at [c n, (c+1) n)
};

// The law and C of the scene; kb / (Gs a0^2) from the units (decisions.md, 16).
membrane::MembraneParameters membrane_parameters(const scene::Scene& s, const LatticeUnits& u);
CellSetup make_cell_setup(const scene::Scene& s, const LatticeUnits& u);

}  // namespace rbc::cells
