#pragma once
// Batched Euler angles of the other ten axis sequences (include/rigidbatch/euler_sequences.def),
// in the convention of rigidbatch/euler.hpp's xyz and zyx: intrinsic (rotations about the body
// axes, each about the axes the ones before it moved), angles stored in the order they apply,
//   euler_<a1 a2 a3>:  R = R_a1(t1) R_a2(t2) R_a3(t3),   angles (t1, t2, t3)
// Tait-Bryan (three distinct axes): xzy yxz yzx zxy, with xyz and zyx of euler.hpp.
// Proper Euler (first axis = last): xyx xzx yxy yzy zxz zyz.
//
// scipy.spatial.transform.Rotation's 24 names: upper case is intrinsic and is these functions
// as they are; lower case is extrinsic (rotations about the fixed axes), the same rotation as the
// intrinsic sequence with the axis order and the angles reversed:
//   scipy 'XZY', angles (a, b, c)  ->  euler_xzy_to_rot3 of (a, b, c)
//   scipy 'xzy', angles (a, b, c)  ->  euler_yzx_to_rot3 of (c, b, a)
//   scipy 'zxz', angles (a, b, c)  ->  euler_zxz_to_rot3 of (c, b, a)
// and in general 'ABC' -> euler_abc, 'abc' -> euler_cba with reversed angles (every sequence's
// reverse is in the set; a proper sequence is its own). reversed_angles() below makes the view
// with the angles reversed without copying anything: for scipy's 'xzy',
//   euler_yzx_to_rot3(reversed_angles(angles), R);  rot3_to_euler_yzx(R, reversed_angles(angles));
//
// Angles in: any finite values, as in euler.hpp. Angles out: the first and last in (-pi, pi]
// (magnitude pi comes back as +pi); the middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper
// Euler). Gimbal lock is at middle = +-pi/2 (Tait-Bryan) or 0 and pi (proper), where only the
// sum or the difference of the outer angles is defined: where the input is exactly at lock the
// last angle is 0 and the first carries the whole rotation about the locked axis. Near lock the
// angles are those of the input, as ill-determined as it makes them, but they always rebuild the
// input rotation to rounding.
//
// Against scipy 1.10 (as_euler): the same ranges, but scipy returns an outer angle of magnitude pi
// as either sign; it treats a middle angle within 1e-7 rad of lock as locked (warning, and setting
// an angle to 0) where these functions do so only at exact lock (and then with their usual angles,
// which rebuild R better); and at lock scipy zeroes the third angle of the sequence as named, the
// last applied: the same as here for intrinsic names, but for an extrinsic name the third
// extrinsic angle, while the reversed view above zeroes the first. Both rebuild the same R.
//
// Every function is written once for all sequences (kernels/quat/euler_axes.hpp): the canonical
// x-y-z or x-y-x form carried over by a signed permutation of the axes, which is exact, so the
// accuracy of every sequence is that of the canonical one: the bounds of euler.hpp, which also
// documents argument checks, in-place use and NaN/Inf behaviour, and the non-rotation behaviour
// of rot3_to_euler_* (finite angles, independent of a positive scale, the zero matrix giving
// (0, 0, 0)), which hold here too. quat_to_euler_* read the angles straight from q as euler.hpp's
// do (for proper Euler the pairs are (w, q_a1) and (q_a2, +-q_k), k the axis the sequence does
// not use, and the middle angle is 2 atan2(|second pair|, |first pair|)), accurate to a few ulp
// next to lock; q and -q give the same angles, the zero quaternion NaN.
#include "rigidbatch/soa.hpp"

// The library's symbols are hidden but for what the public headers declare.
#pragma GCC visibility push(default)
namespace rigidbatch {

#define RB_EULER_SEQUENCE(name, a1, a2, a3)                                        \
  void euler_##name##_to_rot3(const_vec3_view<float> angles, rot3_view<float> R);   \
  void euler_##name##_to_rot3(const_vec3_view<double> angles, rot3_view<double> R); \
  void rot3_to_euler_##name(const_rot3_view<float> R, vec3_view<float> angles);     \
  void rot3_to_euler_##name(const_rot3_view<double> R, vec3_view<double> angles);   \
  void euler_##name##_to_quat(const_vec3_view<float> angles, quat_view<float> q);   \
  void euler_##name##_to_quat(const_vec3_view<double> angles, quat_view<double> q); \
  void quat_to_euler_##name(const_quat_view<float> q, vec3_view<float> angles);     \
  void quat_to_euler_##name(const_quat_view<double> q, vec3_view<double> angles);
#include "rigidbatch/euler_sequences.def"
#undef RB_EULER_SEQUENCE

// The same angles with the first and the last swapped, as a view of the same memory (for scipy's
// extrinsic names, above). Read-only or writable as the view given.
template <class T>
soa_view<T, 3> reversed_angles(const soa_view<T, 3>& angles) {
  return soa_view<T, 3>({angles.plane[2], angles.plane[1], angles.plane[0]}, angles.size);
}
template <class T>
soa_view<T, 3> reversed_angles(soa_batch<T, 3>& angles) { return reversed_angles(angles.view()); }
template <class T>
soa_view<const T, 3> reversed_angles(const soa_batch<T, 3>& angles) { return reversed_angles(angles.view()); }

}  // namespace rigidbatch
#pragma GCC visibility pop
