#pragma once
// The scalars after x y z of each point of an array-of-structs cloud (padding, intensity, ...),
// which the cloud transforms copy from input to output: distinct values to write before a call
// and the check that the output holds them after it.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace rigidbatch::test {

// A value no transform of the test's points produces, different for every tail scalar.
template <class T>
T tail_value(std::size_t point, std::size_t component) {
  return T(-1000) - T(point % 4096) * T(8) - T(component);
}

template <class T>
void fill_tails(T* cloud, std::size_t n, std::size_t stride) {
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 3; k < stride; ++k) cloud[i * stride + k] = tail_value<T>(i, k);
}

template <class T>
void expect_tails_copied(const T* cloud, std::size_t n, std::size_t stride, const char* what) {
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 3; k < stride; ++k)
      ASSERT_EQ(cloud[i * stride + k], tail_value<T>(i, k)) << what << ": scalar " << k << " of point " << i
                                                           << " (stride " << stride << ", n " << n << ")";
}

}  // namespace rigidbatch::test
