#pragma once
// Host+device annotations. Every pointwise physics function in core/ is written once
// with RBC_HD and called by both the reference loops and the CUDA kernels (principle 1, docs/decisions.md).
#if defined(__CUDACC__)
#define RBC_HD __host__ __device__
#else
#define RBC_HD
#endif
// A translation unit that calls core functions with SIMD packs from inside GCC target clones
// (cpu/row_collision.cpp) defines RBC_FORCE_INLINE_CORE before its includes: every core
// function is then inlined into each clone. An out-of-line copy would be compiled for one
// target only, and a clone built for another would pass it the pack in the wrong registers
// (the vector-argument ABI differs between AVX-512 and SSE2 code), giving garbage.
#if defined(RBC_FORCE_INLINE_CORE) && !defined(__CUDACC__) && defined(__GNUC__)
#define RBC_HD_INLINE inline __attribute__((always_inline))
#else
#define RBC_HD_INLINE RBC_HD inline
#endif

// Full unrolling of the 19-direction loops: the c_i become compile-time constants, which
// only removes work (value-preserving folds; no reassociation), so both backends round alike.
#if defined(__CUDACC__)
#define RBC_UNROLL _Pragma("unroll")
#elif defined(__GNUC__) && !defined(__clang__)
#define RBC_UNROLL _Pragma("GCC unroll 19")
#elif defined(__clang__)
#define RBC_UNROLL _Pragma("unroll")
#else
#define RBC_UNROLL
#endif
