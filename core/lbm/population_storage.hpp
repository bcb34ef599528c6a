#pragma once
// How a population is stored, in the precision a scene chooses (gpu.precision, docs/gpu.md
// "FP32 storage"); the arithmetic is FP64 in both.
//
// FP64 stores f_i itself: the reference's array, bit for bit.
// FP32 stores the deviation from the rest state, f_i - w_i ("DDF shifting", Lehmann, Krause,
// Amati, Sega, Harting & Gekle 2022, PRE 106, 015308, sec. II B). At rest f_i = w_i, and in a
// sheared suspension |f_i - w_i| ~ w_i |c_i.u| / c_s^2 ~ 10^-3 w_i: a float keeps 2^-24 of that
// deviation instead of 2^-24 of w_i, so the stored state loses about three decimal digits less.
#include "core/lbm/d3q19.hpp"
#include "core/platform.hpp"

namespace rbc::lbm {

// The value kept for f_i in storage type S (double or float).
template <class S>
RBC_HD_INLINE S stored_population(double f, int i) {
  if constexpr (sizeof(S) == sizeof(double))
    return f;
  else
    return static_cast<S>(f - d3q19::w(i));
}

// f_i from its stored value (the inverse of stored_population up to the float rounding).
template <class S>
RBC_HD_INLINE double loaded_population(S s, int i) {
  if constexpr (sizeof(S) == sizeof(double))
    return s;
  else
    return static_cast<double>(s) + d3q19::w(i);
}

}  // namespace rbc::lbm
