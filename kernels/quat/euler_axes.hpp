#pragma once
// Register kernels: Euler angles of any axis sequence to and from rotation matrices, written once
// for the two shapes of sequence:
//   Tait-Bryan (three distinct axes, e.g. xzy): written out for x y z,
//   proper Euler (first axis = last, e.g. zxz):  written out for x y x,
// and carried to any other sequence by a signed permutation of the axes.
//
// For a sequence (a1, a2, a3) let i = a1, j = a2, k = the third axis, and eps = +1 if (i, j, k)
// is a cyclic order of (x, y, z), -1 if not. P = [e_i, e_j, eps e_k] is then a rotation, with
// P e_x = e_i and P e_y = e_j, so that
//   Tait-Bryan:   R_i(t1) R_j(t2) R_k(t3) = P Rx(t1) Ry(t2) Rz(eps t3) P^T
//   proper Euler: R_i(t1) R_j(t2) R_i(t3) = P Rx(t1) Ry(t2) Rx(t3) P^T
// and the entries of R are those of the canonical matrix X = P^T R P, moved and negated:
// R[p(a)][p(b)] = s_a s_b X[a][b] with p = (i, j, k), s = (1, 1, eps). Negation is exact, so each
// sequence is exactly as accurate as its canonical one.
#include "quat/euler_matrix.hpp"

namespace rigidbatch::detail {

template <int A1, int A2, int A3>
struct euler_axes {
  static_assert(A1 >= 0 && A1 < 3 && A2 >= 0 && A2 < 3 && A3 >= 0 && A3 < 3, "axes are 0, 1, 2");
  static_assert(A1 != A2 && A2 != A3, "consecutive axes must differ");
  static constexpr bool proper = A1 == A3;
  static constexpr int i = A1, j = A2, k = 3 - A1 - A2;
  static constexpr bool even = (j - i + 3) % 3 == 1;  // (i, j, k) cyclic
  // Sign of canonical row / column a (s_a above).
  static constexpr bool flipped(int a) { return a == 2 && !even; }
  static constexpr int axis(int a) { return a == 0 ? i : a == 1 ? j : k; }
};

template <class Axes, class B>
RB_KERNEL void scatter_canonical(const B* X, B* R) {
  RB_UNROLL for (int n = 0; n < 9; ++n) {
    const int a = n / 3, b = n % 3;
    const B& x = X[n];
    R[3 * Axes::axis(a) + Axes::axis(b)] = Axes::flipped(a) != Axes::flipped(b) ? negated(x) : x;
  }
}

template <class Axes, class B>
RB_KERNEL void gather_canonical(const B* R, B* X) {
  RB_UNROLL for (int n = 0; n < 9; ++n) {
    const int a = n / 3, b = n % 3;
    const B& r = R[3 * Axes::axis(a) + Axes::axis(b)];
    X[n] = Axes::flipped(a) != Axes::flipped(b) ? negated(r) : r;
  }
}

template <class Axes, class B>
RB_KERNEL void euler_axes_to_rot3(const B* e, B* R) {
  const auto [s1, c1] = sincos_full(e[0]);
  const auto [s2, c2] = sincos_full(e[1]);
  const auto [s3_, c3] = sincos_full(e[2]);
  B X[9];
  if constexpr (!Axes::proper) {
    const B s3 = Axes::even ? s3_ : negated(s3_);  // Rz(eps t3)
    const B s1s2 = s1 * s2, c1s2 = c1 * s2;
    X[0] = c2 * c3;
    X[1] = negated(c2 * s3);
    X[2] = s2;
    X[3] = fma(c1, s3, s1s2 * c3);
    X[4] = fnma(s1s2, s3, c1 * c3);
    X[5] = negated(s1 * c2);
    X[6] = fnma(c1s2, c3, s1 * s3);
    X[7] = fma(c1s2, s3, s1 * c3);
    X[8] = c1 * c2;
  } else {
    const B& s3 = s3_;
    const B s1c2 = s1 * c2, c1c2 = c1 * c2;
    X[0] = c2;
    X[1] = s2 * s3;
    X[2] = s2 * c3;
    X[3] = s1 * s2;
    X[4] = fnma(s1c2, s3, c1 * c3);
    X[5] = negated(fma(s1c2, c3, c1 * s3));
    X[6] = negated(c1 * s2);
    X[7] = fma(c1c2, s3, s1 * c3);
    X[8] = fms(c1c2, c3, s1 * s3);
  }
  scatter_canonical<Axes>(X, R);
  poison_all(e, R);
}

// The last angle from the two canonical entries that hold it times the middle angle's cosine
// (Tait-Bryan: X00, -X01) or sine (proper: X02, X01), the first from X R_3(t3)^T, whose entries
// are of unit size however close the lock is (the middle angle from the remaining entry of that
// row against the pair's norm), as rot3_to_euler_xyz does. At exact lock (the pair both 0) the
// last angle is 0 and the first carries the rest.
template <class Axes, class B>
RB_KERNEL void rot3_to_euler_axes(const B* R_in, B* e) {
  B X[9];
  gather_canonical<Axes>(R_in, X);
  const B poison = nonfinite_poison(R_in, 9);
  if constexpr (!Axes::proper) {
    const B h = pair_norm_unit_scaled(X, 0, 1);  // cos(t2) >= 0
    const auto lock = h == B(0);
    const B inv = B(1) / select(lock, B(1), h);
    const B c = select(lock, B(1), X[0] * inv);            // cos(eps t3)
    const B s = select(lock, B(0), negated(X[1]) * inv);   // sin(eps t3)
    e[0] = plus_pi(atan2_zero_at_origin(fma(X[6], s, X[7] * c), fma(X[3], s, X[4] * c))) + poison;
    e[1] = atan2_zero_at_origin(X[2], h) + poison;
    const B last_sin = Axes::even ? negated(X[1]) : X[1];  // undo eps
    e[2] = select(lock, B(0), plus_pi(atan2_zero_at_origin(last_sin, X[0]))) + poison;
  } else {
    const B h = pair_norm_unit_scaled(X, 1, 2);  // sin(t2) >= 0
    const auto lock = h == B(0);
    const B inv = B(1) / select(lock, B(1), h);
    const B c = select(lock, B(1), X[2] * inv);  // cos(t3)
    const B s = select(lock, B(0), X[1] * inv);  // sin(t3)
    e[0] = plus_pi(atan2_zero_at_origin(fms(X[7], c, X[8] * s), fms(X[4], c, X[5] * s))) + poison;
    e[1] = atan2_zero_at_origin(h, X[0]) + poison;
    e[2] = select(lock, B(0), plus_pi(atan2_zero_at_origin(X[1], X[2]))) + poison;
  }
}

}  // namespace rigidbatch::detail
