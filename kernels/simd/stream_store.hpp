#pragma once
// Non-temporal ("streaming") stores, which xsimd 8.1 lacks. A normal store to a line that is not
// in cache reads the line first; for outputs far larger than the caches that read is pure extra
// memory traffic (36 of so3_exp's 84 bytes per element). Streaming stores skip it. They need
// register-aligned addresses and a store fence before other threads may read the data.
#include <immintrin.h>

#include <type_traits>

#include "simd/math.hpp"

namespace rigidbatch::detail {

template <class T, class A>
RB_KERNEL void store_stream(const xsimd::batch<T, A>& b, T* p) {
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
    if constexpr (std::is_same_v<T, float>) _mm512_stream_ps(p, b);
    else _mm512_stream_pd(p, b);
  } else if constexpr (std::is_base_of_v<xsimd::avx, A>) {
    if constexpr (std::is_same_v<T, float>) _mm256_stream_ps(p, b);
    else _mm256_stream_pd(p, b);
  } else if constexpr (std::is_base_of_v<xsimd::sse2, A>) {
    if constexpr (std::is_same_v<T, float>) _mm_stream_ps(p, b);
    else _mm_stream_pd(p, b);
  } else {
    b.store_aligned(p);  // other architectures: a plain store
  }
}

template <class A>
RB_KERNEL void stream_fence() {
  if constexpr (std::is_base_of_v<xsimd::sse2, A> || std::is_base_of_v<xsimd::avx, A> ||
                std::is_base_of_v<xsimd::avx512f, A>)
    _mm_sfence();
}

}  // namespace rigidbatch::detail
