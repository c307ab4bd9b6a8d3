#pragma once
// Batched poses as translation + quaternion: a tq batch of 7 planes, tx ty tz qw qx qy qz (t, then
// the scalar-first unit quaternion of R), the form of TUM and EuRoC files and of most SLAM output.
// A product moves 7 planes per pose where the 12-plane pose batch of rigidbatch/se3.hpp moves 12.
// Conversions: pose_from_translation_quat(components<3>(g, 0), components<4>(g, 3), pose) and
// pose_to_translation_quat (rigidbatch/pose_layout.hpp).
//
// q is assumed unit up to rounding: products of quaternions are not renormalised (the norm drifts
// by rounding only, ~1 ulp per product); rotations of vectors act as q/|q|. q and -q are the same
// rotation and either may come out. Same argument checks and in-place rules as rigidbatch/se3.hpp.
#include "rigidbatch/soa.hpp"

#pragma GCC visibility push(default)
namespace rigidbatch {

// c = a b = (qa qb, R(qa) tb + ta).
void tq_compose(const_tq_view<float> a, const_tq_view<float> b, tq_view<float> c);
void tq_compose(const_tq_view<double> a, const_tq_view<double> b, tq_view<double> c);

// ginv = g^{-1} = (q*, -R(q*) t).
void tq_inverse(const_tq_view<float> g, tq_view<float> ginv);
void tq_inverse(const_tq_view<double> g, tq_view<double> ginv);

// c = a^{-1} b = (qa* qb, R(qa*) (tb - ta)) without forming a^{-1}: odometry increments.
void tq_relative(const_tq_view<float> a, const_tq_view<float> b, tq_view<float> c);
void tq_relative(const_tq_view<double> a, const_tq_view<double> b, tq_view<double> c);

// The SE(3) geodesic c = a exp(t log(a^{-1} b)) of se3_interpolate: a constant-twist (screw)
// motion, not a slerp of q beside a lerp of t, so a stream resampled in either form gives the same
// poses up to rounding. The log's rotation is that of the w >= 0 representative of qa* qb (angle
// theta in [0, pi]), the shorter way whichever of q and -q each input holds: -qb gives the same
// result bit for bit, -qa the same poses with c.q negated. Along the path c.q = qa exp(t phi / 2):
// t = 0 gives a exactly; t = 1 gives b up to rounding, with c.q = +qb where qa . qb >= 0 and -qb
// otherwise (the same rotation); a = b gives a for every t, up to rounding. A half turn between a
// and b (theta = pi) has two shortest screws, one about each direction of the axis; the one taken
// is decided by the sign of the computed w of qa* qb, so within rounding of pi either may come out
// (as in se3_interpolate); further from pi the path is the shorter one. t outside [0, 1]
// extrapolates. t is per element (a.size() scalars, not null) or one t for all pairs. Error: that
// of relative + log + exp + compose, within 4x the products' bound, translation relative to
// max(1, |ta| + |tb|). A NaN or Inf in a, b or t makes all 7 outputs non-finite.
void tq_interpolate(const_tq_view<float> a, const_tq_view<float> b, const float* t, tq_view<float> c);
void tq_interpolate(const_tq_view<double> a, const_tq_view<double> b, const double* t, tq_view<double> c);
void tq_interpolate(const_tq_view<float> a, const_tq_view<float> b, float t, tq_view<float> c);
void tq_interpolate(const_tq_view<double> a, const_tq_view<double> b, double t, tq_view<double> c);

// q = R(g) p + t, one pose per point.
void tq_transform_points(const_tq_view<float> g, const_vec3_view<float> p, vec3_view<float> q);
void tq_transform_points(const_tq_view<double> g, const_vec3_view<double> p, vec3_view<double> q);

}  // namespace rigidbatch
#pragma GCC visibility pop
