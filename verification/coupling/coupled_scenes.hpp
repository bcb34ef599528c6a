#pragma once
// Small coupled scenes shared by the reference tests (verification/coupling) and the GPU
// cross-checks (verification/gpu/test_gpu_coupled.cpp), so both run the same cells.
#include <string>
#include <vector>

namespace rbc::test {

// One RBC in SAOS at the paper's cell parameters (Skalak C = 100, lambda = 5, bending), tilted,
// at 4 nodes per radius: a fraction of a period (tests extend t_end with overrides).
inline const char* kSmallRbcSaos = R"(
[domain]
a0_nodes = 4
H = 4.0
Lx = 3.0
Lz = 3.0
[shear]
mode = "oscillatory"
f_in = 0.5
t_end = 0.5
samples_per_period = 20
[cells]
count = 1
shape = "rbc"
mesh_level = 2
lambda = 5.0
tilt = 30.0
[output]
vtk = false
)";

// Three RBCs (an odd count) side by side in x, 2 dx apart (core/cells/cell_placement.hpp).
inline const std::vector<std::string> kThreeCells = {"cells.count=3", "domain.Lx=7.5", "domain.Lz=2.5",
                                                     "cells.tilt=0"};

}  // namespace rbc::test
