#pragma once
// Batched SO(3): rotation vectors and rotation matrices.
//
// Rotation vectors phi = omega * theta (|omega| = 1) are vec3 batches; rotation matrices are rot3
// batches, row-major, mapping body to spatial coordinates (q_a = R q_b).
// All functions throw rigidbatch::error, before writing anything, when views differ in size, a
// plane is null while the size is not 0, or outputs overlap each other or partly overlap an input.
// An output plane may be exactly an input plane (in place): every function here supports that.
// NaN or Inf in an element gives NaN or Inf in that element's outputs only.
#include <cstddef>

#include "rigidbatch/soa.hpp"

// The library's symbols are hidden but for what the public headers declare.
#pragma GCC visibility push(default)
namespace rigidbatch {

// R = exp(hat(phi)) by Rodrigues' formula (theta is not limited to [0, pi]).
// For theta <= pi the coefficients come from series in theta^2 (no sin/cos call); beyond, from
// sin/cos of theta/2 reduced lane by lane (theta/2 - k pi/2, pi/2 in three parts). Measured max
// error per entry against a long-double reference on the same inputs: the README's
// accuracy table, for theta <= pi; for theta up to 10 pi the same relative to max(1, theta) (the
// input's own rounding fixes theta only that well).
// Range: the reduction keeps that accuracy up to theta = 2^12 pi (float, ~1.3e4) / 2^20 pi
// (double, ~3.3e6); beyond, its error grows like ulp(theta), the uncertainty theta carries
// anyway, and R stays a rotation to rounding. theta^2 is formed directly, so |phi| above
// ~1.8e19 (float) / ~1.3e154 (double) overflows it and the element comes out NaN.
void so3_exp(const_vec3_view<float> phi, rot3_view<float> R);
void so3_exp(const_vec3_view<double> phi, rot3_view<double> R);

// phi = log(R) with theta = |phi| in [0, pi], through Shepperd's quaternion (the largest of
// 1 + tr R, 1 + r00 - r11 - r22, ... from a square root, the rest from off-diagonal sums), so it
// is accurate across the whole range, near theta = 0 and near pi alike. At theta = pi exactly, phi
// and -phi are both logarithms; either may be returned. R is assumed orthonormal up to rounding;
// a matrix that is not a rotation gives the logarithm of the (non-unit) quaternion Shepperd's
// formulas give for it: finite for every finite matrix, silent, and not that of the nearest
// rotation (orthonormalise first if that is wanted).
// Measured max error in the README's accuracy table relative to max(1, theta).
void so3_log(const_rot3_view<float> R, vec3_view<float> phi);
void so3_log(const_rot3_view<double> R, vec3_view<double> phi);

// R = A B.
void so3_compose(const_rot3_view<float> A, const_rot3_view<float> B, rot3_view<float> R);
void so3_compose(const_rot3_view<double> A, const_rot3_view<double> B, rot3_view<double> R);

// Rinv = R^T (the inverse of a rotation).
void so3_inverse(const_rot3_view<float> R, rot3_view<float> Rinv);
void so3_inverse(const_rot3_view<double> R, rot3_view<double> Rinv);

// q = R p, one rotation per point.
void so3_apply(const_rot3_view<float> R, const_vec3_view<float> p, vec3_view<float> q);
void so3_apply(const_rot3_view<double> R, const_vec3_view<double> p, vec3_view<double> q);
// q = R p, one rotation (9 scalars, row-major) for every point.
void so3_apply(const float (&R)[9], const_vec3_view<float> p, vec3_view<float> q);
void so3_apply(const double (&R)[9], const_vec3_view<double> p, vec3_view<double> q);
// q = R p for a cloud of n points stored as structs of `stride` scalars, x y z first: packed xyz
// (3; Eigen::Matrix3Xf) or 16-byte points (4; PCL PointXYZ). q may be p (in place) or apart from
// it; the scalars after x y z of each point are copied from p to q (out of place, both hold n
// whole points: n * stride scalars). Bit-identical to the SoA overload (see rigidbatch/cloud.hpp).
void so3_apply(const float (&R)[9], const float* p, float* q, std::size_t n, std::size_t stride = 3);
void so3_apply(const double (&R)[9], const double* p, double* q, std::size_t n, std::size_t stride = 3);

}  // namespace rigidbatch
#pragma GCC visibility pop
