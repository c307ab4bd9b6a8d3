#pragma once
// Building test and benchmark inputs out of batches (header-only, no test framework: the
// benchmarks include it too).
#include <algorithm>
#include <cstddef>

#include "rigidbatch/soa.hpp"

namespace rigidbatch::test {

// b's elements after a's.
template <class T, std::size_t K>
soa_batch<T, K> concat(const soa_batch<T, K>& a, const soa_batch<T, K>& b) {
  soa_batch<T, K> c(a.size() + b.size());
  for (std::size_t k = 0; k < K; ++k) {
    std::copy(a.plane(k), a.plane(k) + a.size(), c.plane(k));
    std::copy(b.plane(k), b.plane(k) + b.size(), c.plane(k) + a.size());
  }
  return c;
}

// The components of two batches of the same size side by side: a's, then b's.
template <class T, std::size_t K1, std::size_t K2>
soa_batch<T, K1 + K2> join(const soa_batch<T, K1>& a, const soa_batch<T, K2>& b) {
  soa_batch<T, K1 + K2> c(a.size());
  for (std::size_t k = 0; k < K1; ++k) std::copy(a.plane(k), a.plane(k) + a.size(), c.plane(k));
  for (std::size_t k = 0; k < K2; ++k) std::copy(b.plane(k), b.plane(k) + b.size(), c.plane(K1 + k));
  return c;
}

}  // namespace rigidbatch::test
