#pragma once
// Fixed-seed random inputs: every run of the suite sees the same numbers.
#include <cmath>
#include <cstdint>
#include <random>

#include "rigidbatch/reference/so3.hpp"

namespace rigidbatch::test {

using ld = long double;
constexpr ld pi_ld = 3.141592653589793238462643383279502884L;

class Random {
 public:
  explicit Random(std::uint64_t seed) : gen_(seed) {}

  ld uniform(ld lo, ld hi) { return std::uniform_real_distribution<ld>(lo, hi)(gen_); }
  // log-uniform in [lo, hi], lo > 0.
  ld log_uniform(ld lo, ld hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  std::size_t index(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(gen_); }

  reference::Vec3<ld> unit_vector() {
    std::normal_distribution<ld> g;
    reference::Vec3<ld> v;
    do v = reference::Vec3<ld>(g(gen_), g(gen_), g(gen_));
    while (v.norm() < 1e-3L);
    return v.normalized();
  }
  // Axis uniform on the sphere, angle uniform in [0, max_angle].
  reference::Vec3<ld> rotation_vector(ld max_angle) { return unit_vector() * uniform(0, max_angle); }

 private:
  std::mt19937_64 gen_;
};

}  // namespace rigidbatch::test
