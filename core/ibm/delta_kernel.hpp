#pragma once
// The delta kernel of the immersed boundary (scene key cells.delta_kernel, decision 49):
//   cosine4  the paper's cosine kernel, eq. (delta_f) (core/ibm/delta_cosine4.hpp), the default;
//   peskin4  Peskin's standard 4-point kernel (core/ibm/delta_peskin4.hpp), of zero first moment.
// Both have the same 4-node support, so the stencil's nodes, bins and tiles do not depend on it;
// only the weights do. Interpolation and spreading of every backend take their weights here.
#include <string>

#include "core/ibm/delta_cosine4.hpp"
#include "core/ibm/delta_peskin4.hpp"
#include "core/platform.hpp"

namespace rbc::ibm {

enum class DeltaKernel { cosine4, peskin4 };

// The scene key's value ("cosine4" or "peskin4", checked by the schema).
inline DeltaKernel delta_kernel_of(const std::string& key) {
  return key == "peskin4" ? DeltaKernel::peskin4 : DeltaKernel::cosine4;
}
inline const char* delta_kernel_name(DeltaKernel k) { return k == DeltaKernel::peskin4 ? "peskin4" : "cosine4"; }

// The 4 nodes of one axis and their weights under kernel k.
RBC_HD_INLINE Stencil1D stencil_1d(double X, DeltaKernel k) {
  if (k == DeltaKernel::cosine4) return stencil_cosine4(X);
  Stencil1D st = stencil_origin(X);
  peskin4_weights(st.s, st.w);
  return st;
}

}  // namespace rbc::ibm
