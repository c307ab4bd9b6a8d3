#pragma once
// Batched tangent-space calculus of SO(3) and SE(3): Jacobians, plus and minus, and the residuals
// of pose-graph factors with their Jacobians, for state estimators and optimisers.
//
// Conventions: the right-perturbation calculus of J. Sola, J. Deray, D. Atchuthan, "A micro Lie
// theory for state estimation in robotics" (arXiv:1812.01537), as manif implements it:
//   X (+) tau = X exp(tau),   Y (-) X = log(X^{-1} Y),
// and the Jacobian of f at X is the matrix J with f(X (+) tau) (-) f(X) ~ J tau for small tau.
// Tangent vectors of SO(3) are rotation vectors phi (vec3); those of SE(3) are twists in this
// library's order (v, w) (rho first, then phi: se3_exp's coordinates). Jacobians are stored
// row-major as planes, entry (i, j) in plane n i + j: mat3 (9 planes) for SO(3), mat6 (36) for
// SE(3), mat3x6 (18, entry (i, j) in plane 6 i + j) for a point with respect to a pose.
//
// The overloads of so3.hpp's and se3.hpp's functions that also return Jacobians (so3_apply,
// se3_transform_points, so3_compose, ..., se3_log with more outputs) are declared here: include
// this header for them.
//
// All functions throw rigidbatch::error, before writing anything, when views differ in size, a
// plane is null while the size is not 0, or outputs overlap each other or partly overlap an input.
// NaN or Inf in an element gives non-finite outputs in that element only: every output of a
// Jacobian or log it reaches (a product such as X exp(tau) spreads a non-finite entry of X to the
// entries it multiplies).
// Measured max errors against the long-double reference: the README's accuracy table.
#include "rigidbatch/soa.hpp"

