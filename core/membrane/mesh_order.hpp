#pragma once
// Spatially coherent numbering of a mesh's nodes and elements. Every per-marker array (positions,
// forces, stencils) is indexed by node, so consecutive nodes that lie close together share
// lattice nodes in the immersed-boundary stencils: the GPU's warps and the CPU's cache lines then
// touch a small patch of the lattice instead of 32 scattered ones (docs/decisions.md, decision 34).
// The order is that of the 3-D Morton (Z-order) code of the position, 10 bits per axis over the
// mesh's bounding box; elements follow the code of their centroid. Ties keep the input order.
#include "core/membrane/tri_mesh.hpp"

namespace rbc::membrane {

// The same surface with nodes and elements renumbered in Morton order (triangle orientation and
// the corner order within each triangle are kept).
TriMesh morton_ordered(const TriMesh& m);

}  // namespace rbc::membrane
