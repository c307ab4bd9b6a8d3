#pragma once
// Register kernels: Euler angles of any axis sequence to and from quaternions, directly, through
// the canonical sequence of quat/euler_axes.hpp: the vector part of q is that of the canonical
// quaternion moved by P, (q_i, q_j, q_k) = (x, y, eps z).
#include "quat/euler_axes.hpp"
#include "quat/euler_quat.hpp"

namespace rigidbatch::detail {

template <class Axes, class B>
RB_KERNEL void euler_axes_to_quat(const B* e, B* q) {
  const auto [s1, c1] = sincos_half(e[0]);
  const auto [s2, c2] = sincos_half(e[1]);
  const auto [s3_, c3] = sincos_half(e[2]);
  B w, x, y, z;
  if constexpr (!Axes::proper) {
    // qx(t1) qy(t2) qz(eps t3).
    const B s3 = Axes::even ? s3_ : negated(s3_);
    const B c1c2 = c1 * c2, s1s2 = s1 * s2, s1c2 = s1 * c2, c1s2 = c1 * s2;
    w = fnma(s1s2, s3, c1c2 * c3);
    x = fma(c1s2, s3, s1c2 * c3);
    y = fnma(s1c2, s3, c1s2 * c3);
    z = fma(s1s2, c3, c1c2 * s3);
  } else {
    // qx(t1) qy(t2) qx(t3) = (c2 (cos, sin)(h1 + h3), s2 (cos, sin)(h1 - h3)), h the half angles.
    const B& s3 = s3_;
    w = c2 * fnma(s1, s3, c1 * c3);
    x = c2 * fma(s1, c3, c1 * s3);
    y = s2 * fma(s1, s3, c1 * c3);
    z = s2 * fms(s1, c3, c1 * s3);
  }
  q[0] = w;
  q[1 + Axes::i] = x;
  q[1 + Axes::j] = y;
  q[1 + Axes::k] = Axes::even ? z : negated(z);
}

// A proper-Euler quaternion, canonically (w, x, y, z) = (c2 (cos, sin) s, s2 (cos, sin) d) with
// s = (t1 + t3) / 2, d = (t1 - t3) / 2 and (c2, s2) = (cos, sin)(t2 / 2) >= 0: the pairs are
// already (w, x) and (y, z), and as for Tait-Bryan (quat/euler_quat.hpp) t1 = arg(P Q),
// t3 = arg(P conj(Q)), one atan2 each of products that keep their relative accuracy next to lock.
// The middle angle is 2 atan2(|Q|, |P|), accurate at both locks (t2 = 0: Q = 0, t2 = pi: P = 0).
// At lock the vanished pair is replaced by the other, which makes the last angle 0; the zero
// quaternion gives NaN.
template <class B>
RB_KERNEL void proper_euler_from_pairs(const B& p_c0, const B& p_s0, const B& q_c0, const B& q_s0, const B* q, B* e) {
  const auto p_zero = (p_c0 == B(0)) & (p_s0 == B(0));
  const auto q_zero = (q_c0 == B(0)) & (q_s0 == B(0));
  const B p_c = select(p_zero, q_c0, p_c0), p_s = select(p_zero, q_s0, p_s0);
  const B q_c = select(q_zero, p_c, q_c0), q_s = select(q_zero, p_s, q_s0);
  const B p_norm = sqrt(fma(p_c0, p_c0, p_s0 * p_s0)), q_norm = sqrt(fma(q_c0, q_c0, q_s0 * q_s0));
  const B poison = nonfinite_poison(q, 4);
  e[0] = plus_pi(fast_atan2(fma(p_s, q_c, p_c * q_s), fms(p_c, q_c, p_s * q_s))) + poison;
  e[1] = B(2) * fast_atan2(q_norm, p_norm) + poison;
  const B last = fast_atan2(fms(p_s, q_c, p_c * q_s), fma(p_c, q_c, p_s * q_s));
  // Not p_zero ^ q_zero: xsimd 8.1 computes the xor of AVX-512 masks as an or.
  const auto lock = (p_zero || q_zero) && !(p_zero && q_zero);
  e[2] = select(lock, B(0), plus_pi(last)) + poison;
}

template <class Axes, class B>
RB_KERNEL void quat_to_euler_axes(const B* q, B* e) {
  const B &w = q[0], &x = q[1 + Axes::i], &y = q[1 + Axes::j], &zk = q[1 + Axes::k];
  if constexpr (!Axes::proper) {
    // Canonical z = eps zk. For eps = -1 the last angle changes sign, which swapping the two pairs
    // does exactly (arg(S conj D) becomes arg(D conj S); arg(S D) is unchanged).
    if constexpr (Axes::even)
      tait_bryan_from_pairs(w + y, x + zk, w - y, x - zk, B(2) * fma(w, y, x * zk), q, e);
    else
      tait_bryan_from_pairs(w - y, x + zk, w + y, x - zk, B(2) * fms(w, y, x * zk), q, e);
  } else {
    proper_euler_from_pairs(w, x, y, Axes::even ? zk : negated(zk), q, e);
  }
}

}  // namespace rigidbatch::detail
