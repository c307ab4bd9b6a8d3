#pragma once
// Eigen front ends for the layout conversions of rigidbatch/layout.hpp: a 3xN cloud and arrays of
// Eigen::Matrix3. Header-only; only pointers cross into the library, so any Eigen alignment
// settings of the caller are fine.
#include <Eigen/Core>
#include <string>

#include "rigidbatch/error.hpp"
#include "rigidbatch/cloud.hpp"
#include "rigidbatch/layout.hpp"
#include "rigidbatch/so3.hpp"

namespace rigidbatch {

template <class T>
using cloud3 = Eigen::Matrix<T, 3, Eigen::Dynamic>;

// p (p.size elements) from the columns of P (P.cols() must equal p.size).
template <class T>
void vec3_from_eigen(const cloud3<T>& P, vec3_view<T> p) {
  vec3_from_interleaved(P.data(), static_cast<std::size_t>(P.cols()), p);
}
// The columns of P from p; P must already have p.size columns (no allocation here).
template <class T>
void vec3_to_eigen(const_vec3_view<T> p, cloud3<T>& P) {
  if (static_cast<std::size_t>(P.cols()) != p.size)
    throw error("rigidbatch::vec3_to_eigen: 'P' has " + std::to_string(P.cols()) +
                " columns but 'p' has " + std::to_string(p.size) + " elements");
  vec3_to_interleaved(p, P.data());
}

template <class T>
void rot3_from_eigen(const Eigen::Matrix<T, 3, 3>* R, std::size_t n, rot3_view<T> out) {
  rot3_from_column_major(R ? R->data() : nullptr, n, out);
}
template <class T>
void rot3_to_eigen(const_rot3_view<T> R, Eigen::Matrix<T, 3, 3>* out) {
  rot3_to_column_major(R, out ? out->data() : nullptr);
}

// Q = g P for a 3xN cloud (g: R row-major, then t); Q may be P. Q must have P's size.
template <class T>
void se3_transform_points(const T (&g)[12], const cloud3<T>& P, cloud3<T>& Q) {
  if (Q.cols() != P.cols())
    throw error("rigidbatch::se3_transform_points: 'Q' has " + std::to_string(Q.cols()) +
                " columns but 'P' has " + std::to_string(P.cols()));
  se3_transform_points(g, P.data(), Q.data(), static_cast<std::size_t>(P.cols()));
}
// Q = R P for a 3xN cloud; Q may be P.
template <class T>
void so3_apply(const T (&R)[9], const cloud3<T>& P, cloud3<T>& Q) {
  if (Q.cols() != P.cols())
    throw error("rigidbatch::so3_apply: 'Q' has " + std::to_string(Q.cols()) + " columns but 'P' has " +
                std::to_string(P.cols()));
  so3_apply(R, P.data(), Q.data(), static_cast<std::size_t>(P.cols()));
}

}  // namespace rigidbatch
