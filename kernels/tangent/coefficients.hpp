#pragma once
// Register kernels: the coefficients of the left and right Jacobians of SO(3) (and of the SO(3)
// blocks of SE(3)'s), from the half-angle values of Rodrigues' formula.
#include <cstddef>

#include "se3/exp.hpp"
#include "so3/half_angle.hpp"
#include "so3/rodrigues.hpp"

namespace rigidbatch::detail {

// J = I -+ b hat(phi) + c hat(phi)^2 and J^{-1} = I +- hat(phi)/2 + d hat(phi)^2 (right: upper
// signs), t = |phi|:
//   b = (1 - cos t)/t^2     Rodrigues' b, from the half angle: no cancellation
//   c = (t - sin t)/t^3     closed form (1 - a)/t^2 above t^2 = 1, series below
//   d = (1 - (t/2) cot(t/2))/t^2   as se3_log computes it
template <class B>
struct jacobian_coefficients {
  B theta2, b, c, d;
};

// Below t^2 = 1 the coefficients of the Jacobians come from their Taylor series. se3_exp switches
// at 0.01, right for p = J rho, where c multiplies hat(phi)^2 (size t^2) and its closed form's
// error eps/t^2 stays at eps. The SE(3) Jacobians also multiply c (and the higher coefficients of
// tangent/q_block.hpp) by terms of size t |rho|: there the closed form's error becomes
// eps |rho| / t, 10 eps at t = 0.1. From t^2 = 1 down it is eps |rho| at most, and the series
// converge fast below it: with N terms (float 6, double 9) the first dropped one is below 5e-12
// (float) or 2e-19 (double) relative to the coefficient for every series used, t^2 <= 1.
template <class T>
constexpr T jacobian_series_theta2 = T(1);
template <class T> struct jacobian_terms;
template <> struct jacobian_terms<float> { static constexpr std::size_t n = 6; };
template <> struct jacobian_terms<double> { static constexpr std::size_t n = 9; };

template <class B>
RB_KERNEL jacobian_coefficients<B> jacobian_coefficients_of(const rodrigues_coefficients<B>& k) {
  using T = typename B::value_type;
  // (t - sin t)/t^3 = sum_k (-1)^k t^2k / (2k + 3)!.
  static constexpr even_series<T, jacobian_terms<T>::n, 3> c_series{};
  const auto small = k.theta2 < B(jacobian_series_theta2<T>);
  const B c = select(small, horner(c_series, k.theta2), (B(1) - k.a) / select(small, B(1), k.theta2));
  return {k.theta2, k.b, c, se3_inverse_jacobian_d(k)};
}
template <class B>
RB_KERNEL jacobian_coefficients<B> so3_jacobian_coefficients(const B* phi) {
  return jacobian_coefficients_of(rodrigues(phi[0], phi[1], phi[2]));
}

}  // namespace rigidbatch::detail
