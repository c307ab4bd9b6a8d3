#pragma once
// Register kernels: the rotation matrix of a rotation vector (Rodrigues' formula).
#include "so3/half_angle.hpp"

namespace rigidbatch::detail {

// The coefficients of R = I + a*hat(phi) + b*hat(phi)^2 and the half-angle values they come from,
// for t = |phi|:
//   theta2      t^2
//   s_over_t    sin(t/2) / t        (limit 1/2 at t = 0)
//   c           cos(t/2)            (the quaternion of R is (c, phi * s_over_t))
//   a           sin(t) / t     = 2 s_over_t c
//   b           (1 - cos t)/t^2 = 2 s_over_t^2   (no cancellation for small t)
template <class B>
struct rodrigues_coefficients {
  B theta2, s_over_t, c, a, b;
};

template <class B>
RB_KERNEL rodrigues_coefficients<B> rodrigues(const B& x, const B& y, const B& z) {
  const B theta2 = norm2(x, y, z);
  const half_angle_values<B> h = half_angle(theta2);
  const B a = B(2) * h.s_over_t * h.c;
  const B b = B(2) * h.s_over_t * h.s_over_t;
  return {theta2, h.s_over_t, h.c, a, b};
}

// R = I + a*hat(w) + b*hat(w)^2, written out with hat(w)^2 = w w^T - |w|^2 I.
template <class B>
RB_KERNEL void rodrigues_matrix(const B& x, const B& y, const B& z, const B& a, const B& b, B* R) {
  const B bx = b * x, by = b * y, bz = b * z;
  const B ax = a * x, ay = a * y, az = a * z;
  const B bxy = bx * y, bxz = bx * z, byz = by * z;
  R[0] = fnma(by, y, fnma(bz, z, B(1)));
  R[1] = bxy - az;
  R[2] = bxz + ay;
  R[3] = bxy + az;
  R[4] = fnma(bx, x, fnma(bz, z, B(1)));
  R[5] = byz - ax;
  R[6] = bxz - ay;
  R[7] = byz + ax;
  R[8] = fnma(bx, x, fnma(by, y, B(1)));
}

// R = exp(hat(phi)).
template <class B>
RB_KERNEL void so3_exp(const B* phi, B* R) {
  const auto k = rodrigues(phi[0], phi[1], phi[2]);
  rodrigues_matrix(phi[0], phi[1], phi[2], k.a, k.b, R);
}

}  // namespace rigidbatch::detail
