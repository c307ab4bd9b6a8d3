// Quaternion layout conversions: plain loops in baseline code. Each element is a fixed
// permutation of four scalars, so the conversion is bound by memory traffic; loops the compiler
// vectorises (and, for large outputs, 4x4 transposes with streaming stores) reach it where the
// driver's generic strided staging does not (about 0.3-0.6 vs 1.3 ns per quaternion at 1-16 Ki,
// float, bench/quat_bench.cpp).
#include "rigidbatch/quat_layout.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "api/checked_call.hpp"
#include "driver/parallel.hpp"
#include "rigidbatch/error.hpp"

namespace rigidbatch {
namespace {

[[noreturn]] void fail(const char* function, const std::string& what) {
  throw error(std::string("rigidbatch::") + function + ": " + what);
}

// The checks every entry point makes, for the quat view plus n structs of `stride` scalars.
template <class T, class View>
void check_array(const char* function, const T* array, std::size_t stride, const View& q) {
  detail::check_stride(function, stride, 4);
  if constexpr (std::is_const_v<typename View::scalar>)
    detail::check_arguments<T>(function, {detail::in("q", q)}, {});
  else
    detail::check_arguments<T>(function, {}, {detail::out("q", q)});
  const std::size_t n = q.size;
  if (n == 0) return;
  if (!array) fail(function, "'xyzw' is null (size " + std::to_string(n) + ")");
  // The array's span, padding included, may not share a byte with any plane.
  const auto a = reinterpret_cast<std::uintptr_t>(array);
  const std::uintptr_t a_bytes = ((n - 1) * stride + 4) * sizeof(T);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto p = reinterpret_cast<std::uintptr_t>(q.plane[k]);
    if (a < p + n * sizeof(T) && p < a + a_bytes)
      fail(function, "'xyzw' (" + std::to_string(n) + " quaternions, stride " + std::to_string(stride) +
                         ") overlaps plane " + std::to_string(k) + " of 'q'");
  }
}

// body(first, count) over the batch, on threads for large batches, in the driver's chunks.
template <class Body>
void for_chunks(std::size_t n, Body body) {
  const int threads = detail::threads_for(n);
  if (threads <= 1) return body(std::size_t(0), n);
  const std::size_t chunk = detail::parallel_chunk;
  const auto chunks = static_cast<std::int64_t>((n + chunk - 1) / chunk);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::size_t first = static_cast<std::size_t>(c) * chunk;
    body(first, std::min(chunk, n - first));
  }
}

// Scalar loops: any stride, and the tails of the vector loops.
template <class T>
void from_xyzw_scalar(const T* a, std::size_t stride, std::size_t first, std::size_t last, T* __restrict w,
                      T* __restrict x, T* __restrict y, T* __restrict z) {
  for (std::size_t i = first; i < last; ++i) {
    const T* s = a + i * stride;
    x[i] = s[0], y[i] = s[1], z[i] = s[2], w[i] = s[3];
  }
}
template <class T>
void to_xyzw_scalar(const T* w, const T* x, const T* y, const T* z, std::size_t first, std::size_t last,
                    T* __restrict a, std::size_t stride) {
  for (std::size_t i = first; i < last; ++i) {
    T* d = a + i * stride;
    d[0] = x[i], d[1] = y[i], d[2] = z[i], d[3] = w[i];
  }
}

#define RB_BLOCKS _Pragma("GCC unroll 4")

#if defined(__SSE2__)
// Stores: plain, or non-temporal for large outputs (no read of the destination lines first).
template <bool Stream> void put(float* p, __m128 v) { Stream ? _mm_stream_ps(p, v) : _mm_storeu_ps(p, v); }
template <bool Stream> void put(double* p, __m128d v) { Stream ? _mm_stream_pd(p, v) : _mm_storeu_pd(p, v); }
#endif

// Packed xyzw (stride 4): four quaternions are a 4x4 block, transposed in registers. Sixteen at
// a time, so each plane gets a whole 64-byte line in consecutive stores (a streaming store
// leaves partial lines to be merged or written back piecemeal).
template <bool Stream>
std::size_t from_xyzw_packed(const float* a, std::size_t first, std::size_t last, float* w, float* x, float* y,
                             float* z) {
  std::size_t i = first;
#if defined(__SSE2__)
  for (; i + 16 <= last; i += 16) {
    __m128 r[4][4];
    RB_BLOCKS for (int b = 0; b < 4; ++b) {
      const float* s = a + 4 * (i + 4 * b);
      r[b][0] = _mm_loadu_ps(s), r[b][1] = _mm_loadu_ps(s + 4), r[b][2] = _mm_loadu_ps(s + 8), r[b][3] = _mm_loadu_ps(s + 12);
      _MM_TRANSPOSE4_PS(r[b][0], r[b][1], r[b][2], r[b][3]);  // x, y, z, w of quaternions i + 4b ...
    }
    float* planes[4] = {x, y, z, w};
    RB_BLOCKS for (int k = 0; k < 4; ++k)
      RB_BLOCKS for (int b = 0; b < 4; ++b) put<Stream>(planes[k] + i + 4 * b, r[b][k]);
  }
#endif
  return i;
}
template <bool Stream>
std::size_t to_xyzw_packed(const float* w, const float* x, const float* y, const float* z, std::size_t first,
                           std::size_t last, float* a) {
  std::size_t i = first;
#if defined(__SSE2__)
  for (; i + 4 <= last; i += 4) {
    __m128 r0 = _mm_loadu_ps(x + i), r1 = _mm_loadu_ps(y + i), r2 = _mm_loadu_ps(z + i), r3 = _mm_loadu_ps(w + i);
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);  // r_k = quaternion i + k as x y z w
    put<Stream>(a + 4 * i, r0);
    put<Stream>(a + 4 * i + 4, r1);
    put<Stream>(a + 4 * i + 8, r2);
    put<Stream>(a + 4 * i + 12, r3);
  }
