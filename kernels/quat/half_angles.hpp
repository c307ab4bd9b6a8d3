#pragma once
// Register kernels: sin and cos of angles, through the half-angle series of so3/half_angle.hpp
// (no range reduction for |a| <= pi, where Euler angles and slerp steps almost always are; other
// lanes take xsimd's sincos, only when some lane needs it).
#include "so3/half_angle.hpp"

namespace rigidbatch::detail {

template <class B>
struct sin_cos {
  B s, c;
};

// sin(a/2), cos(a/2) for any a: sin(a/2) = a * (sin(|a|/2) / |a|), odd in a as it must be.
template <class B>
RB_KERNEL sin_cos<B> sincos_half(const B& a) {
  const auto k = half_angle(a * a);
  return {a * k.s_over_t, k.c};
}

// sin(a), cos(a) from the half angle: 2 s c (full relative accuracy) and 1 - 2 s^2 (full
// absolute accuracy, no cancellation near a = 0).
template <class B>
RB_KERNEL sin_cos<B> sincos_full(const B& a) {
  const auto h = sincos_half(a);
  const B s2 = h.s + h.s;
  return {s2 * h.c, fnma(s2, h.s, B(1))};
}

}  // namespace rigidbatch::detail