#pragma GCC visibility push(default)
namespace rigidbatch {

// ---- SO(3) Jacobians at a rotation vector phi, t = |phi| -----------------------------------------
//   Jr(phi) = I - b hat(phi) + c hat(phi)^2,      Jl(phi) = I + b hat(phi) + c hat(phi)^2 = Jr(-phi),
//   Jr^{-1}(phi) = I + hat(phi)/2 + d hat(phi)^2, Jl^{-1}(phi) = I - hat(phi)/2 + d hat(phi)^2,
// with b = (1 - cos t)/t^2, c = (t - sin t)/t^3, d = (1 - (t/2) cot(t/2))/t^2.
// exp(phi + delta) ~ exp(phi) exp(Jr(phi) delta) ~ exp(Jl(phi) delta) exp(phi); Jl(phi) is the J of
// se3_exp's p = J rho. c comes from its Taylor series below t^2 = 1 and d below t^2 = 0.01,
// selected lane by lane (both branches agree to the type's rounding at the switch); b needs none.
// Jr and Jl are computed for every finite phi (the tests cover t <= pi). The inverses are finite for t < 2 pi (d has a pole
// at t = 2 pi); their domain is t in [0, pi], where every rotation has its logarithm, and they are
// accurate there up to t = pi included.
void so3_right_jacobian(const_vec3_view<float> phi, mat3_view<float> J);
void so3_right_jacobian(const_vec3_view<double> phi, mat3_view<double> J);
void so3_left_jacobian(const_vec3_view<float> phi, mat3_view<float> J);
void so3_left_jacobian(const_vec3_view<double> phi, mat3_view<double> J);
void so3_right_jacobian_inv(const_vec3_view<float> phi, mat3_view<float> J);
void so3_right_jacobian_inv(const_vec3_view<double> phi, mat3_view<double> J);
void so3_left_jacobian_inv(const_vec3_view<float> phi, mat3_view<float> J);
void so3_left_jacobian_inv(const_vec3_view<double> phi, mat3_view<double> J);

// ---- SE(3) Jacobians at twist coordinates xi = (rho, phi), 6x6 in (v, w) order ----------------------
//   Jl(xi) = [[Jl(phi), Q(rho, phi)], [0, Jl(phi)]],   Jr(xi) = Jl(-xi) = [[Jr(phi), Q(-rho, -phi)], [0, Jr(phi)]],
//   J^{-1} = [[A^{-1}, -A^{-1} Q A^{-1}], [0, A^{-1}]] for either (A its SO(3) block),
// with Barfoot's Q(rho, phi) = P/2 + c (WP + PW + WPW) + c2 (WWP + PWW - 3WPW) + c3 (WPWW + WWPW),
// P = hat(rho), W = hat(phi), c2 = (t^2 + 2 cos t - 2)/(2 t^4), c3 = (2t - 3 sin t + t cos t)/(2 t^5),
// evaluated in a closed form without matrix products; c, c2 and c3 from their series below t^2 = 1.
// exp(xi + delta) ~ exp(xi) exp(Jr(xi) delta) ~ exp(Jl(xi) delta) exp(xi), and Jl(xi) = Ad_{exp(xi)} Jr(xi).
// Same domains as the SO(3) Jacobians (any finite xi; the inverses for t < 2 pi, meant for t <= pi).
// The upper-right block grows like |rho|: its error is relative to max(1, |rho|, its own size).
void se3_right_jacobian(const_twist_view<float> xi, mat6_view<float> J);
void se3_right_jacobian(const_twist_view<double> xi, mat6_view<double> J);
void se3_left_jacobian(const_twist_view<float> xi, mat6_view<float> J);
void se3_left_jacobian(const_twist_view<double> xi, mat6_view<double> J);
void se3_right_jacobian_inv(const_twist_view<float> xi, mat6_view<float> J);
void se3_right_jacobian_inv(const_twist_view<double> xi, mat6_view<double> J);
void se3_left_jacobian_inv(const_twist_view<float> xi, mat6_view<float> J);
void se3_left_jacobian_inv(const_twist_view<double> xi, mat6_view<double> J);

// ---- plus and minus -----------------------------------------------------------------------------------
// Y = X (+) tau = X exp(tau); with Jacobians J_X = dY/dX = Ad_{exp(tau)}^{-1} (exp(tau)^T for SO(3))
// and J_tau = dY/dtau = Jr(tau).
void so3_rplus(const_rot3_view<float> X, const_vec3_view<float> tau, rot3_view<float> Y);
void so3_rplus(const_rot3_view<double> X, const_vec3_view<double> tau, rot3_view<double> Y);
void so3_rplus(const_rot3_view<float> X, const_vec3_view<float> tau, rot3_view<float> Y, mat3_view<float> J_X,
               mat3_view<float> J_tau);
void so3_rplus(const_rot3_view<double> X, const_vec3_view<double> tau, rot3_view<double> Y, mat3_view<double> J_X,
               mat3_view<double> J_tau);
void se3_rplus(const_pose_view<float> X, const_twist_view<float> tau, pose_view<float> Y);
void se3_rplus(const_pose_view<double> X, const_twist_view<double> tau, pose_view<double> Y);
void se3_rplus(const_pose_view<float> X, const_twist_view<float> tau, pose_view<float> Y, mat6_view<float> J_X,
               mat6_view<float> J_tau);
void se3_rplus(const_pose_view<double> X, const_twist_view<double> tau, pose_view<double> Y, mat6_view<double> J_X,
               mat6_view<double> J_tau);

// tau = Y (-) X = log(X^{-1} Y), t in [0, pi] (so3_log / se3_log of X^{-1} Y); with Jacobians
// J_Y = dtau/dY = Jr^{-1}(tau) and J_X = dtau/dX = -Jl^{-1}(tau). At t = pi exactly the log has two
// values and the Jacobians follow the one returned.
void so3_rminus(const_rot3_view<float> Y, const_rot3_view<float> X, vec3_view<float> tau);
void so3_rminus(const_rot3_view<double> Y, const_rot3_view<double> X, vec3_view<double> tau);
void so3_rminus(const_rot3_view<float> Y, const_rot3_view<float> X, vec3_view<float> tau, mat3_view<float> J_Y,
                mat3_view<float> J_X);
void so3_rminus(const_rot3_view<double> Y, const_rot3_view<double> X, vec3_view<double> tau, mat3_view<double> J_Y,
                mat3_view<double> J_X);
void se3_rminus(const_pose_view<float> Y, const_pose_view<float> X, twist_view<float> tau);
void se3_rminus(const_pose_view<double> Y, const_pose_view<double> X, twist_view<double> tau);
void se3_rminus(const_pose_view<float> Y, const_pose_view<float> X, twist_view<float> tau, mat6_view<float> J_Y,
                mat6_view<float> J_X);
void se3_rminus(const_pose_view<double> Y, const_pose_view<double> X, twist_view<double> tau, mat6_view<double> J_Y,
                mat6_view<double> J_X);

// ---- between factors of pose-graph SLAM -----------------------------------------------------------------
// For a measurement Z of the motion from Xi to Xj: the residual r = log(Z^{-1} Xi^{-1} Xj) and, in
// the same pass, its Jacobians with respect to right perturbations of Xi and Xj,
//   J_i = -Jr^{-1}(r) Ad_{Xj^{-1} Xi},   J_j = Jr^{-1}(r)
// (r = Xj (-) (Xi Z): J_j is minus's J_Y, J_i minus's J_X times Ad_{Z^{-1}}). r = 0, J_j = I and
// J_i = -Ad_{Z^{-1}} when Xj = Xi Z. The SO(3) form takes rotations and gives 3-vectors and 3x3
// Jacobians (Ad_R = R). The residual alone: the overloads without J_i, J_j.
void so3_between(const_rot3_view<float> Z, const_rot3_view<float> Ri, const_rot3_view<float> Rj, vec3_view<float> r);
void so3_between(const_rot3_view<double> Z, const_rot3_view<double> Ri, const_rot3_view<double> Rj,
                 vec3_view<double> r);
void so3_between(const_rot3_view<float> Z, const_rot3_view<float> Ri, const_rot3_view<float> Rj, vec3_view<float> r,
                 mat3_view<float> J_i, mat3_view<float> J_j);
void so3_between(const_rot3_view<double> Z, const_rot3_view<double> Ri, const_rot3_view<double> Rj,
                 vec3_view<double> r, mat3_view<double> J_i, mat3_view<double> J_j);
void se3_between(const_pose_view<float> Z, const_pose_view<float> Xi, const_pose_view<float> Xj, twist_view<float> r);
void se3_between(const_pose_view<double> Z, const_pose_view<double> Xi, const_pose_view<double> Xj,
                 twist_view<double> r);
void se3_between(const_pose_view<float> Z, const_pose_view<float> Xi, const_pose_view<float> Xj, twist_view<float> r,
                 mat6_view<float> J_i, mat6_view<float> J_j);
void se3_between(const_pose_view<double> Z, const_pose_view<double> Xi, const_pose_view<double> Xj,
                 twist_view<double> r, mat6_view<double> J_i, mat6_view<double> J_j);

// ---- acting on a point, compose, inverse, exp and log, with their Jacobians --------------------------
// Each writes the value of the plain function of so3.hpp / se3.hpp and, in the same pass, its
// Jacobians in the right-perturbation convention above.
//
// q = R p (so3_apply) and q = g p = R p + t (se3_transform_points), with
//   J_R = dq/dR = -R hat(p) (3x3),   J_g = dq/dg = [R, -R hat(p)] (3x6, columns (v, w)),   J_p = dq/dp = R.
// (R exp(d) p ~ R p + R (d x p); a point's tangent is its own increment, q(p + d) = q(p) + R d.)
void so3_apply(const_rot3_view<float> R, const_vec3_view<float> p, vec3_view<float> q, mat3_view<float> J_R,
               mat3_view<float> J_p);
void so3_apply(const_rot3_view<double> R, const_vec3_view<double> p, vec3_view<double> q, mat3_view<double> J_R,
               mat3_view<double> J_p);
void se3_transform_points(const_pose_view<float> g, const_vec3_view<float> p, vec3_view<float> q,
                          mat3x6_view<float> J_g, mat3_view<float> J_p);
void se3_transform_points(const_pose_view<double> g, const_vec3_view<double> p, vec3_view<double> q,
                          mat3x6_view<double> J_g, mat3_view<double> J_p);

// C = A B (so3_compose, se3_compose) with J_A = dC/dA = Ad_{B^{-1}} (SE(3); B^T for SO(3)), since
// (A exp(d)) B = A B exp(Ad_{B^{-1}} d). The Jacobian with respect to B is the identity (A (B exp(d))
// = (A B) exp(d)) and is not written.
// X^{-1} (so3_inverse, se3_inverse) with J = -Ad_X (-R for SO(3)): (X exp(d))^{-1} = X^{-1} exp(-Ad_X d).
// exp(tau) (so3_exp, se3_exp) with J = Jr(tau), exactly the value of so3_right_jacobian /
// se3_right_jacobian, from the same Rodrigues coefficients as the exp.
// tau = log(X) (so3_log, se3_log, t in [0, pi]) with J = Jr^{-1}(tau) at the tau returned (at
// t = pi exactly the log has two values and J follows the one returned).
void so3_compose(const_rot3_view<float> A, const_rot3_view<float> B, rot3_view<float> R, mat3_view<float> J_A);
void so3_compose(const_rot3_view<double> A, const_rot3_view<double> B, rot3_view<double> R, mat3_view<double> J_A);
void se3_compose(const_pose_view<float> a, const_pose_view<float> b, pose_view<float> c, mat6_view<float> J_a);
void se3_compose(const_pose_view<double> a, const_pose_view<double> b, pose_view<double> c, mat6_view<double> J_a);
void so3_inverse(const_rot3_view<float> R, rot3_view<float> Rinv, mat3_view<float> J);
void so3_inverse(const_rot3_view<double> R, rot3_view<double> Rinv, mat3_view<double> J);
void se3_inverse(const_pose_view<float> g, pose_view<float> ginv, mat6_view<float> J);
void se3_inverse(const_pose_view<double> g, pose_view<double> ginv, mat6_view<double> J);
void so3_exp(const_vec3_view<float> phi, rot3_view<float> R, mat3_view<float> J);
void so3_exp(const_vec3_view<double> phi, rot3_view<double> R, mat3_view<double> J);
void se3_exp(const_twist_view<float> xi, pose_view<float> g, mat6_view<float> J);
void se3_exp(const_twist_view<double> xi, pose_view<double> g, mat6_view<double> J);
void so3_log(const_rot3_view<float> R, vec3_view<float> phi, mat3_view<float> J);
void so3_log(const_rot3_view<double> R, vec3_view<double> phi, mat3_view<double> J);
void se3_log(const_pose_view<float> g, twist_view<float> xi, mat6_view<float> J);
void se3_log(const_pose_view<double> g, twist_view<double> xi, mat6_view<double> J);

// ---- whitened between factors -------------------------------------------------------------------------
// so3_between / se3_between with residual and Jacobians whitened by a square-root information
// matrix L (Omega = L^T L): r_w = L r, J_i,w = L J_i, J_j,w = L J_j, in the same pass, so that
// |r_w|^2 = r^T Omega r is the factor's cost. L is 3x3 (SO(3)) or 6x6 (SE(3)) in (v, w) order,
// row-major, and is read as a full matrix: an upper-triangular Cholesky factor of Omega is passed
// with its zeros. One L per factor (a mat3 / mat6 view), or one for every factor (an array, the
// overloads taking const T (&L)[9] / [36]).
void so3_between_whitened(const_rot3_view<float> Z, const_rot3_view<float> Ri, const_rot3_view<float> Rj,
                          const_mat3_view<float> L, vec3_view<float> r, mat3_view<float> J_i, mat3_view<float> J_j);
void so3_between_whitened(const_rot3_view<double> Z, const_rot3_view<double> Ri, const_rot3_view<double> Rj,
                          const_mat3_view<double> L, vec3_view<double> r, mat3_view<double> J_i,
                          mat3_view<double> J_j);
void so3_between_whitened(const_rot3_view<float> Z, const_rot3_view<float> Ri, const_rot3_view<float> Rj,
                          const float (&L)[9], vec3_view<float> r, mat3_view<float> J_i, mat3_view<float> J_j);
void so3_between_whitened(const_rot3_view<double> Z, const_rot3_view<double> Ri, const_rot3_view<double> Rj,
                          const double (&L)[9], vec3_view<double> r, mat3_view<double> J_i, mat3_view<double> J_j);
void se3_between_whitened(const_pose_view<float> Z, const_pose_view<float> Xi, const_pose_view<float> Xj,
                          const_mat6_view<float> L, twist_view<float> r, mat6_view<float> J_i, mat6_view<float> J_j);
void se3_between_whitened(const_pose_view<double> Z, const_pose_view<double> Xi, const_pose_view<double> Xj,
                          const_mat6_view<double> L, twist_view<double> r, mat6_view<double> J_i,
                          mat6_view<double> J_j);
void se3_between_whitened(const_pose_view<float> Z, const_pose_view<float> Xi, const_pose_view<float> Xj,
                          const float (&L)[36], twist_view<float> r, mat6_view<float> J_i, mat6_view<float> J_j);
void se3_between_whitened(const_pose_view<double> Z, const_pose_view<double> Xi, const_pose_view<double> Xj,
                          const double (&L)[36], twist_view<double> r, mat6_view<double> J_i, mat6_view<double> J_j);

}  // namespace rigidbatch
#pragma GCC visibility pop
