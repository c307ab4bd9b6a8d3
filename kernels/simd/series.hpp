#pragma once
// Polynomial evaluation for the register kernels' own series.
#include <cstddef>

#include "simd/math.hpp"

namespace rigidbatch::detail {

// c[0] + c[1] h + ... + c[N-1] h^(N-1) by Horner's rule, for any coefficient table with a member
// array c (constexpr tables built from exact rationals, rounded once to the scalar type).
template <class B, class Series>
RB_KERNEL B horner(const Series& s, const B& h) {
  constexpr std::size_t n = sizeof(s.c) / sizeof(s.c[0]);
  B p(s.c[n - 1]);
  RB_UNROLL for (std::size_t j = 2; j <= n; ++j) p = fma(p, h, B(s.c[n - j]));
  return p;
}

}  // namespace rigidbatch::detail