#endif
  return i;
}
// Two quaternions of doubles are two 2x2 blocks.
template <bool Stream>
std::size_t from_xyzw_packed(const double* a, std::size_t first, std::size_t last, double* w, double* x, double* y,
                             double* z) {
  std::size_t i = first;
#if defined(__SSE2__)
  for (; i + 2 <= last; i += 2) {
    const __m128d xy0 = _mm_loadu_pd(a + 4 * i), zw0 = _mm_loadu_pd(a + 4 * i + 2);
    const __m128d xy1 = _mm_loadu_pd(a + 4 * i + 4), zw1 = _mm_loadu_pd(a + 4 * i + 6);
    put<Stream>(x + i, _mm_unpacklo_pd(xy0, xy1));
    put<Stream>(y + i, _mm_unpackhi_pd(xy0, xy1));
    put<Stream>(z + i, _mm_unpacklo_pd(zw0, zw1));
    put<Stream>(w + i, _mm_unpackhi_pd(zw0, zw1));
  }
#endif
  return i;
}
template <bool Stream>
std::size_t to_xyzw_packed(const double* w, const double* x, const double* y, const double* z, std::size_t first,
                           std::size_t last, double* a) {
  std::size_t i = first;
#if defined(__SSE2__)
  for (; i + 2 <= last; i += 2) {
    const __m128d xs = _mm_loadu_pd(x + i), ys = _mm_loadu_pd(y + i);
    const __m128d zs = _mm_loadu_pd(z + i), ws = _mm_loadu_pd(w + i);
    put<Stream>(a + 4 * i, _mm_unpacklo_pd(xs, ys));
    put<Stream>(a + 4 * i + 2, _mm_unpacklo_pd(zs, ws));
    put<Stream>(a + 4 * i + 4, _mm_unpackhi_pd(xs, ys));
    put<Stream>(a + 4 * i + 6, _mm_unpackhi_pd(zs, ws));
  }
#endif
  return i;
}

// Outputs of at least this many bytes bypass the caches (as the driver's, checked_call.cpp).
constexpr std::size_t streaming_threshold_bytes = std::size_t(8) << 20;

template <class T>
bool aligned16(const T* p) {
  return reinterpret_cast<std::uintptr_t>(p) % 16 == 0;
}
template <class T>
bool aligned64(const T* p) {
  return reinterpret_cast<std::uintptr_t>(p) % 64 == 0;
}

template <class T>
void from_xyzw(const T* a, std::size_t n, quat_view<T> q, std::size_t stride) {
  const char* fn = "quat_from_xyzw";
  if (q.size != n) fail(fn, "'q' has " + std::to_string(q.size) + " elements but 'xyzw' has " + std::to_string(n));
  check_array(fn, a, stride, q);
  T *w = q.plane[0], *x = q.plane[1], *y = q.plane[2], *z = q.plane[3];
  // Streaming needs every vector store aligned, whole lines at a time: planes 64-byte aligned and
  // chunks that start at a multiple of 16 elements (parallel_chunk is).
  const bool stream = stride == 4 && 4 * n * sizeof(T) >= streaming_threshold_bytes && aligned64(w) &&
                      aligned64(x) && aligned64(y) && aligned64(z);
  for_chunks(n, [&](std::size_t first, std::size_t count) {
    std::size_t i = first;
    if (stream) i = from_xyzw_packed<true>(a, first, first + count, w, x, y, z);
    // A constant stride lets the compiler vectorise the loop with shuffles of its own choosing,
    // which beats the 4x4 transposes when the data is in cache.
    if (stride == 4) from_xyzw_scalar(a, 4, i, first + count, w, x, y, z);
    else from_xyzw_scalar(a, stride, i, first + count, w, x, y, z);
#if defined(__SSE2__)
    if (stream) _mm_sfence();
#endif
  });
}
template <class T>
void to_xyzw(const_quat_view<T> q, T* a, std::size_t stride) {
  check_array("quat_to_xyzw", a, stride, q);
  const T *w = q.plane[0], *x = q.plane[1], *y = q.plane[2], *z = q.plane[3];
  const bool stream = stride == 4 && 4 * q.size * sizeof(T) >= streaming_threshold_bytes && aligned16(a);
  for_chunks(q.size, [&](std::size_t first, std::size_t count) {
    std::size_t i = first;
    if (stream) i = to_xyzw_packed<true>(w, x, y, z, first, first + count, a);
    if (stride == 4) to_xyzw_scalar(w, x, y, z, i, first + count, a, 4);
    else to_xyzw_scalar(w, x, y, z, i, first + count, a, stride);
#if defined(__SSE2__)
    if (stream) _mm_sfence();
#endif
  });
}
}  // namespace

void quat_from_xyzw(const float* xyzw, std::size_t n, quat_view<float> q, std::size_t stride) { from_xyzw(xyzw, n, q, stride); }
void quat_from_xyzw(const double* xyzw, std::size_t n, quat_view<double> q, std::size_t stride) { from_xyzw(xyzw, n, q, stride); }
void quat_to_xyzw(const_quat_view<float> q, float* xyzw, std::size_t stride) { to_xyzw(q, xyzw, stride); }
void quat_to_xyzw(const_quat_view<double> q, double* xyzw, std::size_t stride) { to_xyzw(q, xyzw, stride); }

}  // namespace rigidbatch
