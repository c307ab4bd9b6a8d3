#pragma once
// Register kernels: poses <-> (translation, quaternion w x y z).
#include "so3/shepperd.hpp"

namespace rigidbatch::detail {

// R of q scaled by 2/|q|^2, so any non-zero q (unit or not) gives a rotation, and q and -q give
// the same R. q = 0 gives NaN.
template <class B>
RB_KERNEL void pose_from_translation_quat(const B* t, const B* q, B* g) {
  const B &w = q[0], &x = q[1], &y = q[2], &z = q[3];
  const B s = B(2) / fma(w, w, fma(x, x, fma(y, y, z * z)));
  const B sx = s * x, sy = s * y, sz = s * z;
  const B wx = sx * w, wy = sy * w, wz = sz * w;
  const B xx = sx * x, xy = sx * y, xz = sx * z;
  const B yy = sy * y, yz = sy * z, zz = sz * z;
  g[0] = B(1) - (yy + zz);
  g[1] = xy - wz;
  g[2] = xz + wy;
  g[3] = xy + wz;
  g[4] = B(1) - (xx + zz);
  g[5] = yz - wx;
  g[6] = xz - wy;
  g[7] = yz + wx;
  g[8] = B(1) - (xx + yy);
  RB_UNROLL for (int i = 0; i < 3; ++i) g[9 + i] = t[i];
}

// t = p, q = Shepperd's quaternion of R with w >= 0.
template <class B>
RB_KERNEL void pose_to_translation_quat(const B* g, B* t, B* q) {
  RB_UNROLL for (int i = 0; i < 3; ++i) t[i] = g[9 + i];
  rot3_to_quat_shepperd(g, q);
}

}  // namespace rigidbatch::detail
