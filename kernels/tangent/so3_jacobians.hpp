#pragma once
// Register kernels: the right and left Jacobians of SO(3) and their inverses at a rotation vector
// phi, 3x3 row-major (9 registers). Every one is I + s hat(phi) + u hat(phi)^2, the shape of
// Rodrigues' matrix, with (s, u) = (-b, c), (b, c), (1/2, d), (-1/2, d).
#include "tangent/coefficients.hpp"

namespace rigidbatch::detail {

// Which of the four.
enum class so3_jacobian_kind { right, left, right_inverse, left_inverse };

template <so3_jacobian_kind Kind, class B>
RB_KERNEL void so3_jacobian_from(const B* phi, const jacobian_coefficients<B>& k, B* J) {
  using T = typename B::value_type;
  if constexpr (Kind == so3_jacobian_kind::right) rodrigues_matrix(phi[0], phi[1], phi[2], negated(k.b), k.c, J);
  if constexpr (Kind == so3_jacobian_kind::left) rodrigues_matrix(phi[0], phi[1], phi[2], k.b, k.c, J);
  if constexpr (Kind == so3_jacobian_kind::right_inverse) rodrigues_matrix(phi[0], phi[1], phi[2], B(T(0.5)), k.d, J);
  if constexpr (Kind == so3_jacobian_kind::left_inverse) rodrigues_matrix(phi[0], phi[1], phi[2], B(T(-0.5)), k.d, J);
}

// A non-finite input makes all 9 outputs non-finite.
template <so3_jacobian_kind Kind, class B>
RB_KERNEL void so3_jacobian(const B* phi, B* J) {
  so3_jacobian_from<Kind>(phi, so3_jacobian_coefficients(phi), J);
  const B poison = nonfinite_poison(phi, 3);
  RB_UNROLL for (int i = 0; i < 9; ++i) J[i] += poison;
}

}  // namespace rigidbatch::detail
