#pragma once
// The nodal area and outward normal of reference::nodal_area_normal on the device: the node's
// incident element area vectors (core/cells/observable_sums.hpp) recomputed at each incidence and
// added in the CSR order of ref.topology.node_elements (same function, same inputs, same order:
// same bits). Used by the observables and by the coupling points.
#include "core/cells/observable_sums.hpp"
#include "core/membrane/tri_mesh.hpp"
#include "core/vec3.hpp"

namespace rbc::gpu {

// One cell's mesh on the device: ne triangles and node -> 3 e + corner (CSR).
struct NodeIncidence {
  const membrane::Tri* tri;
  const int* ie_off;
  const int* ie_ent;
};

__device__ inline cells::NodalAreaNormal node_area_normal(const NodeIncidence& m, const Vec3* xc, int i) {
  cells::NodalAreaNormal an;
  for (int j = m.ie_off[i]; j < m.ie_off[i + 1]; ++j) {
    const membrane::Tri t = m.tri[m.ie_ent[j] / 3];
    an.add(cells::element_area_vector(xc[t.v[0]], xc[t.v[1]], xc[t.v[2]]));
  }
  return an;
}

}  // namespace rbc::gpu
