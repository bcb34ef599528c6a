#pragma once
// A constant in the arithmetic of T: a float where T is float, so that an FP32-arithmetic kernel
// stays in FP32 (core/lbm/bgk_shifted.hpp); the double itself otherwise (double, and the SIMD
// packs of cpu/simd_pack.hpp, which take a double operand lane by lane), so that for those the
// expression, and its bits, are what they were without it.
#include <type_traits>

#include "core/platform.hpp"

namespace rbc {

template <class T>
RBC_HD_INLINE constexpr auto lit(double v) {
  if constexpr (std::is_same_v<T, float>)
    return static_cast<float>(v);
  else
    return v;
}

}  // namespace rbc
