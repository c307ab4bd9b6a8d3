#pragma once
// Stores that write only the lanes of a mask, which xsimd 8.1 lacks: AVX-512 has them natively,
// AVX as vmaskmov. Lanes outside the mask are neither read nor written, so padding next to the
// data stays untouched even when another thread owns it. SSE has none (maskmovdqu is a
// non-temporal byte store, far too slow), so callers check has_masked_store first.
#include <immintrin.h>

#include <type_traits>

#include "simd/math.hpp"

namespace rigidbatch::detail {

template <class A>
constexpr bool has_masked_store = std::is_base_of_v<xsimd::avx, A> || std::is_base_of_v<xsimd::avx512f, A>;

template <class T, class A>
RB_KERNEL void store_masked(const xsimd::batch<T, A>& b, const xsimd::batch_bool<T, A>& m, T* p) {
  static_assert(has_masked_store<A>, "no masked store on this architecture");
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
    if constexpr (std::is_same_v<T, float>) _mm512_mask_storeu_ps(p, m, b);
    else _mm512_mask_storeu_pd(p, m, b);
  } else {
    if constexpr (std::is_same_v<T, float>) _mm256_maskstore_ps(p, _mm256_castps_si256(m), b);
    else _mm256_maskstore_pd(p, _mm256_castpd_si256(m), b);
  }
}

}  // namespace rigidbatch::detail
