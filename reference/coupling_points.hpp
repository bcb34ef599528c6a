#pragma once
// Reference loops of the retracted coupling points (core/ibm/coupling_point.hpp, decision 55):
// Y = X - r_d n for every node of every cell, and the nodes carried by their points' move. One
// node per iteration, the normals summed in the CSR incidence order (nodal_area_normal): bitwise
// independent of the thread count.
#include <vector>

#include "core/membrane/membrane_reference.hpp"
#include "core/vec3.hpp"

namespace rbc::reference {

// Y[g] = X[g] - r_d n[g]; X holds whole cells of ref's mesh (lattice units, r_d in dx).
void coupling_points(const membrane::MembraneReference& ref, const std::vector<Vec3>& X, double r_d,
                     std::vector<Vec3>& Y);

// X[g] += Y1[g] - Y0[g] (ibm::moved_with).
void move_with_coupling_points(const std::vector<Vec3>& Y0, const std::vector<Vec3>& Y1, std::vector<Vec3>& X);

}  // namespace rbc::reference
