#pragma once
// Element-wise comparison of a batch against the long-double reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>

#include "rigidbatch/soa.hpp"

namespace rigidbatch::test {

using ld = long double;

template <std::size_t K>
using values = std::array<ld, K>;

// Reads element i of a batch into long double.
template <class T, std::size_t K>
values<K> element(const soa_batch<T, K>& b, std::size_t i) {
  values<K> v{};
  for (std::size_t k = 0; k < K; ++k) v[k] = b(i, k);
  return v;
}
template <class T, std::size_t K>
void set_element(soa_batch<T, K>& b, std::size_t i, const values<K>& v) {
  for (std::size_t k = 0; k < K; ++k) b(i, k) = static_cast<T>(v[k]);
}

struct worst_case {
  ld error = 0;
  std::size_t index = 0, component = 0;
  ld got = 0, want = 0;
  std::string describe() const {
    std::ostringstream s;
    s.precision(20);
    s << "max error " << static_cast<double>(error) << " at element " << index << " component "
      << component << ": got " << got << ", want " << want;
    return s.str();
  }
};

// Max over elements and components of |got - want| / scale(want), where want = ref(input i).
// scale defaults to 1 (unit-scale outputs such as matrix entries).
template <class T, std::size_t KI, std::size_t KO, class Ref, class Scale>
worst_case compare(const soa_batch<T, KI>& in, const soa_batch<T, KO>& got, Ref ref, Scale scale) {
  worst_case w;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const values<KO> want = ref(element(in, i));
    const ld s = scale(want);
    for (std::size_t k = 0; k < KO; ++k) {
      const ld g = got(i, k);
      const ld e = std::fabs(g - want[k]) / s;
      if (!(e <= w.error)) w = {std::isnan(e) ? ld(INFINITY) : e, i, k, g, want[k]};
    }
  }
  return w;
}
template <class T, std::size_t KI, std::size_t KO, class Ref>
worst_case compare(const soa_batch<T, KI>& in, const soa_batch<T, KO>& got, Ref ref) {
  return compare(in, got, ref, [](const values<KO>&) { return ld(1); });
}

// Scale of a vector output relative to max(1, |v|) (angles, translations).
template <std::size_t K>
ld relative_to_norm(const values<K>& v, std::size_t first = 0, std::size_t count = K) {
  ld n2 = 0;
  for (std::size_t k = first; k < first + count; ++k) n2 += v[k] * v[k];
  return std::max(ld(1), std::sqrt(n2));
}

// The first n scalars of two planes hold the same bits (memcmp with n = 0 may not be given the
// null planes of empty batches).
template <class T>
bool same_bits(const T* a, const T* b, std::size_t n) {
  return n == 0 || std::memcmp(a, b, n * sizeof(T)) == 0;
}
template <class T, std::size_t K>
bool bit_identical(const soa_batch<T, K>& a, const soa_batch<T, K>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < K; ++k)
    if (!same_bits(a.plane(k), b.plane(k), a.size())) return false;
  return true;
}

// Per-type bound. DESIGN.md §4: unit-scale outputs within 1e-6 (float) and 2e-15 (double).
template <class T> constexpr ld unit_bound();
template <> constexpr ld unit_bound<float>() { return 1e-6L; }
template <> constexpr ld unit_bound<double>() { return 2e-15L; }

}  // namespace rigidbatch::test
