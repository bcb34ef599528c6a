#pragma once
// The membranes at one instant, for a VTK snapshot (core/io/membrane_vtp.hpp): node positions and
// velocities, and per element the area dilation and tensions of docs/method/02-membrane.md, 2.2.
// Both backends fill it with make_membrane_snapshot from host copies of their state, so the two
// write the same bytes (the GPU downloads positions and velocities at snapshot times only).
#include <vector>

#include "core/membrane/membrane_parameters.hpp"
#include "core/membrane/membrane_reference.hpp"
#include "core/vec3.hpp"

namespace rbc::membrane {

struct MembraneSnapshot {
  int nodes_per_cell = 0, elements_per_cell = 0;
  std::vector<Vec3> X;  // node positions, lattice units, unwrapped; cell c's at [c nn, (c+1) nn)
  std::vector<Vec3> v;  // node velocities, lattice units (the interpolated fluid velocity)
  // Per element, index c ne + e: J_s = A / A0 (current over reference area), T1 (the larger
  // principal tension) and T_iso = (T1 + T2)/2, over Gs (paper eq. T; MembraneMechanics::T1, T_iso).
  std::vector<double> J_s, T1, T_iso;
  int num_cells() const { return nodes_per_cell > 0 ? static_cast<int>(X.size() / nodes_per_cell) : 0; }
};

// J_s, T1 and T_iso of every element at X (lattice units; the mechanics run in a0 units on
// (1/a0) X as the cell stages do, so T1 and T_iso are bitwise those of the time series' means).
MembraneSnapshot make_membrane_snapshot(const MembraneReference& ref, const MembraneParameters& p, double a0,
                                        std::vector<Vec3> X, std::vector<Vec3> v);

}  // namespace rbc::membrane
