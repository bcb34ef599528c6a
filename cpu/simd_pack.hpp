#pragma once
// A pack of 4 consecutive lattice nodes for the reference row loop (GCC/Clang vector
// extension). Arithmetic is element-wise IEEE double, so calling a core/ function with a pack
// gives, lane by lane, the same bits as calling it with double (no FMA: -ffp-contract=off).
// It is only a way to let the compiler use SIMD registers; the physics stays in core/.
#include <emmintrin.h>

#include <cstring>


namespace rbc::cpu {

typedef double Pack4 __attribute__((vector_size(32)));
inline constexpr int kPackWidth = 4;

inline Pack4 load_pack(const double* p) {
  Pack4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store_pack(double* p, Pack4 v) { std::memcpy(p, &v, sizeof v); }

// Orders the non-temporal stores of cpu/row_collision.cpp (stream_row) before the
// threads meet at the step's barrier.
inline void stream_fence() { _mm_sfence(); }

// Scalar counterparts, so one template serves both the packed body and the row's tail.
inline double load_value(const double* p, double) { return *p; }
inline Pack4 load_value(const double* p, Pack4) { return load_pack(p); }
inline void store_value(double* p, double v) { *p = v; }
inline void store_value(double* p, Pack4 v) { store_pack(p, v); }

}  // namespace rbc::cpu
